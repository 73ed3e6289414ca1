"""docs/python.md's walkthrough, run as written: every ```python block in order, in one
namespace, in an empty folder. A walkthrough that no longer runs fails here."""

import os
import re

from conftest import SOURCE_DIR


def blocks():
    text = (SOURCE_DIR / "docs/python.md").read_text()
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_the_walkthrough_runs(tmp_path, capsys):
    code = blocks()
    assert len(code) >= 6
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        namespace = {}
        for i, block in enumerate(code):
            exec(compile(block, f"docs/python.md block {i + 1}", "exec"), namespace)
    finally:
        os.chdir(cwd)
    out = capsys.readouterr().out
    assert "2.0425" in out  # Sharma's first pair
    assert "refused: --kernel must be flat or epanechnikov" in out
    for name in ("torus_xtoon.png", "torus_lines_simplified.svg", "dashes.png", "warm.json",
                 "warm_swatch.png", "torus_recoloured.png"):
        assert (tmp_path / name).stat().st_size > 0, name
