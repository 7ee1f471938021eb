#!/usr/bin/env bash
# The route planners' benchmark in wasm under node (the same figures `goselo bench --routes`
# prints natively): the cost field, pathfinding's A* and HPA*, a first route and a route again
# after a one-cell edit, on an office grid and a cave of 64² to 1024². One JSON line a row.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
cargo test --release --target wasm32-unknown-unknown -p goselo-lab --test route_bench_wasm \
  -- --include-ignored --nocapture route_planners 2>&1 | grep '^{'
