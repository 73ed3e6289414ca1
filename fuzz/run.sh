#!/usr/bin/env bash
# Run every fuzzer for SECONDS/10 each. Usage: fuzz/run.sh BUILD_DIR [SECONDS] [TARGETS...]
#
# Each target starts from its seed corpus in tests/fuzz_corpus/<target>/ plus whatever earlier
# runs grew in BUILD_DIR/fuzz-work/<target>/ (kept between runs, never in the tree). libFuzzer runs
# in fork mode and goes on past a finding, so one long unattended run reports every crash, leak,
# timeout and out-of-memory it meets: the inputs are in BUILD_DIR/fuzz-artifacts/, the logs in
# BUILD_DIR/fuzz-logs/. The last lines of each log (runs, corpus size, findings) are printed.
# A finding makes the exit status 1. Minimise one with `fuzz_<target> -minimize_crash=1 -runs=10000
# INPUT` and commit it as tests/fuzz_corpus/<target>/regress_<what>: CTest replays every file there.
set -euo pipefail
build=$(cd "$1" && pwd)
seconds=${2:-60}
shift $(( $# >= 2 ? 2 : $# ))
targets=${*:-"image style positions_cells scap svg simplify palette synth mesh motion"}
count=$(echo $targets | wc -w)
each=$(( seconds / count > 1 ? seconds / count : 1 ))
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$build/fuzz-work" "$build/fuzz-artifacts" "$build/fuzz-logs"
status=0
for name in $targets; do
  work="$build/fuzz-work/$name"
  mkdir -p "$work"
  log="$build/fuzz-logs/$name.log"
  before=$(ls "$build/fuzz-artifacts" | grep -c "^$name-" || true)
  echo "fuzz: $name for ${each}s (log $log)"
  "$build/fuzz/fuzz_$name" -max_total_time="$each" -max_len=65536 -rss_limit_mb=2048 -timeout=25 \
    -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -artifact_prefix="$build/fuzz-artifacts/$name-" -print_final_stats=1 \
    "$work" "$here/tests/fuzz_corpus/$name" >"$log" 2>&1 || true
  after=$(ls "$build/fuzz-artifacts" | grep -c "^$name-" || true)
  grep -E "^#[0-9]+: cov|DONE|INFO: fuzzed for" "$log" | tail -n 2 || true
  echo "fuzz: $name: $(( after - before )) new finding(s), corpus $(ls "$work" | wc -l) inputs"
  [ "$after" -gt "$before" ] && status=1
done
exit $status
