#!/usr/bin/env bash
# Agreement of `depict simplify` with the artists' clusters on the real sketches: for each
# .scap, the adjusted Rand index (ARI) at ε = 2, 4, …, 20, its best value, the value at ε = 8
# and at the automatic ε (no --epsilon), then the medians over all drawings. Prints a table
# (TSV) on stdout. Further arguments go to every `depict simplify` (e.g. --corner-angle 180
# --overlap-turn 180 for the thesis' merging).
#
#   bash bench/sketch_agreement.sh [DEPICT_BINARY] [SKETCH_DIR] [SIMPLIFY OPTIONS…]
#
# DEPICT_BINARY defaults to build/apps/depict/depict; SKETCH_DIR to $DEPICT_SKETCHES, else
# shared/data/sketches beside the source tree. Exits 0 with a note when there are no sketches.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$here/build/apps/depict/depict}"
dir="${2:-${DEPICT_SKETCHES:-$here/../shared/data/sketches}}"
shift $(( $# < 2 ? $# : 2 ))
if ! ls "$dir"/*.scap >/dev/null 2>&1; then
  echo "sketch_agreement: no .scap sketches in $dir (set DEPICT_SKETCHES); nothing measured" >&2
  exit 0
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
eps_list="2 4 6 8 10 12 14 16 18 20"
ari_of() {  # the ARI of the last report
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["levels"][0].get("adjusted_rand_index", "nan"))' "$tmp/r.json"
}
printf 'drawing\tbest_ari\tbest_eps\tari_at_8\tari_auto\tauto_eps\n'
for f in "$dir"/*.scap; do
  name="$(basename "$f" .scap)"
  best=-1 best_e=0 at8=nan auto=nan auto_e=nan
  for e in $eps_list; do
    if ! "$bin" simplify "$f" -o "$tmp/o.svg" -e "$e" --report "$tmp/r.json" --quiet "$@" 2>/dev/null; then
      continue
    fi
    ari="$(ari_of)"
    if [ "$e" = 8 ]; then at8="$ari"; fi
    if python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) > float(sys.argv[2]) else 1)' "$ari" "$best"; then
      best="$ari" best_e="$e"
    fi
  done
  if "$bin" simplify "$f" -o "$tmp/o.svg" --report "$tmp/r.json" --quiet "$@" 2>/dev/null; then
    auto="$(ari_of)"
    auto_e="$(python3 -c 'import json,sys; print("%.2f" % json.load(open(sys.argv[1]))["levels"][0]["epsilon"])' "$tmp/r.json")"
  fi
  printf '%s\t%.3f\t%s\t%.3f\t%.3f\t%s\n' "$name" "$best" "$best_e" "$at8" "$auto" "$auto_e"
done | tee "$tmp/table.tsv"
python3 - "$tmp/table.tsv" <<'EOF'
import statistics, sys
rows = [l.split("\t") for l in open(sys.argv[1]) if l.strip()]
best = [float(r[1]) for r in rows]
at8 = [float(r[3]) for r in rows if r[3].strip() != "nan"]
auto = [float(r[4]) for r in rows if r[4].strip() != "nan"]
near = sum(1 for r in rows if r[4].strip() != "nan" and float(r[4]) >= float(r[1]) - 0.1)
print(f"median\t{statistics.median(best):.3f}\t\t{statistics.median(at8):.3f}\t{statistics.median(auto):.3f}")
print(f"# automatic ε within 0.1 of the best: {near} of {len(rows)}", file=sys.stderr)
print(f"# {len(rows)} drawings", file=sys.stderr)
EOF
