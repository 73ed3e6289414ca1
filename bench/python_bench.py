"""The Python package beside its Python peers, in one run (issue "Python: import depict").

  delta_e ciede2000 over 10^6 pairs       vs skimage.color.deltaE_ciede2000 (target ≥ 10×)
  convert sRGB→Lab over a 2048² picture    vs skimage.color.rgb2lab          (target ≥ 5×)
  palette of a 1-megapixel photo           vs sklearn.cluster.KMeans at the same number of
                                              colours: time and mean ΔE2000 pixel → nearest colour
  call overhead: a 1-stroke simplify        from Python vs the same call in C++ (target ≤ 20 µs)

Usage: PYTHONPATH=BUILD/python python3 bench/python_bench.py   (make bench runs it). Peers that
are not installed are skipped (scripts/install-deps.sh --bench installs sklearn).
"""

import os
import sys
import time

import numpy as np

import depict


def best(fn, repeat=3):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def row(name, ours, peer, peer_name, target=None):
    ratio = peer / ours if ours > 0 else float("inf")
    goal = f" (target ≥ {target}×: {'met' if ratio >= target else 'NOT met'})" if target else ""
    print(f"| {name} | {ours * 1e3:.1f} ms | {peer_name} {peer * 1e3:.1f} ms | {ratio:.1f}×{goal} |")


def main():
    rng = np.random.default_rng(1)
    print(f"depict {depict.__version__}, {os.cpu_count()} cores, numpy {np.__version__}")
    print("| benchmark | depict | peer | speed-up |\n|---|---|---|---|")
    try:
        import skimage.color as skc
    except ImportError:
        skc = None
        print("| (skimage not installed: colour peers skipped) | | | |")
    a = rng.uniform([0, -100, -100], [100, 100, 100], size=(1_000_000, 3))
    b = rng.uniform([0, -100, -100], [100, 100, 100], size=(1_000_000, 3))
    ours = best(lambda: depict.color.delta_e(a, b))
    if skc:
        row("delta_e ciede2000, 10^6 pairs", ours, best(lambda: skc.deltaE_ciede2000(a, b)),
            "skimage", 10)
    srgb = rng.random((2048, 2048, 3))
    ours = best(lambda: depict.color.convert(srgb, "srgb", "lab"))
    if skc:
        peer = best(lambda: skc.rgb2lab(srgb))
        row("convert sRGB→Lab, 2048² float64", ours, peer, "skimage", 5)
        u8 = (srgb * 255).astype(np.uint8)
        row("convert sRGB→Lab, 2048² uint8", best(lambda: depict.color.convert(u8, "srgb", "lab")),
            best(lambda: skc.rgb2lab(u8)), "skimage", 5)

    # Call overhead: one stroke of 8 points.
    t = np.linspace(0, 1, 8)
    d = depict.Drawing(100, 100, [depict.Stroke(np.stack([10 + 80 * t, 50 + 5 * t], 1))])
    n = 20000
    native = depict._depict._simplify_native_seconds(d, 5.0, n)
    t0 = time.perf_counter()
    for _ in range(n):
        depict.simplify(d, 5.0, progress=False)
    py = (time.perf_counter() - t0) / n
    print(f"| simplify, 1 stroke, per call | Python {py * 1e6:.1f} µs | C++ {native * 1e6:.1f} µs"
          f" | overhead {(py - native) * 1e6:.1f} µs (target ≤ 20 µs: "
          f"{'met' if py - native <= 20e-6 else 'NOT met'}) |")

    palette_vs_kmeans(rng)


def palette_vs_kmeans(rng):
    data = os.environ.get("DEPICT_TEST_DATA", os.path.expanduser("~/.cache/depict/test-data"))
    photo = None
    for p in (os.path.join(data, "deb/usr/lib/python3/dist-packages/skimage/data/astronaut.png"),
              "/usr/lib/python3/dist-packages/skimage/data/astronaut.png"):
        if os.path.isfile(p):
            photo = p
            break
    if photo is None:
        print("| palette: astronaut.png missing (scripts/test-data.sh) | | | |")
        return
    try:
        from sklearn.cluster import KMeans
    except ImportError:
        print("| palette: sklearn not installed (scripts/install-deps.sh --bench) | | | |")
        return
    # A 1-megapixel photo: the 512² astronaut scaled ×2 (each pixel four times; same colours).
    px = depict.read_image(photo).to_numpy()[:, :, :3]
    px = np.repeat(np.repeat(px, 2, axis=0), 2, axis=1)
    img = depict.Image.from_numpy(px)
    lab = depict.color.convert(px.reshape(-1, 3), "srgb", "lab")
    for k in (6, 12):
        t0 = time.perf_counter()
        pal = depict.palette(img, max_colors=k, progress=False)
        ours = time.perf_counter() - t0
        k_used = len(pal)
        t0 = time.perf_counter()
        km = KMeans(n_clusters=k_used, n_init=1, random_state=0).fit(lab)
        peer = time.perf_counter() - t0

        def mean_nearest(colors_lab):
            d = depict.color.delta_e(lab[:, None, :], colors_lab[None, :, :])
            return d.min(axis=1).mean()

        ours_de = mean_nearest(depict.color.convert(pal.colors, "srgb", "lab"))
        peer_de = mean_nearest(km.cluster_centers_)
        print(f"| palette, 1 MP astronaut, {k_used} colours (max {k}) | {ours:.2f} s, ΔE2000 "
              f"{ours_de:.2f} | KMeans {peer:.2f} s, ΔE2000 {peer_de:.2f} | "
              f"time ×{peer / ours:.2f} |")


if __name__ == "__main__":
    sys.exit(main())
