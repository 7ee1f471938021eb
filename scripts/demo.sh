#!/usr/bin/env bash
# Builds the wasm package and serves the demo on http://127.0.0.1:${PORT:-8080}/
set -euo pipefail
cd "$(dirname "$0")/.."
GOSELO_BROWSER_TESTS=0 bash scripts/setup.sh
bash scripts/build-wasm.sh
exec node scripts/serve.mjs "${PORT:-8080}"
