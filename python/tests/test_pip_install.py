"""`pip install --no-build-isolation .` from the checkout, offline, into a throwaway venv: the
installed package imports from the venv (not the build folder) and works. The extension is built
by setup.py through the CMake build folder of this ctest run (TESSELLA_BUILD_DIR), so the test
takes seconds; a fresh configure + build instead takes the figure in the README."""
import os
import subprocess
import sys

import pytest

from conftest import BUILD_DIR, SOURCE_DIR


@pytest.mark.skipif(not (BUILD_DIR / "CMakeCache.txt").exists(), reason="needs the CMake build folder")
def test_pip_install_into_a_venv_works_offline(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PIP_INDEX_URL")}
    env.update(TESSELLA_BUILD_DIR=str(BUILD_DIR), PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1")
    install = subprocess.run(
        [str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index", "--quiet", str(SOURCE_DIR)],
        capture_output=True, text=True, env=env, cwd=tmp_path)
    assert install.returncode == 0, install.stdout + install.stderr
    check = subprocess.run(
        [str(python), "-c",
         "import tessella, numpy as np, pathlib, sys;"
         "p = pathlib.Path(tessella.__file__).resolve();"
         "assert str(p).startswith(sys.prefix), p;"
         "assert p.with_name('_tessella.pyi').exists() and p.with_name('py.typed').exists();"
         "V = np.array([[0,0,0],[1,0,0],[0,1,0],[1,1,0.2]]); F = np.array([[0,1,2],[1,3,2]]);"
         "r = tessella.cluster(V, F, types=2); print(r.types.shape[0], tessella.__version__)"],
        capture_output=True, text=True, env=env, cwd=tmp_path)
    assert check.returncode == 0, check.stderr
    assert check.stdout.split()[0] == "2"
