"""examples/python runs as documented, on a small roof."""
import os
import pathlib
import subprocess
import sys

import tessella
from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"
IMPORT_PATH = str(pathlib.Path(tessella.__file__).resolve().parents[1])  # the tessella this test imports


def run(script, *args, cwd):
    return subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, env=dict(os.environ, SOURCE_DATE_EPOCH="1767225600", PYTHONPATH=IMPORT_PATH))


def test_rationalize_roof_prints_the_class_table_and_writes_the_package(roof_obj, tmp_path):
    done = run("rationalize_roof.py", roof_obj, tmp_path / "pkg", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "3 mm met" in done.stdout and "\nT01 " in done.stdout and "audit PASS" in done.stdout
    package = tessella.read_package(str(tmp_path / "pkg"))
    assert (tmp_path / "pkg" / "report.html").exists()
    # The table's rows are the package's types.
    rows = [line.split()[:2] for line in done.stdout.splitlines() if line[:1] == "T" and line[1:3].isdigit()]
    assert rows == [[t.id, str(t.count)] for t in package.types]


def test_convergence_plots_or_tabulates_the_history(roof_obj, tmp_path):
    done = run("convergence.py", roof_obj, tmp_path / "plot.png", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    try:
        import matplotlib  # noqa: F401

        assert (tmp_path / "plot.png").stat().st_size > 1000
    except ImportError:
        assert "matplotlib is not installed" in done.stdout and "ε = 3.000 mm" in done.stdout


def test_sweep_roof_prints_every_variant_and_the_front(roof_obj, tmp_path):
    done = run("sweep_roof.py", roof_obj, tmp_path / "sweep", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    record = __import__("json").loads((tmp_path / "sweep" / "sweep.json").read_text())
    assert len(record["variants"]) == 6
    for v in record["variants"]:
        assert v["name"] in done.stdout
    assert "* on the trade-off front: " + ", ".join(record["front"]) in done.stdout
