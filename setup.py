"""Build the depict Python package with CMake and install it (see pyproject.toml).

The extension is the CMake target depict_python, built in $DEPICT_BUILD_DIR (default: the
checkout's build/, which `make build` also uses, so an install after `make build` compiles
nothing again). The module is built for that build's interpreter (Debian's python3 unless
-DPython3_EXECUTABLE said otherwise); an environment of another Python version is refused.
"""

import importlib.machinery
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("DEPICT_BUILD_DIR", ROOT / "build"))
        subprocess.check_call([
            "cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
            "-DDEPICT_BUILD_PYTHON=ON",
        ])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "depict_python",
                               "-j", str(os.cpu_count() or 2)])
        suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
        built = build / "python" / "depict" / ("_depict" + suffix)
        if not built.is_file():
            found = [p.name for p in (build / "python" / "depict").glob("_depict*.so")]
            raise RuntimeError(
                f"depict: {build} holds {found or 'no module'}, not _depict{suffix} for this "
                f"Python ({sys.executable}); make the environment from Debian's python3 "
                "(python3 -m venv --system-site-packages ENV)")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(
    packages=["depict"],
    package_dir={"depict": "python/depict"},
    package_data={"depict": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("depict._depict", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
