#!/usr/bin/env bash
# Builds the wasm package and serves the demo on http://127.0.0.1:${PORT:-8080}/
set -euo pipefail
cd "$(dirname "$0")/.."
# A PORT that cannot be a port is refused before the build (serve.mjs refuses one in use).
if ! [[ "${PORT:-8080}" =~ ^[0-9]{1,5}$ ]] || (( 10#${PORT:-8080} > 65535 )); then
  echo "demo.sh: PORT must be a whole number from 0 to 65535, not '${PORT}'" >&2
  exit 2
fi
GOSELO_BROWSER_TESTS=0 bash scripts/setup.sh
bash scripts/build-wasm.sh
exec node scripts/serve.mjs "${PORT:-8080}"
