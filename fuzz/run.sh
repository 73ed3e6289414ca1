#!/usr/bin/env bash
# Run every fuzzer for SECONDS/10 each on a copy of its seed corpus (the corpus in the tree stays
# small: new inputs go to a scratch folder). Usage: fuzz/run.sh BUILD_DIR [SECONDS]
set -euo pipefail
build=$1
seconds=${2:-60}
targets="image style positions_cells scap svg simplify palette synth mesh motion"
count=$(echo $targets | wc -w)
each=$(( seconds / count > 1 ? seconds / count : 1 ))
here=$(cd "$(dirname "$0")/.." && pwd)
status=0
for name in $targets; do
  work=$(mktemp -d)
  cp -r "$here/tests/fuzz_corpus/$name/." "$work/"
  echo "fuzz: $name for ${each}s"
  "$build/fuzz/fuzz_$name" -max_total_time="$each" -max_len=65536 -rss_limit_mb=2048 \
    -print_final_stats=1 "$work" 2>&1 | tail -n 12 || status=1
  rm -rf "$work"
done
exit $status
