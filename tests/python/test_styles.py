"""Styles and toon textures from Python: the schema, checked style documents, X-Toon textures,
against depict styles / depict toon-texture."""

import json

import pytest

import depict
from conftest import run_cli


def test_schema_is_depict_styles_schema():
    p = run_cli("styles", "--schema")
    assert depict.style_schema() == json.loads(p.stdout)


def test_presets_are_listed_and_load():
    names = depict.style_presets()
    assert {"toon", "lambert", "painterly", "halftone", "xtoon-dof-blur"} <= set(names)
    doc = depict.load_style("warm")
    assert doc["shading"] == "toon" and len(doc["toon"]["ramp"]) == 4


def test_a_bad_style_names_its_json_path():
    with pytest.raises(depict.InputError, match=r"xtoon\.detail|detail"):
        depict.load_style({"renderer": "xtoon", "detail": {"map": "nowhere"}})
    with pytest.raises(depict.InputError, match="style"):
        depict.load_style(42)


def test_toon_texture_is_depict_toon_texture(tmp_path):
    out = tmp_path / "t.png"
    run_cli("toon-texture", "dof_blur", "-o", out)
    assert depict.toon_texture("dof_blur").to_png() == out.read_bytes()
    run_cli("toon-texture", "dof_blur", "-o", out, "--resize", "64x32")
    small = depict.toon_texture("dof_blur", resize=(64, 32))
    assert (small.width, small.height) == (64, 32) and small.to_png() == out.read_bytes()
    with pytest.raises(depict.InputError):
        depict.toon_texture(str(tmp_path / "missing.json"))


def test_every_public_name_is_documented_and_stubbed():
    import pathlib
    stub = (pathlib.Path(depict.__file__).parent / "__init__.pyi").read_text()
    for name in depict.__all__:
        obj = getattr(depict, name)
        if name.startswith("__"):
            continue
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__.strip()) > 20, name
        assert (f"def {name}(" in stub or f"class {name}" in stub
                or f"import {name}" in stub or f"{name} as {name}" in stub), name
    assert "tolerance" in depict.palette.__doc__ and "sigma_d" in depict.palette.__doc__
