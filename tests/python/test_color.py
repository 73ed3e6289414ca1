"""depict.color over arrays: the CLI's values, Sharma's CIEDE2000 table, skimage's functions,
broadcasting, layouts and bad input."""

import json

import numpy as np
import pytest

import depict
from conftest import run_cli

# Sharma, Wu & Dalal (2005), Table 1: L1 a1 b1 L2 a2 b2 ΔE00 (the 34 pairs).
SHARMA = np.array([
    [50.0000, 2.6772, -79.7751, 50.0000, 0.0000, -82.7485, 2.0425],
    [50.0000, 3.1571, -77.2803, 50.0000, 0.0000, -82.7485, 2.8615],
    [50.0000, 2.8361, -74.0200, 50.0000, 0.0000, -82.7485, 3.4412],
    [50.0000, -1.3802, -84.2814, 50.0000, 0.0000, -82.7485, 1.0000],
    [50.0000, -1.1848, -84.8006, 50.0000, 0.0000, -82.7485, 1.0000],
    [50.0000, -0.9009, -85.5211, 50.0000, 0.0000, -82.7485, 1.0000],
    [50.0000, 0.0000, 0.0000, 50.0000, -1.0000, 2.0000, 2.3669],
    [50.0000, -1.0000, 2.0000, 50.0000, 0.0000, 0.0000, 2.3669],
    [50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0009, 7.1792],
    [50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0010, 7.1792],
    [50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0011, 7.2195],
    [50.0000, 2.4900, -0.0010, 50.0000, -2.4900, 0.0012, 7.2195],
    [50.0000, -0.0010, 2.4900, 50.0000, 0.0009, -2.4900, 4.8045],
    [50.0000, -0.0010, 2.4900, 50.0000, 0.0010, -2.4900, 4.8045],
    [50.0000, -0.0010, 2.4900, 50.0000, 0.0011, -2.4900, 4.7461],
    [50.0000, 2.5000, 0.0000, 50.0000, 0.0000, -2.5000, 4.3065],
    [50.0000, 2.5000, 0.0000, 73.0000, 25.0000, -18.0000, 27.1492],
    [50.0000, 2.5000, 0.0000, 61.0000, -5.0000, 29.0000, 22.8977],
    [50.0000, 2.5000, 0.0000, 56.0000, -27.0000, -3.0000, 31.9030],
    [50.0000, 2.5000, 0.0000, 58.0000, 24.0000, 15.0000, 19.4535],
    [50.0000, 2.5000, 0.0000, 50.0000, 3.1736, 0.5854, 1.0000],
    [50.0000, 2.5000, 0.0000, 50.0000, 3.2972, 0.0000, 1.0000],
    [50.0000, 2.5000, 0.0000, 50.0000, 1.8634, 0.5757, 1.0000],
    [50.0000, 2.5000, 0.0000, 50.0000, 3.2592, 0.3350, 1.0000],
    [60.2574, -34.0099, 36.2677, 60.4626, -34.1751, 39.4387, 1.2644],
    [63.0109, -31.0961, -5.8663, 62.8187, -29.7946, -4.0864, 1.2630],
    [61.2901, 3.7196, -5.3901, 61.4292, 2.2480, -4.9620, 1.8731],
    [35.0831, -44.1164, 3.7933, 35.0232, -40.0716, 1.5901, 1.8645],
    [22.7233, 20.0904, -46.6940, 23.0331, 14.9730, -42.5619, 2.0373],
    [36.4612, 47.8580, 18.3852, 36.2715, 50.5065, 21.2231, 1.4146],
    [90.8027, -2.0831, 1.4410, 91.1528, -1.6435, 0.0447, 1.4441],
    [90.9257, -0.5406, -0.9208, 88.6381, -0.8985, -0.7239, 1.5381],
    [6.7747, -0.2908, -2.4247, 5.8714, -0.0985, -2.2286, 0.6377],
    [2.0776, 0.0795, -1.1350, 0.9033, -0.0636, -0.5514, 0.9082],
])


def test_sharma_table_through_the_array_api():
    got = depict.color.delta_e(SHARMA[:, 0:3], SHARMA[:, 3:6])
    assert got.shape == (34,)
    np.testing.assert_allclose(got, SHARMA[:, 6], atol=5e-5)
    # Symmetric in its arguments.
    np.testing.assert_allclose(depict.color.delta_e(SHARMA[:, 3:6], SHARMA[:, 0:3]), got, atol=1e-12)


def test_convert_matches_the_cli():
    p = run_cli("color", "convert", "--from", "srgb", "--to", "lab", "--json",
                "255", "128", "0", "12", "200", "99")
    cli = np.array([r["output"] for r in json.loads(p.stdout)])
    u8 = depict.color.convert(np.array([[255, 128, 0], [12, 200, 99]], dtype=np.uint8), "srgb", "lab")
    fl = depict.color.convert(np.array([[255, 128, 0], [12, 200, 99]]) / 255.0, "srgb", "lab")
    np.testing.assert_array_equal(u8, cli)
    np.testing.assert_array_equal(fl, cli)
    p = run_cli("color", "convert", "--from", "lab", "--to", "din99b", "--json", "50", "20", "-30")
    cli = np.array(json.loads(p.stdout)[0]["output"])
    np.testing.assert_array_equal(depict.color.convert([50, 20, -30], "lab", "din99b"), cli)


def test_delta_e_matches_the_cli_for_every_metric():
    a, b = [50.0, 2.6772, -79.7751], [61.0, -5.0, 29.0]
    for metric in ("cie76", "cie94", "ciede2000", "din99", "din99b", "din99c", "din99d", "din99o"):
        p = run_cli("color", "delta", "--metric", metric, "--json", *a, *b)
        cli = json.loads(p.stdout)["delta_e"]
        assert depict.color.delta_e(a, b, metric) == pytest.approx(cli, abs=1e-12), metric


def test_round_trips_and_shapes():
    rng = np.random.default_rng(1)
    srgb = rng.random((4, 5, 6, 3))
    for space in depict.color.space_names():
        there = depict.color.convert(srgb, "srgb", space)
        assert there.shape == srgb.shape and there.dtype == np.float64
        np.testing.assert_allclose(depict.color.convert(there, space, "srgb"), srgb, atol=1e-9)


def test_broadcasting_like_numpy():
    rng = np.random.default_rng(2)
    a = rng.uniform([0, -80, -80], [100, 80, 80], size=(5, 1, 3))
    b = rng.uniform([0, -80, -80], [100, 80, 80], size=(4, 3))
    d = depict.color.delta_e(a, b)
    assert d.shape == (5, 4)
    for i in range(5):
        for j in range(4):
            assert d[i, j] == depict.color.delta_e(a[i, 0], b[j])
    # One colour against many.
    assert depict.color.delta_e(b[0], b).shape == (4,)
    assert depict.color.delta_e(b[0], b)[0] == 0.0


def test_non_contiguous_and_read_only_arrays():
    rng = np.random.default_rng(3)
    big = rng.uniform(0, 1, size=(10, 8, 3))
    view = big[::2, ::3]  # strided
    assert not view.flags.c_contiguous
    np.testing.assert_array_equal(depict.color.convert(view, "srgb", "lab"),
                                  depict.color.convert(view.copy(), "srgb", "lab"))
    fortran = np.asfortranarray(big.reshape(-1, 3))
    np.testing.assert_array_equal(depict.color.convert(fortran, "srgb", "xyz"),
                                  depict.color.convert(big.reshape(-1, 3), "srgb", "xyz"))
    ro = big.copy()
    ro.setflags(write=False)
    lab = depict.color.convert(ro, "srgb", "lab")
    assert lab.flags.writeable
    np.testing.assert_array_equal(ro, big)  # the input untouched
    d = depict.color.delta_e(lab[:, :, :], lab[::-1])
    assert d.shape == (10, 8)


@pytest.mark.parametrize("bad, message", [
    (np.zeros((4, 2)), "shape"),
    (np.zeros((3, 4)), "shape"),
    (np.array([1.0, np.nan, 0.0]), "not finite"),
    (np.array([1.0, np.inf, 0.0]), "not finite"),
    (np.array(["a", "b", "c"]), "dtype"),
    (np.zeros(3, dtype=complex), "dtype"),
])
def test_bad_arrays_are_input_errors(bad, message):
    with pytest.raises(depict.InputError, match=message):
        depict.color.convert(bad, "srgb", "lab")
    with pytest.raises(ValueError, match=message):  # InputError is a ValueError
        depict.color.delta_e(bad, [50, 0, 0])


def test_bad_names_and_shapes_are_input_errors():
    with pytest.raises(depict.InputError, match="rgbx"):
        depict.color.convert([1, 0, 0], "rgbx", "lab")
    with pytest.raises(depict.InputError):
        depict.color.delta_e([50, 0, 0], [50, 0, 0], "cie2077")
    with pytest.raises(depict.InputError, match="broadcast"):
        depict.color.delta_e(np.zeros((3, 3)), np.zeros((4, 3)))
    with pytest.raises(depict.InputError, match="> 0"):
        depict.color.delta_e([50, 0, 0], [50, 0, 0], kL=0)


def test_agrees_with_skimage_on_random_lab():
    skc = pytest.importorskip("skimage.color")
    rng = np.random.default_rng(4)
    a = rng.uniform([0, -100, -100], [100, 100, 100], size=(20000, 3))
    b = rng.uniform([0, -100, -100], [100, 100, 100], size=(20000, 3))
    np.testing.assert_allclose(depict.color.delta_e(a, b, "ciede2000"),
                               skc.deltaE_ciede2000(a, b), atol=1e-6)
    np.testing.assert_allclose(depict.color.delta_e(a, b, "cie76"), skc.deltaE_cie76(a, b),
                               atol=1e-6)
    # Near pairs too, where the hue terms matter most.
    near = a + rng.normal(0, 1.0, size=a.shape)
    np.testing.assert_allclose(depict.color.delta_e(a, near), skc.deltaE_ciede2000(a, near),
                               atol=1e-6)
    # CIELAB ⇄ LCh, whose definitions do not depend on white points or matrices.
    lch = depict.color.convert(a, "lab", "lch")
    sk = skc.lab2lch(a)
    np.testing.assert_allclose(lch[:, :2], sk[:, :2], atol=1e-6)
    turn = np.angle(np.exp(1j * (np.radians(lch[:, 2]) - sk[:, 2])))  # the difference, wrapped
    np.testing.assert_allclose(turn, 0.0, atol=1e-6)
