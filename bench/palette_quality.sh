#!/usr/bin/env bash
# Palette quality beside the npm peers (issue: colour palette extraction): for each picture and
# number of colours N, the mean CIEDE2000 from every pixel to the nearest palette colour
# (lower is better) for depict (--max-colors N, t raised until N prototypes remain),
# colorthief (modified median cut, N colours) and node-vibrant (its six swatches, whatever N).
# Usage: bench/palette_quality.sh BUILD_DIR   (peers from scripts/install-deps.sh --bench)
set -uo pipefail
BUILD="${1:-build}"
HERE="$(cd "$(dirname "$0")" && pwd)"
PEERS="${DEPICT_NPM_PEERS:-$HOME/.cache/depict/npm-peers}"
DATA="${DEPICT_TEST_DATA:-$HOME/.cache/depict/test-data}"
DEPICT="$BUILD/apps/depict/depict"
SCORE="$BUILD/bench/palette_score"
if [ ! -d "$PEERS/node_modules/colorthief" ] || ! command -v node >/dev/null; then
  echo "palette_quality: npm peers missing (scripts/install-deps.sh --bench); skipped" >&2
  exit 0
fi
PICTURES=(
  "$DATA/deb/usr/share/doc/opencv-doc/examples/data/starry_night.jpg"
  "$DATA/deb/usr/lib/python3/dist-packages/skimage/data/astronaut.png"
  "$DATA/deb/usr/lib/python3/dist-packages/skimage/data/coffee.png"
  "$DATA/deb/usr/lib/python3/dist-packages/skimage/data/chelsea.png"
)
hexes() { python3 -c "import json,sys; d=json.load(sys.stdin); print(' '.join(d$1))"; }
printf "| picture | N | depict | colorthief | node-vibrant (6 swatches) |\n|---|---|---|---|---|\n"
for pic in "${PICTURES[@]}"; do
  [ -f "$pic" ] || { echo "palette_quality: missing $pic" >&2; continue; }
  for n in 6 12; do
    d=$("$DEPICT" palette "$pic" --max-colors "$n" --json -q | hexes "['prototypes'] and [p['hex'] for p in d['prototypes']]")
    peers=$(node "$HERE/palette_peers.mjs" "$PEERS" "$pic" "$n")
    ct=$(echo "$peers" | hexes "['colorthief']")
    vb=$(echo "$peers" | hexes "['vibrant']")
    printf "| %s | %s | %s (%s colours) | %s (%s) | %s (%s) |\n" "$(basename "$pic")" "$n" \
      "$("$SCORE" "$pic" $d)" "$(wc -w <<<"$d")" "$("$SCORE" "$pic" $ct)" "$(wc -w <<<"$ct")" \
      "$("$SCORE" "$pic" $vb)" "$(wc -w <<<"$vb")"
  done
done
