"""depict: expressive rendering and style acquisition, from Python.

The same C++ library as the ``depict`` command line and ``depict studio``: what a function here
returns is what the matching verb writes for the same arguments (the tests check it).

Representation (3D scene -> picture)
    Mesh, render (toon, Lambert, Phong, X-Toon, painterly, halftone / hatching / paper), lines
Acquisition (picture -> style)
    Drawing, Stroke, simplify, coarsen, oversketch, analyze, synth, palette, recolor, Palette
Colour
    depict.color.convert, depict.color.delta_e over numpy arrays of shape (..., 3)
Pictures
    Image (np.asarray(image) is its linear float32 pixels; Image.from_numpy / to_numpy for sRGB)

Errors are depict.InputError (a ValueError) with the CLI's messages, depict.IoError (an
OSError) and depict.Error. Long work releases the GIL, reports to ``progress=`` (a callable
``(label, done, total)``; by default a tqdm bar when tqdm is installed and stderr is a
terminal; ``False`` for none) and stops on Ctrl-C with KeyboardInterrupt.
"""

import sys as _sys

from . import _depict
from ._depict import (  # noqa: F401  (the public names)
    Analysis,
    Drawing,
    Error,
    GlError,
    Image,
    InputError,
    IoError,
    Mesh,
    Palette,
    Prototype,
    Simplified,
    Stroke,
    __version__,
    analyze,
    coarsen,
    color,
    exact_replay_frames,
    load_style,
    oversketch,
    set_log_level,
    set_threads,
    style_presets,
    style_schema,
    synth,
    toon_texture,
)

_sys.modules[__name__ + ".color"] = color

__all__ = [
    "Analysis", "Drawing", "Error", "GlError", "Image", "InputError", "IoError", "Mesh",
    "Palette", "Prototype", "Simplified", "Stroke", "analyze", "coarsen", "color",
    "exact_replay_frames",
    "lines", "oversketch", "load_style", "palette", "read_image", "recolor", "render",
    "render_scene",
    "set_log_level", "set_threads", "simplify", "style_presets", "style_schema", "synth",
    "toon_texture", "__version__",
]


_tqdm = None  # tqdm.auto.tqdm once imported, False when tqdm is not installed


def _tqdm_class():
    global _tqdm
    if _tqdm is None:
        try:
            from tqdm.auto import tqdm
        except ImportError:  # pragma: no cover - depends on the environment
            tqdm = False
        _tqdm = tqdm
    return _tqdm


class _TqdmProgress:
    """A tqdm bar per progress label (tqdm is optional: nothing is shown without it)."""

    def __init__(self):
        self._tqdm = _tqdm_class()
        self._bar = None
        self._label = None

    def __call__(self, label, done, total):
        if not self._tqdm:
            return
        if self._bar is None and (done == 0 or done >= total):
            return  # a bar only for work that lasts past its start (no flicker, no cost)
        if self._bar is None or label != self._label:
            self.close()
            # disable=None: no bar when stderr is not a terminal (logs, CI).
            self._bar = self._tqdm(total=total, desc=label, disable=None, leave=False)
            self._label = label
        self._bar.n = done
        self._bar.refresh()

    def close(self):
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def _default_progress():
    """progress=None: a tqdm bar for this call when tqdm is installed (shown only for work that
    lasts past its start, and only when stderr is a terminal); None without tqdm."""
    return _TqdmProgress() if _tqdm_class() else None


_depict._set_default_progress(_default_progress)
render = _depict.render
render_scene = _depict.render_scene
lines = _depict.lines
simplify = _depict.simplify
palette = _depict.palette
recolor = _depict.recolor


def read_image(path):
    """Read a PNG or JPEG as a depict.Image (Image.read)."""
    return Image.read(str(path))


def _prototype_repr_html(self):
    return (
        f'<span style="display:inline-block;width:1em;height:1em;background:{self.hex}"></span> '
        f"{self.hex} {100 * self.share:.1f}% {self.term}"
    )


Prototype._repr_html_ = _prototype_repr_html
