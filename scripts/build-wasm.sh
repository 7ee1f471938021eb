#!/usr/bin/env bash
# Builds the wasm package into pkg/ (ES module for browsers and node, TypeScript types).
set -euo pipefail
cd "$(dirname "$0")/.."
wasm-pack build --release --target web --mode no-install --out-dir pkg "$@"
