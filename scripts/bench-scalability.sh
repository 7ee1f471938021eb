#!/usr/bin/env bash
# The scalability table (issue 5, the paper's Table I): the time of one decision of GOSELO,
# VIN and expert replanning on VIN-style maps of 32², 128², 512² and 1024², natively and in
# wasm under node. Builds what it needs first (release binary, pkg/).
set -euo pipefail
cd "$(dirname "$0")/.."
sizes="${1:-32,128,512,1024}"
cargo build --release --quiet
[ -f pkg/goselo_bg.wasm ] || bash scripts/build-wasm.sh
./target/release/goselo bench --decisions --sizes "$sizes" --reps 200
echo
node scripts/bench-wasm.mjs --decisions "$sizes"
