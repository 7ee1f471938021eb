#!/usr/bin/env bash
# Runs every coverage-guided fuzz target for SECONDS each: the Rust ones (fuzz/fuzz_targets,
# libFuzzer through cargo fuzz on the nightly toolchain) and `share`, the page's scenario JSON
# and links (fuzz/js/share.cjs on www/share.js, jsfuzz from npm: istanbul's coverage). Prints
# for each its executions, executions a second, coverage (libFuzzer's edges "cov" and
# features "ft"; jsfuzz's "cov"), corpus size, peak memory and whether it found a crash.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
# New inputs go to target/fuzz-corpus/<target> (the committed seeds, fuzz/corpus, stay
# small); a crash is written to fuzz/artifacts/<target>/ and the script exits 1. A crash
# fixed is kept as a test: copy it to fuzz/regressions/<target>/ (tests/fuzz_corpus.rs).
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(movingai_map movingai_scen rgba_grid weights card navigator share)
fi
rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
crashed=0
printf '%-14s %8s %12s %9s %6s %7s %6s %8s  %s\n' target seconds executions 'exec/s' cov ft corpus 'rss MB' result
share() {
  local dir=target/fuzz-js work=target/fuzz-corpus/share log=target/fuzz-share.log status=0
  mkdir -p "$dir" "$work" fuzz/js/artifacts
  [ -x "$dir/node_modules/.bin/jsfuzz" ] || npm install --prefix "$dir" --no-audit --no-fund jsfuzz@1.0.15 >/dev/null
  # www/share.js as CommonJS, so that jsfuzz's require hook counts its coverage.
  { sed 's/^export //' www/share.js; echo 'module.exports = { parseScenario, fromUrlHash, toUrlHash, scenarioJson };'; } > "$dir/share.cjs"
  printf '%s\n' "const share = require('./share.cjs');" "const { check } = require('../../fuzz/js/share.cjs');" \
    'module.exports = { fuzz: (buf) => check(share, buf) };' > "$dir/target.cjs"
  cp -n fuzz/js/corpus/share/* "$work/"
  (cd "$dir" && timeout "$secs" node_modules/.bin/jsfuzz target.cjs "../../$work" \
    --exact-artifact-path ../../fuzz/js/artifacts/crash-share) >"$log" 2>&1 || status=$?
  local last runs cov corp rate rss result=ok
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  runs=$(sed -n 's/^#\([0-9]*\).*/\1/p' <<<"$last")
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")
  rate=$(( ${runs:-0} / secs ))
  rss=$(sed -n 's/.* rss: \([0-9.]*\).*/\1/p' <<<"$last")
  if [ "$status" -ne 124 ]; then crashed=1; result="CRASH (exit $status): fuzz/js/artifacts/crash-share; log $log"; fi
  printf '%-14s %8s %12s %9s %6s %7s %6s %8s  %s\n' share "$secs" "${runs:--}" "$rate" "${cov:--}" - "${corp:--}" "${rss:--}" "$result"
}
for t in "${targets[@]}"; do
  if [ "$t" = share ]; then share; continue; fi
  work="target/fuzz-corpus/$t"
  mkdir -p "$work" "fuzz/artifacts/$t"
  log="target/fuzz-$t.log"
  status=0
  (cd fuzz && cargo +nightly fuzz run "$t" "../$work" "corpus/$t" -- \
    -max_total_time="$secs" -print_final_stats=1 -timeout=10 -rss_limit_mb=4096 -malloc_limit_mb=1024) >"$log" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{print $2}' | tail -1)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | awk '{print $2}' | tail -1)
  rss=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | awk '{print $2}' | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")
  result=ok
  if [ "$status" -ne 0 ]; then
    crashed=1
    result="CRASH (exit $status): $(grep -o 'Test unit written to [^ ]*' "$log" | tail -1 | sed 's/Test unit written to //'); log $log"
  fi
  printf '%-14s %8s %12s %9s %6s %7s %6s %8s  %s\n' "$t" "$secs" "${runs:--}" "${rate:--}" "${cov:--}" "${ft:--}" "${corp:--}" "${rss:--}" "$result"
done
exit "$crashed"
