#!/usr/bin/env bash
# Runs the lint (cargo fmt, clippy and doc) and every test: native (cargo test), wasm under
# node (wasm-pack test --node), and the browser and npm-package tests when present.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export GOSELO_MOVINGAI="${GOSELO_MOVINGAI:-$(pwd)/data/movingai}"

echo "== lint (cargo fmt --check; cargo clippy and cargo doc, warnings as errors)"
cargo fmt --check
cargo clippy --all-targets -- -D warnings
cargo clippy --target wasm32-unknown-unknown --tests -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
# The wasm build's docs too: the binding (goselo::wasm) exists only there, and a link to a
# native-only item breaks only there.
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --target wasm32-unknown-unknown

echo "== native tests (cargo test --release)"
cargo test --release

echo "== wasm tests under node (wasm-pack test --node --release)"
wasm-pack test --node --release --mode no-install

echo "== npm package and browser tests (node --test, headless Chromium)"
bash scripts/build-wasm.sh
node --test --test-concurrency=1 tests/e2e/
echo "== all tests passed"
