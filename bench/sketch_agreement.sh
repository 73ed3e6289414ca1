#!/usr/bin/env bash
# Agreement of `depict simplify` with the artists' clusters on the real sketches: for each
# .scap, the adjusted Rand index (ARI) over a geometric grid of ε (1.5 · 1.12^k, k = 0 … 35:
# 1.5 to 79, a step of 12 %), its best value and where, the value at ε = 8 and at the automatic
# ε (no --epsilon), then the medians over all drawings. Prints a table (TSV) on stdout.
# Further arguments go to every `depict simplify` (e.g. --corner-angle 180 --overlap-turn 180
# --crossing-angle 90 for the thesis' merging).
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
eps_list="8 $(awk 'BEGIN { for (k = 0; k < 36; ++k) printf "%.3f ", 1.5 * 1.12 ^ k }')"
for f in "$dir"/*.scap; do
  name="$(basename "$f" .scap)"
  mkdir -p "$tmp/$name"
  for e in $eps_list; do
    "$bin" simplify "$f" -o "$tmp/o.svg" -e "$e" --report "$tmp/$name/$e.json" --quiet "$@" \
      2>/dev/null || rm -f "$tmp/$name/$e.json"
  done
  "$bin" simplify "$f" -o "$tmp/o.svg" --report "$tmp/$name/auto.json" --quiet "$@" \
    2>/dev/null || rm -f "$tmp/$name/auto.json"
done
python3 - "$tmp" <<'PY'
import json, os, statistics, sys
root = sys.argv[1]
def ari(path):
    try:
        level = json.load(open(path))["levels"][0]
    except OSError:
        return None, None
    return level.get("adjusted_rand_index", float("nan")), level["epsilon"]
print("drawing\tbest_ari\tbest_eps\tari_at_8\tari_auto\tauto_eps")
best, at8, auto, near = [], [], [], 0
for name in sorted(os.listdir(root)):
    folder = os.path.join(root, name)
    if not os.path.isdir(folder):
        continue
    grid = [ari(os.path.join(folder, f)) for f in os.listdir(folder) if f not in ("auto.json", "8.json")]
    grid = [g for g in grid if g[0] is not None]
    b = max(grid) if grid else (float("nan"), float("nan"))
    e8 = ari(os.path.join(folder, "8.json"))[0]
    a, ae = ari(os.path.join(folder, "auto.json"))
    best.append(b[0])
    if e8 is not None: at8.append(e8)
    if a is not None:
        auto.append(a)
        near += a >= b[0] - 0.1
    print(f"{name}\t{b[0]:.3f}\t{b[1]:.2f}\t{e8 if e8 is not None else float('nan'):.3f}\t"
          f"{a if a is not None else float('nan'):.3f}\t{ae if ae is not None else float('nan'):.2f}")
print(f"median\t{statistics.median(best):.3f}\t\t{statistics.median(at8):.3f}\t{statistics.median(auto):.3f}")
print(f"# automatic ε within 0.1 of the best: {near} of {len(best)}", file=sys.stderr)
print(f"# {len(best)} drawings", file=sys.stderr)
PY
