"""depict.Image ⇄ numpy: layouts, dtypes, the PNG bytes the CLI writes, bad arrays."""

import numpy as np
import pytest

import depict


def test_uint8_round_trip_is_exact():
    rng = np.random.default_rng(5)
    rgba = rng.integers(0, 256, size=(7, 9, 4), dtype=np.uint8)
    img = depict.Image.from_numpy(rgba)
    assert (img.width, img.height) == (9, 7)
    np.testing.assert_array_equal(img.to_numpy(), rgba)
    rgb = rgba[:, :, :3]
    out = depict.Image.from_numpy(rgb).to_numpy()
    np.testing.assert_array_equal(out[:, :, :3], rgb)
    assert (out[:, :, 3] == 255).all()


def test_grey_and_grey_alpha():
    g = np.arange(12, dtype=np.uint8).reshape(3, 4) * 20
    out = depict.Image.from_numpy(g).to_numpy()
    for c in range(3):
        np.testing.assert_array_equal(out[:, :, c], g)
    ga = np.stack([g, 255 - g], axis=-1)
    out = depict.Image.from_numpy(ga).to_numpy()
    np.testing.assert_array_equal(out[:, :, 0], g)
    np.testing.assert_array_equal(out[:, :, 3], 255 - g)


def test_uint16_and_float_inputs_agree_with_uint8():
    rng = np.random.default_rng(6)
    u8 = rng.integers(0, 256, size=(5, 6, 3), dtype=np.uint8)
    u16 = u8.astype(np.uint16) * 257  # the same values on the 16-bit scale
    f = u8.astype(np.float32) / 255.0
    ref = depict.Image.from_numpy(u8).to_numpy()
    np.testing.assert_array_equal(depict.Image.from_numpy(u16).to_numpy(), ref)
    np.testing.assert_array_equal(depict.Image.from_numpy(f).to_numpy(), ref)
    np.testing.assert_array_equal(depict.Image.from_numpy(f.astype(np.float64)).to_numpy(), ref)


def test_linear_space_and_zero_copy_buffer():
    lin = np.zeros((2, 3, 4), dtype=np.float32)
    lin[..., 0] = 0.5
    lin[..., 3] = 1.0
    img = depict.Image.from_numpy(lin, space="linear")
    view = np.asarray(img)
    assert view.shape == (2, 3, 4) and view.dtype == np.float32
    np.testing.assert_array_equal(view, lin)
    view[0, 0, 1] = 0.25  # the same memory as the image
    assert img.to_numpy("float32", "linear")[0, 0, 1] == 0.25
    # sRGB of linear 0.5 is 0.7354 (code 188).
    assert img.to_numpy()[1, 1, 0] == 188
    np.testing.assert_allclose(img.to_numpy("float32")[1, 1, 0], 0.735357, atol=1e-5)


def test_non_contiguous_and_read_only_input():
    rng = np.random.default_rng(7)
    big = rng.integers(0, 256, size=(10, 12, 3), dtype=np.uint8)
    view = big[::2, ::3]
    ro = view.copy()
    ro.setflags(write=False)
    a = depict.Image.from_numpy(view).to_numpy()
    b = depict.Image.from_numpy(ro).to_numpy()
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a[:, :, :3], view)


def test_png_bytes_are_the_written_file(tmp_path):
    rng = np.random.default_rng(8)
    img = depict.Image.from_numpy(rng.integers(0, 256, size=(16, 16, 4), dtype=np.uint8))
    path = tmp_path / "x.png"
    img.write(str(path))
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert img.to_png() == data == img._repr_png_()
    back = depict.Image.read(str(path))
    np.testing.assert_array_equal(back.to_numpy(), img.to_numpy())


def test_read_matches_another_decoder(chelsea):
    skio = pytest.importorskip("skimage.io")
    ours = depict.read_image(chelsea).to_numpy()
    theirs = skio.imread(str(chelsea))
    np.testing.assert_array_equal(ours[:, :, :3], theirs[:, :, :3])


@pytest.mark.parametrize("bad, message", [
    (np.zeros((4, 4, 5), dtype=np.uint8), "channels"),
    (np.zeros((4,), dtype=np.uint8), "H×W"),
    (np.zeros((0, 4, 3), dtype=np.uint8), "empty"),
    (np.zeros((4, 4, 3), dtype=np.int64), "dtype"),
    (np.zeros((4, 4, 3), dtype=complex), "dtype"),
    (np.full((4, 4, 3), np.nan), "not finite"),
])
def test_bad_arrays_are_input_errors(bad, message):
    with pytest.raises(depict.InputError, match=message):
        depict.Image.from_numpy(bad)


def test_bad_files_and_options(tmp_path):
    with pytest.raises(depict.InputError, match="nothing.png"):
        depict.Image.read(str(tmp_path / "nothing.png"))
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not a png at all")
    with pytest.raises(depict.InputError, match="junk.png"):
        depict.Image.read(str(junk))
    img = depict.Image(4, 4)
    with pytest.raises(depict.InputError):
        img.to_numpy("int32")
    with pytest.raises(depict.InputError):
        depict.Image.from_numpy(np.zeros((2, 2, 3)), space="cmyk")
