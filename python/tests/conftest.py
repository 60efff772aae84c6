"""Shared helpers of the binding's tests: the CLI binary of the same build, small meshes built in
code, and the comparison of package folders used by the CLI's own determinism tests."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

BUILD_DIR = pathlib.Path(os.environ.get("TESSELLA_BUILD_DIR", pathlib.Path(__file__).resolve().parents[2] / "build"))
SOURCE_DIR = pathlib.Path(os.environ.get("TESSELLA_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
TESSELLA = BUILD_DIR / "tessella"


def run_cli(*args, env=None, check_codes=(0, 1)):
    """Runs the tessella binary of this build; returns the CompletedProcess."""
    result = subprocess.run([str(TESSELLA), *map(str, args)], capture_output=True, text=True, env=env)
    assert result.returncode in check_codes, result.stderr
    return result


def cli_error(*args):
    """The one-line message the CLI prints for a bad input (exit 2), without its 'tessella: error: '."""
    result = subprocess.run([str(TESSELLA), *map(str, args)], capture_output=True, text=True)
    assert result.returncode == 2, result.stderr
    line = result.stderr.strip().splitlines()[-1]
    prefix = "tessella: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


def grid_roof(n=6, span=6.0, rise=0.4):
    """A doubly curved roof patch over an n × n grid (2n² triangles, metres), V float64 and F int32,
    every face counter-clockwise seen from above: small enough for a rationalize in well under a second."""
    x, y = np.meshgrid(np.linspace(0.0, span, n + 1), np.linspace(0.0, span, n + 1), indexing="xy")
    u, v = x / span - 0.5, y / span - 0.5
    z = rise * (1.0 - 2.0 * (u * u + 0.6 * v * v)) + 0.05 * rise * np.sin(7.0 * u + 3.0 * v)
    V = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    F = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + 1, a + n + 1, a + n + 2
            F += [(a, b, d), (a, d, c)]
    return V, np.array(F, dtype=np.int32)


def interior_edges(F):
    """{(u, v): [faces]} for the mesh's edges, u < v."""
    edges = {}
    for f, face in enumerate(F):
        for k in range(3):
            u, v = int(face[k]), int(face[(k + 1) % 3])
            edges.setdefault((min(u, v), max(u, v)), []).append(f)
    return edges


def recomputed_joint_deviations(F, corners):
    """The joint deviation of docs/design.md §2 from the panels' corners alone: per interior edge
    (u, v) of faces a and b, max(|A_u − B_u|, |A_v − B_v|)."""
    devs = {}
    for (u, v), faces in interior_edges(F).items():
        if len(faces) != 2:
            continue
        a, b = faces
        ka = {int(F[a][k]): k for k in range(3)}
        kb = {int(F[b][k]): k for k in range(3)}
        devs[(u, v)] = max(np.linalg.norm(corners[a, ka[w]] - corners[b, kb[w]]) for w in (u, v))
    return devs


def rss_bytes():
    """Resident set size of this process (/proc/self/statm), bytes."""
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def erase_timings(value):
    if isinstance(value, dict):
        return {k: erase_timings(v) for k, v in value.items() if not k.startswith("seconds")}
    if isinstance(value, list):
        return [erase_timings(v) for v in value]
    return value


def files_under(folder):
    folder = pathlib.Path(folder)
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())


def comparable_manifest(path):
    """tessella-manifest.json without rationalization.json's entry: its SHA-256 and size follow the
    wall-clock timings the file records; every other file's checksum, the format and the version
    are compared exactly (as tests/cli/determinism_test.cpp does)."""
    manifest = json.loads(pathlib.Path(path).read_text())
    manifest["files"] = [e for e in manifest["files"] if pathlib.PurePath(e["path"]).name != "rationalization.json"]
    return manifest


def assert_same_package(a, b):
    """Every file of folder b equals the one of a byte for byte; rationalization.json records
    wall-clock timings, so it is compared as JSON without its `seconds*` fields, and the manifest
    without rationalization.json's checksum (as tests/cli/determinism_test.cpp does)."""
    names = files_under(a)
    assert names == files_under(b)
    assert len(names) > 10
    assert "fabrication.json" in names and "tessella-manifest.json" in names
    for name in names:
        pa, pb = pathlib.Path(a) / name, pathlib.Path(b) / name
        if pa.name == "rationalization.json":
            assert erase_timings(json.loads(pa.read_text())) == erase_timings(json.loads(pb.read_text())), name
        elif pa.name == "tessella-manifest.json":
            assert comparable_manifest(pa) == comparable_manifest(pb), name
        else:
            assert pa.read_bytes() == pb.read_bytes(), f"{name} differs between {a} and {b}"


@pytest.fixture
def roof():
    return grid_roof()


@pytest.fixture
def roof_obj(tmp_path):
    import tessella

    V, F = grid_roof()
    path = tmp_path / "roof.obj"
    tessella.write_mesh(str(path), V, F)
    return path
