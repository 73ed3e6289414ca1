"""Shared fixtures of the Python package's tests (run by CTest as `python3 -m pytest`)."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


def in_ci():
    return os.environ.get("CI", "") not in ("", "0", "false")


def cli_path():
    path = os.environ.get("DEPICT_CLI")
    if not path:
        pytest.skip("DEPICT_CLI is not set (CTest sets it to the built depict)")
    return path


def run_cli(*args, expect=0):
    """Run the depict CLI; returns the CompletedProcess (text)."""
    p = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    assert p.returncode == expect, f"depict {' '.join(map(str, args))}: {p.returncode}\n{p.stderr}"
    return p


def data_file(relative):
    """A file of scripts/test-data.sh's cache (or the installed package's copy): skip without
    it, fail under CI (as tests/helpers.h's DEPICT_REQUIRE_DATA)."""
    cache = pathlib.Path(os.environ.get("DEPICT_TEST_DATA",
                                        pathlib.Path.home() / ".cache/depict/test-data"))
    for p in (cache / relative, pathlib.Path("/") / relative.removeprefix("deb/")):
        if p.is_file():
            return p
    if in_ci():
        pytest.fail(f"test data missing under CI: {relative}")
    pytest.skip(f"test data missing (run scripts/test-data.sh): {relative}")


def sketches_dir():
    """The real sketches (.scap): $DEPICT_SKETCHES or shared/data/sketches beside the source
    tree; skipped (never failed) without them."""
    for d in (os.environ.get("DEPICT_SKETCHES"), SOURCE_DIR.parent / "shared/data/sketches"):
        if d and pathlib.Path(d).is_dir() and any(pathlib.Path(d).glob("*.scap")):
            return pathlib.Path(d)
    pytest.skip("the real sketches are not here (CI has them in ../shared/data/sketches)")


@pytest.fixture
def chelsea():
    return data_file("deb/usr/lib/python3/dist-packages/skimage/data/chelsea.png")
