# `pip install --no-build-isolation .` from a checkout: setuptools (Debian's) drives the project's
# own CMake tree to build the extension tessella._tessella, offline, and packages it with the pure
# Python half (python/tessella). TESSELLA_BUILD_DIR reuses an existing, configured CMake build
# folder (as `make build` leaves it); otherwise build-python/ is configured here. JOBS: parallel
# compile jobs (default 2).
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
(HERE / "build-python").mkdir(exist_ok=True)  # egg_base below must exist
VERSION = re.search(r"project\(tessella VERSION ([0-9.]+)", (HERE / "CMakeLists.txt").read_text()).group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = Path(os.environ.get("TESSELLA_BUILD_DIR") or HERE / "build-python")
        # As the Makefile: paths hashed relative to the checkout, so ccache shares the objects.
        env = dict(os.environ, CCACHE_BASEDIR=str(HERE), CCACHE_NOHASHDIR="1")
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(HERE), "-B", str(build_dir), "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release", f"-DPython3_EXECUTABLE={sys.executable}"],
                           check=True, env=env)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_tessella",
                        "-j", os.environ.get("JOBS", "2")], check=True, env=env)
        built = sorted((build_dir / "python" / "tessella").glob("_tessella*.so"))
        if not built:
            sys.exit(f"setup.py: no _tessella*.so in {build_dir / 'python' / 'tessella'}")
        destination = Path(self.get_ext_fullpath(ext.name))
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], destination)


setup(
    name="tessella",
    version=VERSION,
    description="Congruent panels for freeform roofs and facades, and their fabrication packages",
    license="GPL-3.0-or-later",
    python_requires=">=3.9",
    install_requires=["numpy"],
    packages=["tessella"],
    package_dir={"": "python"},
    package_data={"tessella": ["*.pyi", "py.typed"]},
    ext_modules=[CMakeExtension("tessella._tessella")],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own scratch folders stay out of the CMake build folder `build/`.
    options={"build": {"build_base": "build-python/setuptools"}, "egg_info": {"egg_base": "build-python"}},
    zip_safe=False,
)
