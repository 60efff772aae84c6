"""tessella.sweep on its default local process pool (issue 30, docs/design.md §9.2): the grid and
run files of `tessella sweep`, bad grids refused before any run, a rerun that keeps the finished
variants, a failed variant recorded while the sweep goes on, and a pool worker killed mid-sweep."""
import json
import multiprocessing
import os
import signal
import subprocess
import threading
import time

import pytest

import tessella

from sweep_files import run_files  # timings aside, every byte

GRID = dict(tolerance="3mm,10mm", surface_tolerance=["20mm", "50mm"])


@pytest.fixture(scope="module")
def hypar(tmp_path_factory):
    path = tmp_path_factory.mktemp("input") / "hypar.obj"
    tessella.write_mesh(str(path), tessella.example("hypar"))
    return str(path)


def tessella_binary():
    return os.path.join(os.environ["TESSELLA_BUILD_DIR"], "tessella")


def test_the_pool_sweep_writes_what_the_cli_sweep_writes(hypar, tmp_path):
    result = tessella.sweep(hypar, tmp_path / "py", max_workers=2, **GRID)
    subprocess.run([tessella_binary(), "sweep", hypar, "--tolerance", "3mm,10mm", "--surface-tolerance", "20mm,50mm",
                    "--quiet", "-o", str(tmp_path / "cli")], check=True)
    assert run_files(tmp_path / "py") == run_files(tmp_path / "cli")
    assert [v["name"] for v in result.variants] == ["variant-01", "variant-02", "variant-03", "variant-04"]
    assert result.variants[2]["values"] == {"--tolerance": "10mm", "--surface-tolerance": "20mm"}
    cli = json.loads((tmp_path / "cli" / "sweep.json").read_text())
    assert result.front() == cli["front"]
    assert json.loads(json.dumps(result.to_dict()))["front"] == cli["front"]
    assert result.outcome("variant-02")["status"] == "met"
    with pytest.raises(KeyError, match="variant-09"):
        result.outcome("variant-09")
    for mine, theirs in zip(result.variants, cli["variants"]):
        assert mine["outcome"]["types"] == theirs["outcome"]["types"]
        assert mine["outcome"]["max_joint_dev_mm"] == theirs["outcome"]["max_joint_dev_mm"]


@pytest.mark.parametrize("axes, message", [
    (dict(tolerance=[]), "tolerance: an empty list"),
    (dict(tolerance="3mm,,4mm"), "an empty value"),
    (dict(tolerance=["3mm", "0.003m"]), "0.003m is 3mm again"),
    (dict(tolerance=["3"]), "--tolerance '3'"),
    (dict(surface_tolerance=["20mm", "20mm"]), "20mm is 20mm again"),
    (dict(types=[8, 16]), "needs --mode fixed"),
])
def test_bad_grids_raise_before_any_run(hypar, tmp_path, axes, message):
    with pytest.raises(ValueError, match=message):
        tessella.sweep(hypar, tmp_path / "sweep", **axes)
    assert not (tmp_path / "sweep").exists()


def test_a_missing_or_bad_input_is_refused_before_any_run(tmp_path):
    with pytest.raises(OSError, match="no-such.obj"):
        tessella.sweep(tmp_path / "no-such.obj", tmp_path / "sweep", tolerance="3mm,5mm")
    (tmp_path / "bad.obj").write_text("v 0 0 0\nf 1 2 3\n")
    with pytest.raises(ValueError, match="bad.obj"):
        tessella.sweep(tmp_path / "bad.obj", tmp_path / "sweep", tolerance="3mm,5mm")
    assert not (tmp_path / "sweep").exists()


def test_an_unknown_keyword_is_a_type_error(hypar, tmp_path):
    with pytest.raises(TypeError, match="tolerence"):
        tessella.sweep(hypar, tmp_path / "sweep", tolerence="3mm")


def test_a_rerun_keeps_the_finished_variants_and_runs_a_changed_one(hypar, tmp_path):
    folder = tmp_path / "sweep"
    tessella.sweep(hypar, folder, max_workers=2, **GRID)
    written = {name: os.stat(folder / name / "rationalization.json").st_mtime_ns for name in os.listdir(folder)
               if name.startswith("variant-")}
    (folder / "variant-03" / "types.csv").write_text("edited\n")  # no longer whole: it runs again…
    with pytest.raises(ValueError, match="types.csv"):  # …but over a user's edit only with force
        tessella.sweep(hypar, folder, max_workers=2, **GRID)
    again = tessella.sweep(hypar, folder, max_workers=2, force=True, **GRID)
    for name, mtime in written.items():
        same = os.stat(folder / name / "rationalization.json").st_mtime_ns == mtime
        assert same == (name != "variant-03"), name
    assert [v["outcome"]["status"] for v in again.variants] == ["met"] * 4


def test_a_failed_variant_is_recorded_with_its_message_and_the_sweep_goes_on(hypar, tmp_path):
    result = tessella.sweep(hypar, tmp_path / "sweep", remesh=["architect", "100m"], max_workers=2)
    statuses = [v["outcome"]["status"] for v in result.variants]
    assert statuses == ["met", "failed"], result.variants
    assert "--remesh" in result.variants[1]["outcome"]["message"] or "edge" in result.variants[1]["outcome"]["message"]
    record = json.loads((tmp_path / "sweep" / "sweep.json").read_text())
    assert record["variants"][1]["outcome"]["status"] == "failed"
    assert not (tmp_path / "sweep" / "variant-02").exists()


def test_a_pool_worker_killed_mid_sweep_has_its_variant_run_again(hypar, tmp_path, serial_four):
    folder = tmp_path / "killed"
    killed = []

    def kill_a_worker():
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not killed:
            started = folder.exists() and any(n.startswith("variant-") for n in os.listdir(folder))
            workers = multiprocessing.active_children()  # the pool's spawned worker processes
            if started and workers:
                os.kill(workers[0].pid, signal.SIGKILL)
                killed.append(workers[0].pid)
            time.sleep(0.01)

    killer = threading.Thread(target=kill_a_worker)
    killer.start()
    result = tessella.sweep(hypar, folder, max_workers=2, **GRID)
    killer.join()
    assert killed, "no worker was caught writing: the sweep ended first"
    assert [v["outcome"]["status"] for v in result.variants] == ["met"] * 4
    assert run_files(folder) == run_files(serial_four)
    assert [n for n in os.listdir(folder) if n.startswith(".")] == []


@pytest.fixture(scope="module")
def serial_four(hypar, tmp_path_factory):
    folder = tmp_path_factory.mktemp("serial") / "sweep"
    tessella.sweep(hypar, folder, max_workers=1, **GRID)
    return folder


def test_workers_may_return_the_files_on_the_local_pool_too(hypar, tmp_path, serial_four):
    result = tessella.sweep(hypar, tmp_path / "returned", max_workers=2, write_runs="caller", **GRID)
    assert [v["outcome"]["status"] for v in result.variants] == ["met"] * 4
    assert run_files(tmp_path / "returned") == run_files(serial_four)


def independent_front(variants):
    """The trade-off front recomputed from sweep.json's figures alone (docs/design.md §9.3)."""
    def key(o):
        return ([o["types"], o["tolerance_mm"], o["surface_dev_max_mm"], o["panels"]] +
                ([o["stock_sheets"]] if "stock_sheets" in o else []))

    met = [v for v in variants if v["outcome"]["status"] == "met"]
    front = []
    for v in met:
        mine = key(v["outcome"])
        dominated = any(all(a <= b for a, b in zip(key(w["outcome"]), mine)) and key(w["outcome"]) != mine
                        for w in met if w is not v)
        if not dominated:
            front.append(v["name"])
    return front


def test_the_front_chromium_renders_is_the_front_of_the_variants_figures(hypar, tmp_path):
    folder = tmp_path / "sweep"
    tessella.sweep(hypar, folder, tolerance="3mm,5mm,10mm", surface_tolerance="20mm,50mm", max_workers=2)
    record = json.loads((folder / "sweep.json").read_text())
    front = independent_front(record["variants"])
    assert 0 < len(front) < len(record["variants"])  # a real trade-off, not all or none
    assert record["front"] == front
    dom = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--dump-dom",
                          (folder / "sweep.html").as_uri()], capture_output=True, text=True, timeout=120).stdout
    source = os.path.join(os.environ["TESSELLA_SOURCE_DIR"], "tests", "support", "sweep_dom_check.py")
    rows = json.loads(subprocess.run(["/usr/bin/python3", source, "/dev/stdin"], input=dom, capture_output=True,
                                     text=True, check=True).stdout)["rows"]
    assert [r["variant"] for r in rows if r["pareto"] == "true"] == front
    assert [r["variant"] for r in rows] == [v["name"] for v in record["variants"]]
