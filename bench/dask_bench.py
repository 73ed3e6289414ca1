"""depict.dask on a LocalCluster of this machine, in one run (issue "Beyond one machine").

  palette batch of 200 pictures          2 workers vs 1 worker (target ≥ 1.7× on 2 cores)
  per-item overhead of the engine        tiny items through Dask vs the same calls in a loop
                                         in-process (target ≤ 50 ms an item)
  state replay of a painterly frame      a frame replayed (visibility only, and exact: the last
                                         aging_frames + 2 before a shard) vs drawn, at 800×600
                                         (target ≤ 10 % of drawing it)

Usage: PYTHONPATH=BUILD/python python3 bench/dask_bench.py [--quick]   (make bench runs it).
Skipped where Dask distributed is not installed.
"""

import os
import pathlib
import statistics
import sys
import tempfile
import time

import numpy as np

import depict

try:
    import depict.dask as dd
except ImportError:  # pragma: no cover
    dd = None


def pictures(folder, n, size=(160, 120)):
    """n pictures of the same photographic content (crops of skimage's chelsea and astronaut
    at different offsets), so every item costs about the same."""
    from skimage import data

    sources = [data.chelsea(), data.astronaut()]
    rng = np.random.default_rng(3)
    w, h = size
    paths = []
    for i in range(n):
        src = sources[i % 2]
        y = int(rng.integers(0, src.shape[0] - h))
        x = int(rng.integers(0, src.shape[1] - w))
        p = folder / f"p{i:03d}.png"
        depict.Image.from_numpy(np.ascontiguousarray(src[y:y + h, x:x + w])).write(str(p))
        paths.append(p)
    return paths


def batch_seconds(paths, out, workers):
    with dd.connect(workers=workers) as c:
        c.submit(sum, [1]).result()  # the workers up
        c.run(lambda: __import__("depict"))  # the package imported on each
        t0 = time.perf_counter()
        recs = dd.palettes(paths, out, client=c, progress=False, max_colors=6)
        secs = time.perf_counter() - t0
    assert all(r["status"] == "ok" for r in recs), recs[:2]
    return secs, recs


def main():
    if dd is None:
        print("dask_bench: skipped (python3-distributed is not installed)")
        return 0
    quick = "--quick" in sys.argv
    n = 40 if quick else 200
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="depict-dask-bench-"))
    src = tmp / "in"
    src.mkdir()
    paths = pictures(src, n)
    print(f"machine: {os.cpu_count()} cores; {n} pictures of 160×120, palette max_colors=6")

    # 1. Speed-up with a second worker.
    times = {}
    for workers in (1, 2):
        out = tmp / f"out{workers}"
        out.mkdir()
        times[workers], recs = batch_seconds(paths, out, workers)
        per = statistics.median(r["seconds"] for r in recs)
        print(f"  palettes, {workers} worker(s): {times[workers]:.2f} s "
              f"({1000 * times[workers] / n:.1f} ms an item; median task {1000 * per:.1f} ms)")
    print(f"  speed-up 2 vs 1 worker: {times[1] / times[2]:.2f}× (target ≥ 1.7×)")

    # 2. Per-item overhead: tiny pictures, Dask vs a loop in this process.
    tiny = tmp / "tiny"
    tiny.mkdir()
    tiny_paths = []
    for i in range(n):  # two flat halves: a palette of two colours
        a = np.zeros((16, 16, 3), np.uint8)
        a[:, :8] = (i % 256, 40, 200)
        a[:, 8:] = (250, 200, 10)
        p = tiny / f"t{i:03d}.png"
        depict.Image.from_numpy(a).write(str(p))
        tiny_paths.append(p)
    loop_out = tmp / "tiny_loop"
    loop_out.mkdir()
    t0 = time.perf_counter()
    for p in tiny_paths:  # the same work: the palette, and its file written
        depict.palette(str(p), max_colors=3, progress=False).write(
            str(loop_out / (p.stem + ".palette.json")))
    loop = time.perf_counter() - t0
    out = tmp / "tiny_out"
    out.mkdir()
    with dd.connect(workers=1) as c:
        c.run(lambda: __import__("depict"))
        for chunk, label in ((1, "a task per item"), (None, "items in chunks")):
            for f in out.iterdir():
                f.unlink()
            t0 = time.perf_counter()
            dd.palettes(tiny_paths, out, client=c, progress=False, max_colors=3, chunk=chunk)
            through = time.perf_counter() - t0
            overhead = (through - loop) / n
            print(f"  per-item overhead (16×16 pictures, 1 worker, {label}): "
                  f"{1000 * through / n:.2f} ms an item through Dask vs {1000 * loop / n:.2f} ms "
                  f"in a loop: {1000 * overhead:.2f} ms (target ≤ 50 ms)")

    # 3. State replay of a painterly frame against drawing it.
    shot = dict(size=(800, 600), frames=240, camera={"path": "orbit:120+dolly:0.7"},
                progress=False)
    # A frame drawn: frames 0..5 less frame 0 alone (the set-up: context, mesh, trees).
    _, one = depict.render("builtin:torus", "painterly", frame_range=(0, 0), **shot)
    _, six = depict.render("builtin:torus", "painterly", frame_range=(0, 5), **shot)
    draw_per = (six["seconds"] - one["seconds"]) / 5
    aging = 8 + 2  # the preset's aging_frames + 2: replayed exactly before a shard
    replays = {}
    for start in (12, 40) if quick else (12, 40, 200):
        _, r = depict.render("builtin:torus", "painterly", frame_range=(start, start), **shot)
        replays[start] = r["replay_seconds"]
        per = r["replay_seconds"] / start
        print(f"  replay to frame {start}: {r['replay_seconds']:.2f} s, {1000 * per:.1f} ms a frame "
              f"= {100 * per / draw_per:.1f} % of drawing one ({1000 * draw_per:.0f} ms; the "
              f"last {aging} exact)")
    a, b = sorted(replays)[-2:]
    vis = (replays[b] - replays[a]) / (b - a)
    print(f"  a frame replayed for visibility only: {1000 * vis:.1f} ms = "
          f"{100 * vis / draw_per:.1f} % of drawing it (target ≤ 10 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
