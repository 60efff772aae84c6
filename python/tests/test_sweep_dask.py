"""tessella.sweep on a real Dask cluster on localhost (issue 30): a scheduler and two worker
processes started as a user starts them (`dask scheduler`, `dask worker`). A 6-variant sweep of the
built-in hypar gives the serial sweep's run files (timings aside: docs/design.md §9.4), also when
one worker is killed with SIGKILL during the sweep and when the workers return the files instead of
writing them."""
import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import tessella
from sweep_files import run_files

distributed = pytest.importorskip("distributed")  # Debian's python3-distributed (scripts/install-deps)

GRID = dict(tolerance=["3mm", "5mm", "10mm"], surface_tolerance=["20mm", "50mm"])


@pytest.fixture(scope="module")
def hypar(tmp_path_factory):
    path = tmp_path_factory.mktemp("input") / "hypar.obj"
    tessella.write_mesh(str(path), tessella.example("hypar"))
    return str(path)


@pytest.fixture(scope="module")
def serial(hypar, tmp_path_factory):
    folder = tmp_path_factory.mktemp("serial") / "sweep"
    result = tessella.sweep(hypar, folder, max_workers=1, **GRID)
    assert all(v["outcome"]["status"] == "met" for v in result.variants), result
    return folder, result


class Cluster:
    """`dask scheduler` and two `dask worker` processes (no nanny: a killed worker stays dead)."""

    def __init__(self, folder):
        self.scheduler_file = str(folder / "scheduler.json")
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
        common = ["--no-dashboard"]
        self.scheduler = subprocess.Popen(["dask", "scheduler", "--scheduler-file", self.scheduler_file, "--port", "0",
                                           *common], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.workers = [subprocess.Popen(["dask", "worker", "--scheduler-file", self.scheduler_file, "--nthreads", "1",
                                          "--no-nanny", "--name", f"w{i}", *common], env=env,
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for i in range(2)]
        deadline = time.monotonic() + 60
        while not os.path.exists(self.scheduler_file):
            assert time.monotonic() < deadline, "the scheduler did not start"
            time.sleep(0.1)
        self.client = distributed.Client(scheduler_file=self.scheduler_file, timeout=60)
        self.client.wait_for_workers(2, timeout=60)

    def close(self):
        self.client.close()
        for process in self.workers + [self.scheduler]:
            process.kill()
            process.wait()


@pytest.fixture
def cluster(tmp_path):
    c = Cluster(tmp_path)
    yield c
    c.close()


def test_a_cluster_sweep_gives_the_serial_run_files(cluster, hypar, serial, tmp_path):
    folder = tmp_path / "dask"
    result = tessella.sweep(hypar, folder, client=cluster.client, **GRID)
    assert [v["outcome"]["status"] for v in result.variants] == ["met"] * 6
    assert run_files(folder) == run_files(serial[0])
    assert result.front() == serial[1].front()
    record = json.loads((folder / "sweep.json").read_text())
    assert record["front"] == result.front()
    assert len(record["variants"]) == 6


def test_a_worker_killed_mid_sweep_loses_no_variant(cluster, hypar, serial, tmp_path):
    folder = tmp_path / "killed"
    pids = cluster.client.run(os.getpid)  # {worker address: pid}
    killed = {}

    def kill_a_busy_worker():
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not killed:
            busy = [w for w, keys in cluster.client.processing().items() if keys]
            # Mid-sweep: one variant is written, and the worker still holds tasks.
            started = folder.exists() and any(n.startswith("variant-") for n in os.listdir(folder))
            if busy and started:
                killed["worker"] = busy[0]
                os.kill(pids[busy[0]], signal.SIGKILL)
            time.sleep(0.05)

    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    result = tessella.sweep(hypar, folder, client=cluster.client, **GRID)
    killer.join()
    assert killed, "no worker was killed: the sweep ended first"
    assert len(cluster.client.scheduler_info()["workers"]) == 1
    assert [v["outcome"]["status"] for v in result.variants] == ["met"] * 6
    assert run_files(folder) == run_files(serial[0])
    leftovers = [n for n in os.listdir(folder) if n.startswith(".")]
    assert leftovers == [], leftovers  # the dead worker's staging went when its variant was written again


def test_workers_may_return_the_files_for_the_caller_to_write(cluster, hypar, serial, tmp_path):
    folder = tmp_path / "returned"
    result = tessella.sweep(hypar, folder, client=cluster.client, write_runs="caller", **GRID)
    assert [v["outcome"]["status"] for v in result.variants] == ["met"] * 6
    assert run_files(folder) == run_files(serial[0])
    # The caller wrote whole tessella run folders: each one's manifest lists exactly its files.
    for v in result.variants:
        manifest = json.loads((folder / v["name"] / "tessella-manifest.json").read_text())
        assert sorted(e["path"] for e in manifest["files"]) == sorted(
            n for n in os.listdir(folder / v["name"]) if n != "tessella-manifest.json")
