#!/usr/bin/env bash
# Palette quality beside the npm peers (issue: colour palette extraction): for each picture and
# number of colours N, the mean CIEDE2000 from every pixel to the nearest palette colour
# (lower is better) for depict (--max-colors N: the N colours fitted to the picture),
# colorthief (modified median cut, N colours) and node-vibrant (its six swatches, whatever N).
# PALETTE_ARGS adds options to depict palette (--max-colors-by tolerance: the thesis' raised t);
# PALETTE_SIZES replaces the N (5 8 12). With --check it is a test (Data.PaletteQuality): exit 1
# when depict's palette is worse than a peer's for some picture and N, 77 (a skip) when the
# peers are not installed.
# Usage: bench/palette_quality.sh BUILD_DIR [--check]   (peers from scripts/install-deps.sh --bench)
set -uo pipefail
BUILD="${1:-build}"
CHECK=0
[ "${2:-}" = "--check" ] && CHECK=1
HERE="$(cd "$(dirname "$0")" && pwd)"
PEERS="${DEPICT_NPM_PEERS:-$HOME/.cache/depict/npm-peers}"
DATA="${DEPICT_TEST_DATA:-$HOME/.cache/depict/test-data}"
DEPICT="$BUILD/apps/depict/depict"
SCORE="${PALETTE_SCORE:-}"
for c in "$BUILD/tests/palette_score" "$BUILD/bench/palette_score"; do
  [ -z "$SCORE" ] && [ -x "$c" ] && SCORE="$c"
done
if [ ! -d "$PEERS/node_modules/colorthief" ] || ! command -v node >/dev/null; then
  echo "palette_quality: npm peers missing (scripts/install-deps.sh --bench); skipped" >&2
  [ "$CHECK" -eq 1 ] && exit 77
  exit 0
fi
worse=0
checked=0
PICTURES=(
  "$DATA/deb/usr/share/doc/opencv-doc/examples/data/starry_night.jpg"
  "$DATA/deb/usr/lib/python3/dist-packages/skimage/data/astronaut.png"
  "$DATA/deb/usr/lib/python3/dist-packages/skimage/data/coffee.png"
  "$DATA/deb/usr/lib/python3/dist-packages/skimage/data/chelsea.png"
)
hexes() { python3 -c "import json,sys; d=json.load(sys.stdin); print(' '.join(d$1))"; }
printf "| picture | N | depict | colorthief | node-vibrant (6 swatches) |\n|---|---|---|---|---|\n"
for pic in "${PICTURES[@]}"; do
  [ -f "$pic" ] || { echo "palette_quality: missing $pic (scripts/test-data.sh)" >&2; continue; }
  for n in ${PALETTE_SIZES:-5 8 12}; do
    d=$("$DEPICT" palette "$pic" --max-colors "$n" ${PALETTE_ARGS:-} --json -q | hexes "['prototypes'] and [p['hex'] for p in d['prototypes']]")
    peers=$(node "$HERE/palette_peers.mjs" "$PEERS" "$pic" "$n")
    ct=$(echo "$peers" | hexes "['colorthief']")
    vb=$(echo "$peers" | hexes "['vibrant']")
    sd=$("$SCORE" "$pic" $d)
    sc=$("$SCORE" "$pic" $ct)
    sv=$("$SCORE" "$pic" $vb)
    printf "| %s | %s | %s (%s colours) | %s (%s) | %s (%s) |\n" "$(basename "$pic")" "$n" \
      "$sd" "$(wc -w <<<"$d")" "$sc" "$(wc -w <<<"$ct")" "$sv" "$(wc -w <<<"$vb")"
    checked=$((checked + 1))
    if ! python3 -c "import sys; d, c, v = map(float, sys.argv[1:]); sys.exit(0 if d <= c and d <= v else 1)" "$sd" "$sc" "$sv"; then
      echo "palette_quality: $(basename "$pic") at N = $n: depict's $sd is worse than a peer's ($sc, $sv)" >&2
      worse=$((worse + 1))
    fi
  done
done
if [ "$CHECK" -eq 1 ]; then
  if [ "$checked" -eq 0 ]; then
    echo "palette_quality: no picture of the test data here; skipped" >&2
    exit 77
  fi
  [ "$worse" -eq 0 ] || exit 1
fi
exit 0
