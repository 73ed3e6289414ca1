"""The `depict demo` gallery's Python section: pictures made through `import depict`.

Usage: python3 python/examples/gallery.py OUT_DIR  (depict demo runs it with the package on
PYTHONPATH). Writes the pictures into OUT_DIR and prints a JSON list of
{"title", "image", "code"} on stdout: the code shown under each picture is the code that made it.
"""

import inspect
import json
import pathlib
import sys

import numpy as np

import depict


def xtoon_from_a_dict(out):
    style = {"renderer": "xtoon", "background": "#e9e4dc", "texture": "aerial_ramp",
             "detail": {"map": "depth", "r": 2.5}}
    frames, _ = depict.render("builtin:torus", style, size=(320, 240),
                              camera={"view": (0.4, -0.6, -1)})
    frames[0].write(str(out / "py_xtoon_dict.png"))
    return "py_xtoon_dict.png"


def lines_levels_of_detail(out):
    drawings, _ = depict.lines("builtin:pair", size=(320, 240))
    coarse = depict.simplify(drawings[0], [2.0, 8.0])[-1]
    coarse.clusters().write(str(out / "py_lines_lod.png"))
    return "py_lines_lod.png"


def palette_of_a_rendering(out):
    frames, _ = depict.render("builtin:sphere", "warm", size=(240, 180))
    pal = depict.palette(frames[0], max_colors=4, progress=False)
    pal.swatch(disc=80).write(str(out / "py_palette_swatch.png"))
    return "py_palette_swatch.png"


def recolour_by_array_edit(out):
    frames, _ = depict.render("builtin:cube", "warm", size=(240, 180))
    pal = depict.palette(frames[0], progress=False)
    img = depict.recolor(frames[0], pal, edits=["1:hue=+150", "2:hue=+150"], progress=False)
    # Arrays in and out: the original and the recoloured side by side.
    both = np.concatenate([frames[0].to_numpy(), img.to_numpy()], axis=1)
    depict.Image.from_numpy(both).write(str(out / "py_recolor.png"))
    return "py_recolor.png"


def pattern_from_arrays(out):
    ref = depict.Drawing(100, 100)
    for i in range(25):
        x, y = 10 + 20 * (i % 5), 10 + 20 * (i // 5)
        ref.append(depict.Stroke([[x, y], [x + 6, y + 6], [x + 12, y]], widths=1.2))
    pattern, _ = depict.synth(ref, 8.0, rect=(320, 200), variation=0.3, seed=5)
    pattern.write(str(out / "py_pattern.png"))
    return "py_pattern.png"


SHOTS = [
    (xtoon_from_a_dict, "X-Toon with the style as a Python dict (depth detail map)"),
    (lines_levels_of_detail, "Lines of two objects, simplified as a level-of-detail series"),
    (palette_of_a_rendering, "The palette of a rendering, as a swatch"),
    (recolour_by_array_edit, "Recoloured by palette edits; numpy puts before and after side by side"),
    (pattern_from_arrays, "A stroke pattern drawn from arrays, synthesised over a rectangle"),
]


def main(argv):
    out = pathlib.Path(argv[1])
    out.mkdir(parents=True, exist_ok=True)
    items = []
    for fn, title in SHOTS:
        image = fn(out)
        body = inspect.getsource(fn).split("\n", 1)[1]
        code = "\n".join(line[4:] for line in body.rstrip().splitlines()[:-1])
        items.append({"title": title, "image": image, "code": code})
    json.dump(items, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main(sys.argv)
