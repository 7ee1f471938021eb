#!/usr/bin/env bash
# Builds the wasm package into pkg/ (ES module for browsers and node, TypeScript types), and
# copies the MovingAI sample maps and their .scen files (data/movingai, or $GOSELO_MOVINGAI) to
# www/maps/ for the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
# (`-p goselo`: the runtime crate alone; the workspace's default members include the lab.)
wasm-pack build --profile wasm-release --target web --mode no-install --out-dir pkg "$@" . -- -p goselo
# wasm-opt from npm's binaryen (Debian's binaryen 108 produces modules that crash on load).
if [ -x node_modules/.bin/wasm-opt ]; then
  node_modules/.bin/wasm-opt -O3 --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-simd pkg/goselo_bg.wasm -o pkg/goselo_bg.opt.wasm
  mv pkg/goselo_bg.opt.wasm pkg/goselo_bg.wasm
else
  echo "[build-wasm] node_modules/.bin/wasm-opt missing (run scripts/setup.sh): module not optimised" >&2
fi
# The node entry and the conditional exports (scripts/package-json.mjs).
node scripts/package-json.mjs
mkdir -p www/maps
SAMPLES="${GOSELO_MOVINGAI:-data/movingai}"
names=()
if [ -d "$SAMPLES" ]; then
  for f in "$SAMPLES"/*.map; do
    cp "$f" www/maps/
    # Its scenario file, for the page's scenario picker.
    if [ -f "$f.scen" ]; then cp "$f.scen" www/maps/; fi
    names+=("\"$(basename "$f")\"")
  done
fi
(IFS=,; echo "[${names[*]}]") > www/maps/index.json
# The module compressed as a static host sends it (brotli at its best, gzip -9), beside it for
# scripts/serve.mjs, and its sizes as downloaded.
node -e "
const z = require('node:zlib'), fs = require('node:fs'), f = 'pkg/goselo_bg.wasm', raw = fs.readFileSync(f);
const br = z.brotliCompressSync(raw, { params: { [z.constants.BROTLI_PARAM_QUALITY]: 11, [z.constants.BROTLI_PARAM_SIZE_HINT]: raw.length } });
const gz = z.gzipSync(raw, { level: 9 });
fs.writeFileSync(f + '.br', br);
fs.writeFileSync(f + '.gz', gz);
console.log('[build-wasm] ' + f + ': ' + raw.length + ' bytes, ' + br.length + ' with brotli, ' + gz.length + ' gzipped');
"
