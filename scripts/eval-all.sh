#!/usr/bin/env bash
# The learned policy's figures (issue 3's acceptance set): generated VIN-style worlds with seeds
# unused in training (VIN rule: corner cutting, budget 2x), and the 7 MovingAI sample maps
# (no corner cutting, 200 scenarios per map across the buckets, with the figures by optimal
# path length and by detour). Prints one JSON line each.
set -euo pipefail
cd "$(dirname "$0")/.."
POLICY="${1:-cnn}"
MAPS="${GOSELO_MOVINGAI:-data/movingai}"
cargo build --release --quiet
for n in 16 28 64; do
  printf 'vin %s² cut: ' "$n"
  ./target/release/goselo eval --policy "$POLICY" --size "$n" --count 1000 --seed 5000 --corner cut --json
done
printf 'all MovingAI maps nocut: '
./target/release/goselo eval --policy "$POLICY" --maps "$MAPS" --per-map 200 --corner nocut --json --by-length --by-detour
