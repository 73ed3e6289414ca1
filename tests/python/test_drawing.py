"""depict.Drawing / Stroke and the acquisition verbs against the CLI: simplify, oversketch,
analyze, synth; files (SVG, .scap, Hershey) and bad input."""

import json

import numpy as np
import pytest

import depict
from conftest import SOURCE_DIR, data_file, run_cli, sketches_dir


def ring_drawing():
    """Twelve overlapping strokes round a circle, as a hand might draw one twice over."""
    d = depict.Drawing(200, 200)
    for k in range(12):
        t = np.linspace(0, 2 * np.pi / 3, 20) + k * np.pi / 6
        r = 70 + 3 * np.sin(7 * k)
        pts = np.stack([100 + r * np.cos(t), 100 + r * np.sin(t)], axis=1)
        d.append(depict.Stroke(pts, widths=2.0, id=k))
    return d


def test_strokes_are_arrays():
    pts = np.array([[0, 0], [10, 5], [20, 0]], dtype=np.float64)
    s = depict.Stroke(pts, widths=[1, 2, 3], pressures=0.5, colors=[1, 0, 0, 1],
                      category="hair", nature="crease", closed=True, id=4)
    np.testing.assert_array_equal(s.points, pts.astype(np.float32))
    np.testing.assert_array_equal(s.widths, [1, 2, 3])
    np.testing.assert_array_equal(s.pressures, [0.5] * 3)
    assert s.colors.shape == (3, 4) and (s.colors[:, 0] == 1).all()
    assert (s.category, s.nature, s.closed, s.id, len(s)) == ("hair", "crease", True, 4, 3)
    assert s.arc_length == pytest.approx(2 * np.hypot(10, 5) + 20)
    ro = pts.copy()
    ro.setflags(write=False)
    assert len(depict.Stroke(ro[::2])) == 2


@pytest.mark.parametrize("kwargs, message", [
    (dict(points=np.zeros((3, 3))), "shape"),
    (dict(points=[[0, 0], [np.nan, 1]]), "not finite"),
    (dict(points=[[0, 0], [1, 1]], widths=[1, 2, 3]), "per sample"),
    (dict(points=[[0, 0], [1, 1]], widths=-1), "≥ 0"),
    (dict(points=[[0, 0], [1, 1]], nature="squiggle"), "nature"),
    (dict(points=[[0, 0], [1, 1]], colors=[1, 0]), "per sample"),
])
def test_bad_strokes_are_input_errors(kwargs, message):
    with pytest.raises(depict.InputError, match=message):
        depict.Stroke(**kwargs)


def test_svg_round_trips_through_depict_draw(tmp_path):
    d = ring_drawing()
    path = tmp_path / "ring.svg"
    d.write(str(path))
    assert path.read_text() == d.to_svg() == d._repr_svg_()
    out = tmp_path / "drawn.svg"
    run_cli("draw", path, "-o", out)
    back = depict.Drawing.read(str(out))
    assert len(back) == len(d)
    for a, b in zip(back.strokes, d.strokes):
        np.testing.assert_allclose(a.points, b.points, atol=1e-3)
    png = tmp_path / "drawn.png"
    run_cli("draw", path, "-o", png)
    assert d.rasterize().to_png() == png.read_bytes()


def test_hershey_text_is_depict_draw(tmp_path):
    font = data_file("deb/usr/share/hershey-fonts/futural.jhf")
    d = depict.Drawing.read(str(font), text="depict", text_size=40)
    out = tmp_path / "t.svg"
    run_cli("draw", font, "--text", "depict", "--text-size", 40, "-o", out)
    assert d.to_svg() == out.read_text()
    with pytest.raises(depict.InputError, match="text"):
        depict.Drawing.read(str(font))


def test_simplify_is_depict_simplify(tmp_path):
    d = ring_drawing()
    src = tmp_path / "ring.svg"
    d.write(str(src))
    d = depict.Drawing.read(str(src))
    r = depict.simplify(d, 12.0, strategy="longest")
    out, rep = tmp_path / "s.svg", tmp_path / "s.json"
    run_cli("simplify", src, "-o", out, "--epsilon", 12, "--strategy", "longest", "--report", rep)
    assert r.drawing.to_svg() == out.read_text()
    cli = json.loads(rep.read_text())["levels"][0]
    for key in ("seconds", "output"):
        cli.pop(key, None)
    mine = dict(r.report)
    mine.pop("seconds")
    assert mine == cli
    assert 0 < len(r.drawing) < len(d)
    assert r.stroke_cluster.shape == (len(d),)
    assert len(r.clusters()) == len(d)


def test_automatic_scale_is_depict_simplify_without_epsilon(tmp_path):
    d = ring_drawing()
    src = tmp_path / "ring.svg"
    d.write(str(src))
    d = depict.Drawing.read(str(src))
    r = depict.simplify(d, corner_angle=60, overlap_turn=45, cover_angle=20)  # epsilon="auto"
    out, rep = tmp_path / "s.svg", tmp_path / "s.json"
    run_cli("simplify", src, "-o", out, "--corner-angle", 60, "--overlap-turn", 45,
            "--cover-angle", 20, "--report", rep)
    assert r.drawing.to_svg() == out.read_text()
    cli = json.loads(rep.read_text())["levels"][0]
    mine = dict(r.report)
    assert mine["epsilon_auto"] == cli["epsilon_auto"]
    assert mine["epsilon"] == cli["epsilon"] > 0
    assert cli["epsilon_auto"]["spacing"] > 0
    with pytest.raises(depict.InputError, match="auto"):
        depict.simplify(d, "fine")
    with pytest.raises(depict.InputError, match="corner"):
        depict.simplify(d, 10.0, corner_angle=0)
    with pytest.raises(depict.InputError, match="cover"):
        depict.simplify(d, 10.0, cover_angle=95)


def test_lod_series_is_depict_simplify_lod(tmp_path):
    d = ring_drawing()
    src = tmp_path / "ring.svg"
    d.write(str(src))
    d = depict.Drawing.read(str(src))
    levels = depict.simplify(d, [4.0, 12.0, 30.0])
    assert len(levels) == 3
    run_cli("simplify", src, "-o", tmp_path / "l.svg", "--lod", "4,12,30")
    for i, lv in enumerate(levels):
        assert lv.drawing.to_svg() == (tmp_path / f"l_{i:04d}.svg").read_text()
    counts = [len(lv.drawing) for lv in levels]
    assert counts == sorted(counts, reverse=True)
    with pytest.raises(depict.InputError, match="increase"):
        depict.simplify(d, [12.0, 4.0])


def test_coarsen_is_the_next_level_of_depict_simplify_lod(tmp_path):
    d = ring_drawing()
    src = tmp_path / "ring.svg"
    d.write(str(src))
    d = depict.Drawing.read(str(src))
    fine = depict.simplify(d, 4.0)
    coarse = depict.coarsen(fine, 12.0)
    run_cli("simplify", src, "-o", tmp_path / "l.svg", "--lod", "4,12")
    assert coarse.drawing.to_svg() == (tmp_path / "l_0001.svg").read_text()
    # Clusters in the original strokes: each stroke's fine line, then that line's coarse one.
    assert len(coarse.stroke_cluster) == len(d)
    assert len(coarse.drawing) <= len(fine.drawing)
    with pytest.raises(depict.InputError, match="larger scale"):
        depict.coarsen(fine, 2.0)


def test_real_sketch_against_the_artists_clusters(tmp_path):
    scap = sorted(sketches_dir().glob("*.scap"))[0]
    d = depict.Drawing.read(str(scap))
    r = depict.simplify(d, 8.0)
    out, rep = tmp_path / "s.svg", tmp_path / "s.json"
    run_cli("simplify", scap, "-o", out, "--epsilon", 8, "--report", rep)
    assert r.drawing.to_svg() == out.read_text()
    cli = json.loads(rep.read_text())["levels"][0]
    assert r.report["adjusted_rand_index"] == cli["adjusted_rand_index"]


def test_oversketch_is_depict_oversketch(tmp_path):
    base = ring_drawing()
    sketch = depict.Drawing(200, 200)
    t = np.linspace(0, np.pi, 30)
    sketch.append(depict.Stroke(np.stack([100 + 71 * np.cos(t), 100 + 71 * np.sin(t)], 1), widths=2))
    b, s = tmp_path / "b.svg", tmp_path / "k.svg"
    base.write(str(b))
    sketch.write(str(s))
    r = depict.oversketch(depict.Drawing.read(str(b)), depict.Drawing.read(str(s)), 10.0)
    out = tmp_path / "o.svg"
    run_cli("oversketch", b, s, "-o", out, "--epsilon", 10)
    assert r.drawing.to_svg() == out.read_text()


def test_analyze_and_synth_are_the_cli(tmp_path):
    # A reference pattern: short parallel dashes in a grid.
    ref = depict.Drawing(120, 120)
    k = 0
    for y in range(10, 110, 20):
        for x in range(10, 110, 20):
            ref.append(depict.Stroke([[x, y], [x + 8, y + 3]], widths=1.5, id=k))
            k += 1
    src = tmp_path / "ref.svg"
    ref.write(str(src))
    ref = depict.Drawing.read(str(src), fills="outline")
    a = depict.analyze(ref, 6.0)
    p = run_cli("analyze", src, "-e", 6, "-o", tmp_path / "a.svg", "--json")
    cli = json.loads(p.stdout)
    for key in ("elements", "mean_length", "mean_spacing", "area", "alternation"):
        assert a.report[key] == cli[key], key
    assert a.element_count == len(cli["elements"]) == 25
    assert a.drawing().to_svg() == (tmp_path / "a.svg").read_text()

    out, rep = tmp_path / "s.svg", tmp_path / "s.json"
    run_cli("synth", src, "-e", 6, "--rect", "200x150", "--seed", 3, "-o", out, "--report", rep)
    d, report = depict.synth(ref, 6.0, rect=(200, 150), seed=3)
    assert d.to_svg() == out.read_text()
    cli = json.loads(rep.read_text())
    cli.pop("seconds"), report.pop("seconds")
    assert report == cli
    other, _ = depict.synth(ref, 6.0, rect=(200, 150), seed=4)
    assert other.to_svg() != d.to_svg()


def test_bad_acquisition_arguments_are_input_errors(tmp_path):
    d = ring_drawing()
    with pytest.raises(depict.InputError, match="strategy"):
        depict.simplify(d, 10.0, strategy="median")
    with pytest.raises(depict.InputError, match="scale"):
        depict.analyze(d, -1.0)
    with pytest.raises(depict.InputError, match="exactly one"):
        depict.synth(d, 5.0)
    with pytest.raises(depict.InputError, match="exactly one"):
        depict.synth(d, 5.0, rect=(10, 10), path=d)
    with pytest.raises(depict.InputError, match="unsupported"):
        depict.Drawing.read(str(tmp_path / "x.pdf"))
    bad = tmp_path / "bad.svg"
    bad.write_text("<svg><path d='M 0 0 L")
    with pytest.raises(depict.InputError, match="bad.svg"):
        depict.Drawing.read(str(bad))
