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

# The canvas stays live (issue: the studio for drawings): the largest real sketch (ring, 395
# strokes) and the one with the most strokes (LbkSmart03, 476), ε moved by a
# slider (6 → 7 → 7.7 → 8.5) as a user does: from the change to the exact result on screen
# (latency, the window running meanwhile), to the preview that reuses the previous level
# (simplify::coarsen), and the window's frames meanwhile (each one's time from waking to the
# swap: the window draws on input and on the worker's results); the same moves with the preview
# off and with auto (the default: a preview only where the exact result takes over 100 ms); and
# one over-sketched stroke merged (target: ≤ 100 ms each).
SKETCHES="${DEPICT_SKETCHES:-$(cd "$(dirname "$0")/../.." && pwd)/shared/data/sketches}"
if [ -f "$SKETCHES/ring_SA_cluster.scap" ]; then
  for sketch in "$SKETCHES/ring_SA_cluster.scap" "$SKETCHES/LbkSmart03_SA_cluster.scap"; do
  for preview in on off auto; do
    "${RUN[@]}" "$DEPICT" studio "$sketch" -q --exec \
      "option preview $preview; epsilon 6; wait-frames 60; report $work/a.json; epsilon 7; wait-frames 60; report $work/b.json; epsilon 7.7; wait-frames 60; report $work/c.json; epsilon 8.5; wait-frames 60; report $work/d.json; wait-frames 30; report $work/i.json; stroke 100,100 160,120 220,130 300,160; save-report $work/s.json; quit"
    python3 - "$work" "$sketch" "$preview" <<'PY'
import json, sys, os
w, preview = sys.argv[1], sys.argv[3]
r = [json.load(open(f"{w}/{n}.json")) for n in "bcd"]
idle = json.load(open(f"{w}/i.json"))
s = json.load(open(f"{w}/s.json"))
lat = " / ".join(f"{x['latency_ms']:.0f}" for x in r)
job = " / ".join(f"{x['simplify_ms']:.0f}" for x in r)
line = (f"canvas on {os.path.basename(sys.argv[2])} ({r[0]['input_lines']} strokes), preview {preview}: "
        f"exact result on screen {lat} ms after the move (simplification {job} ms)")
if preview != "off" and all(x["preview_latency_ms"] > 0 for x in r):
    line += ", preview on screen " + " / ".join(f"{x['preview_latency_ms']:.0f}" for x in r) + " ms"
line += (f"; frames while working: {idle['busy_frames']}, mean {idle['busy_frame_ms_mean']:.1f} ms, "
         f"p95 {idle['busy_frame_ms_p95']:.1f} ms; idle frame {idle['window_frame_ms']:.1f} ms; "
         f"one over-sketched stroke merged in {s['stroke_ms']:.1f} ms")
print(line)
PY
  done
  done
else
  echo "canvas: no real sketches (DEPICT_SKETCHES); skipped"
fi

# The palette tool keeps the window live (issue: the studio for drawings and pictures): a
# 1-megapixel picture's palette recomputed after a slider move runs off the UI thread; the
# window's frame times meanwhile (target: ≥ 30 fps, frames ≤ 33 ms) and the recomputation's.
"$DEPICT" render builtin:pair --style warm --size 1155x866 -o "$work/mp.png" -q
"${RUN[@]}" "$DEPICT" studio "$work/mp.png" -q --exec \
  "palette tolerance 4; wait-frames 2; palette tolerance 5; wait-frames 400; report $work/p.json; quit"
python3 - "$work/p.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
fps = 1000 / r["busy_frame_ms_mean"] if r["busy_frame_ms_mean"] else float("inf")
print(f"palette tool, 1 MP picture: recomputed in {r['recompute_ms']:.0f} ms; "
      f"{r['busy_frames']} window frames meanwhile, mean {r['busy_frame_ms_mean']:.1f} ms "
      f"({fps:.0f} fps), p95 {r['busy_frame_ms_p95']:.1f} ms, max {r['busy_frame_ms_max']:.1f} ms")
PY
