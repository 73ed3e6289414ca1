"""depict.palette and depict.recolor against depict palette / recolor; the GIL released during
long work, progress callbacks, Ctrl-C, and bad options with the CLI's messages."""

import _thread
import threading
import time

import numpy as np
import pytest

import depict
from conftest import run_cli


def test_palette_files_are_depict_palette(tmp_path, chelsea):
    pal = depict.palette(str(chelsea), max_colors=6)
    out, gpl, sw = tmp_path / "p.json", tmp_path / "p.gpl", tmp_path / "s.png"
    run_cli("palette", chelsea, "-o", out, "--swatch", sw, "--max-colors", 6)
    run_cli("palette", chelsea, "-o", gpl, "--max-colors", 6)
    assert pal.to_json() == out.read_text()
    assert pal.to_gpl() == gpl.read_text()
    assert pal.swatch().to_png() == sw.read_bytes()
    assert 1 <= len(pal) <= 6
    shares = [p.share for p in pal.prototypes]
    assert sum(shares) == pytest.approx(1.0)
    p0 = pal.prototypes[0]
    assert p0.covariance.shape == (3, 3) and np.allclose(p0.covariance, p0.covariance.T)
    np.testing.assert_allclose(np.linalg.norm(p0.axes, axis=1), 1.0, atol=1e-9)
    assert p0.hex.startswith("#") and p0.term
    assert "<svg" in pal._repr_html_() and p0.hex in pal._repr_html_()
    # The file written by Palette.write and read back.
    mine = tmp_path / "mine.json"
    pal.write(str(mine))
    assert mine.read_text() == out.read_text()
    back = depict.Palette.read(str(mine))
    np.testing.assert_allclose(back.colors, pal.colors, atol=1e-12)


def test_palette_of_an_array_is_the_palette_of_the_file(chelsea):
    img = depict.read_image(chelsea)
    a = depict.palette(img.to_numpy()[:, :, :3], max_colors=5)
    b = depict.palette(chelsea, max_colors=5)
    np.testing.assert_array_equal(a.colors, b.colors)


def test_recolor_is_depict_recolor(tmp_path, chelsea):
    out = tmp_path / "r.png"
    run_cli("recolor", chelsea, "--edit", "1:hue=+40", "--edit", "2:lightness=+10", "-o", out)
    img = depict.recolor(str(chelsea), edits=["1:hue=+40", "2:lightness=+10"])
    assert img.to_png() == out.read_bytes()
    # With the palette given, nothing is extracted again: the same picture.
    pal = depict.palette(chelsea)
    again = depict.recolor(depict.read_image(chelsea), pal, edits=["1:hue=+40", "2:lightness=+10"])
    assert again.to_png() == out.read_bytes()
    with pytest.raises(depict.InputError, match="prototype 9999 does not exist"):
        depict.recolor(str(chelsea), pal, edits=["9999:hue=+1"])
    with pytest.raises(depict.InputError, match="exactly one"):
        depict.recolor(str(chelsea), pal)


def test_max_colors_by_tolerance_is_depict_palette_and_no_better_than_the_fit(tmp_path, chelsea):
    out = tmp_path / "t.json"
    run_cli("palette", chelsea, "-o", out, "--max-colors", 6, "--max-colors-by", "tolerance")
    thesis = depict.palette(chelsea, max_colors=6, max_colors_by="tolerance")
    assert thesis.to_json() == out.read_text()
    fit = depict.palette(chelsea, max_colors=6)
    # The mean CIEDE2000 from every pixel to its nearest colour, computed here with numpy.
    px = depict.read_image(chelsea).to_numpy("float32")[:, :, :3]
    lab = depict.color.convert(px, "srgb", "lab")
    def score(pal):
        cols = depict.color.convert(np.array([p.srgb for p in pal.prototypes]), "srgb", "lab")
        d = depict.color.delta_e(lab[:, :, None, :], cols[None, None, :, :], metric="ciede2000")
        return d.min(axis=2).mean()
    assert len(fit) == 6
    assert score(fit) < score(thesis)


@pytest.mark.parametrize("kwargs, flag", [
    (dict(kernel="box"), "--kernel"),
    (dict(speedup="warp"), "--speedup"),
    (dict(metric="ciede2000"), "--metric"),
    (dict(max_colors=-1), "--max-colors"),
    (dict(max_colors_by="median"), "--max-colors-by"),
])
def test_bad_options_give_the_cli_message(chelsea, kwargs, flag):
    (key, value), = kwargs.items()
    p = run_cli("palette", chelsea, "--json", flag, value, expect=2)
    cli_message = p.stderr.strip().removeprefix("depict: error: ")
    with pytest.raises(depict.InputError) as e:
        depict.palette(chelsea, **kwargs)
    assert str(e.value) == cli_message


def doubled(path):
    """The picture at twice its size (each pixel four times): about a second of mean shift."""
    px = depict.read_image(path).to_numpy()[:, :, :3]
    return depict.Image.from_numpy(np.repeat(np.repeat(px, 2, axis=0), 2, axis=1))


def test_the_gil_is_released_while_a_palette_is_extracted(chelsea):
    img = doubled(chelsea)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.02)
    start = time.perf_counter()
    depict.palette(img, progress=False)
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # A thread that holds the GIL for the whole call leaves no tick inside it.
    assert end - start > 0.2
    assert len(during) >= 20, (len(during), end - start)


def test_progress_callback_sees_the_work(chelsea):
    seen = []
    depict.palette(chelsea, progress=lambda label, done, total: seen.append((label, done, total)))
    assert seen and all(label == "mean shift" for label, _, _ in seen)
    dones = [d for _, d, _ in seen]
    assert dones == sorted(dones) and dones[-1] == seen[-1][2]


def test_an_error_in_the_callback_stops_the_work_and_is_raised(chelsea):
    calls = []

    def cb(label, done, total):
        calls.append(done)
        if done > 0:
            raise RuntimeError("stop here")

    img = doubled(chelsea)
    with pytest.raises(RuntimeError, match="stop here"):
        depict.palette(img, progress=cb)
    assert 0 < calls[-1] < img.height  # stopped before the last row


def test_ctrl_c_interrupts_long_work_cleanly(chelsea):
    img = doubled(chelsea)
    timer = threading.Timer(0.2, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        depict.palette(img, progress=False)
    stopped = time.perf_counter() - start
    timer.join()
    full_start = time.perf_counter()
    pal = depict.palette(img, progress=False)  # still usable after
    full = time.perf_counter() - full_start
    assert len(pal) > 0
    assert stopped < full  # it stopped before the work was done
