#!/usr/bin/env bash
# The studio adds no cost to a frame (issue: depict studio): for toon, X-Toon, painterly and
# halftone, side by side on this machine and its GL driver,
#   engine  the StyleRenderer frame inside the studio (what depict render does per frame, read
#           back included, PNG encoding not),
#   studio  the studio's whole window frame: that draw, the texture upload, the panel (Dear
#           ImGui), the swap,
#   render  depict render --frames N: its wall time per frame (mesh loading and PNG writing in).
# Needs a display or xvfb-run. Usage: bench/studio_frame.sh [BUILD_DIR] [FRAMES] [SIZE]
set -euo pipefail
BUILD="${1:-build}"
FRAMES="${2:-20}"
SIZE="${3:-800x600}"
DEPICT="$BUILD/apps/depict/depict"
RUN=()
if [ -z "${DISPLAY:-}" ]; then
  if ! command -v xvfb-run >/dev/null; then
    echo "studio_frame: no display and no xvfb-run; skipped" >&2
    exit 0
  fi
  RUN=(xvfb-run -a -s "-screen 0 1600x1000x24")
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "%-16s %10s %10s %10s %8s %10s\n" style engine_ms studio_ms render_ms ratio gpu_ms
for style in warm xtoon-dof-blur painterly halftone; do
  "${RUN[@]}" "$DEPICT" studio builtin:torus --style "$style" --size "$SIZE" -q \
    --exec "bench $FRAMES $work/$style.json; quit"
  start=$(date +%s.%N)
  "$DEPICT" render builtin:torus --style "$style" --size "$SIZE" --frames "$FRAMES" \
    --camera-path orbit:0 -o "$work/r.png" -q
  end=$(date +%s.%N)
  python3 - "$work/$style.json" "$start" "$end" "$FRAMES" "$style" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
render_ms = (float(sys.argv[3]) - float(sys.argv[2])) * 1000 / int(sys.argv[4])
print(f"{sys.argv[5]:<16} {b['engine_ms_median']:10.2f} {b['studio_frame_ms_median']:10.2f} "
      f"{render_ms:10.2f} {b['ratio']:8.3f} {b['gpu_ms_median']:10.2f}")
PY
done
echo "ratio = studio / engine (the studio's cost over the engine's frame); render_ms includes mesh loading and PNG writing"
