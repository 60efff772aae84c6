"""What reading an input finds (welding, open seams) and the options main's CLI gained (crease
angle, fair's surface tolerance), from Python: the same figures as the CLI on the same input."""
import json

import numpy as np
import pytest

import tessella
from conftest import grid_roof, run_cli

N = 6  # grid_roof's cells per side: (N + 1)² vertices
CRACK_MM = 1.0  # the open seam's gap: below the default seam gap (36 mm), far above the default weld


def cracked_roof():
    """grid_roof cut along its column i = 3: the faces right of it use copies of the column's
    vertices moved CRACK_MM in x, so the roof has an open seam of 2·N boundary edges."""
    V, F = grid_roof(N)
    column = [j * (N + 1) + 3 for j in range(N + 1)]
    copies = {v: V.shape[0] + k for k, v in enumerate(column)}
    moved = V[column] + [CRACK_MM / 1000.0, 0.0, 0.0]
    F = F.copy()
    for f in range(F.shape[0]):
        if V[F[f], 0].mean() > V[column[0], 0]:  # right of the cut
            F[f] = [copies.get(int(v), int(v)) for v in F[f]]
    return np.vstack([V, moved]), F


@pytest.fixture
def cracked_obj(tmp_path):
    V, F = cracked_roof()
    path = tmp_path / "cracked.obj"
    tessella.write_mesh(str(path), V, F)
    return path


def test_an_open_seam_is_found_recorded_and_reported_as_the_cli_does(cracked_obj, tmp_path):
    mesh = tessella.read_mesh(str(cracked_obj))
    assert mesh.welded_vertices == 0  # 1 mm is far above the default weld (1e-6 of the diagonal)
    assert mesh.open_seam_edges == 2 * N
    assert mesh.open_seam_gap == pytest.approx(CRACK_MM / 1000.0, rel=1e-9)
    assert any("open seam" in w for w in mesh.warnings)
    result = tessella.rationalize(mesh, max_iterations=3)
    assert result.open_seam_edges == mesh.open_seam_edges and result.run.info["open_seam_edges"] == 2 * N
    run_cli("rationalize", cracked_obj, "--max-iterations", "3", "--quiet", "-o", tmp_path / "run")
    recorded = json.loads((tmp_path / "run" / "rationalization.json").read_text())["input"]
    assert recorded["open_seam_edges"] == mesh.open_seam_edges
    assert recorded["open_seam_gap"] == mesh.open_seam_gap
    package = tessella.fabricate(result)
    assert package.open_seam_edges == 2 * N


def test_weld_closes_the_seam_and_renumbers_as_the_cli_does(cracked_obj):
    V, F = cracked_roof()
    welded = tessella.read_mesh(str(cracked_obj), weld="2mm")
    assert welded.welded_vertices == N + 1 and welded.open_seam_edges == 0
    assert welded.V.shape == ((N + 1) ** 2, 3) and welded.F.shape == F.shape
    # Each file vertex maps to a mesh vertex at most the weld tolerance away.
    back = welded.V[np.asarray(welded.vertex_of_file_vertex)]
    assert np.max(np.linalg.norm(back - V, axis=1)) <= 0.002
    off = tessella.read_mesh(str(cracked_obj), weld="off")
    assert off.welded_vertices == 0 and off.V.shape == V.shape
    # Arrays are not welded unless asked: they are meant as given.
    assert tessella.Mesh(V, F).open_seam_edges == 2 * N
    assert tessella.Mesh(V, F, weld="2mm").welded_vertices == N + 1
    with pytest.raises(ValueError, match="--weld"):
        tessella.read_mesh(str(cracked_obj), weld="wide")


def test_crease_angle_is_the_clis_and_recorded_in_degrees(roof_obj, tmp_path):
    cli = json.loads(run_cli("rationalize", roof_obj, "--crease-angle", "5", "--max-iterations", "30", "--json",
                             "--quiet", "-o", tmp_path / "run").stdout)
    result = tessella.rationalize(tessella.read_mesh(str(roof_obj)), crease_angle=5, max_iterations=30)
    assert result.run.info["options"]["crease_angle_deg"] == 5
    assert json.loads((tmp_path / "run" / "rationalization.json").read_text())["options"]["crease_angle_deg"] == 5
    assert cli["max_joint_dev"] == result.max_joint_dev and cli["surface_dev"]["max"] == result.surface_dev_max
    for bad in (0.5, 181.0, float("nan")):
        with pytest.raises(ValueError, match=r"--crease-angle \S+ must be at least 1 and at most 180"):
            tessella.rationalize(tessella.read_mesh(str(roof_obj)), crease_angle=bad)


def test_folded_faces_are_a_result_field_and_none_fold_on_the_roof(roof):
    V, F = roof
    result = tessella.rationalize(V, F, tolerance="3mm")
    # A fold would make the surface tolerance unmet; the gentle roof has none.
    assert result.folded_faces == 0 and result.met_surface_tolerance
    assert result.to_dict()["folded_faces"] == 0


def test_fair_holds_the_surface_tolerance_as_the_cli_does(tmp_path):
    V, F = grid_roof(N)
    V = V.copy()
    V[24, 2] += 0.2  # a bump, which fairing would flatten by far more than 1 mm
    bumped = tmp_path / "bumped.obj"
    tessella.write_mesh(str(bumped), V, F)
    free = tessella.fair(V, F, surface_tolerance="none", iterations=20)
    assert free.surface_tolerance == 0 and free.max_surface_deviation > 0.001
    held = tessella.fair(V, F, surface_tolerance="1mm", iterations=20)
    assert held.surface_tolerance == pytest.approx(0.001, rel=1e-12)
    assert held.met_surface_tolerance and held.max_surface_deviation <= 0.001 * (1 + 1e-9)
    cli = json.loads(run_cli("fair", bumped, "--surface-tolerance", "1mm", "--iterations", "20", "--json", "--quiet",
                             "-o", tmp_path / "faired.obj").stdout)
    assert cli["surface_tolerance_absolute"] == held.surface_tolerance
    assert cli["met_surface_tolerance"] == held.met_surface_tolerance
    assert cli["surface_dev"]["max"] == held.max_surface_deviation and cli["energy_after"] == held.energy_after
    with pytest.raises(ValueError, match="--surface-tolerance 'wide'"):
        tessella.fair(V, F, surface_tolerance="wide")


def test_a_repeating_design_starts_from_its_own_classes_as_the_cli_does(tmp_path):
    """The built-in dome repeats each ring's triangles all round: from Python as from the CLI, the
    run merges from the classes its unmoved triangles need, or grows from a k-means start below
    that count when that needs fewer (start_classes), never ending with more; with
    design_classes=False it grows from one class (and misses 3 mm at its class cap)."""
    dome = tmp_path / "dome.obj"
    run_cli("example", "dome", "-o", dome)
    mesh = tessella.read_mesh(str(dome))
    r = tessella.rationalize(mesh)
    cli = json.loads(run_cli("rationalize", dome, "-o", tmp_path / "run", "--quiet", "--json").stdout)
    assert r.design_classes > 0 or r.start_classes > 0
    assert r.design_classes == cli["design_classes"]
    assert r.start_classes == cli["start_classes"]
    assert r.class_types == cli["types"]
    assert r.met_tolerance and r.max_joint_dev <= 0.003
    assert r.to_dict()["start_classes"] == r.start_classes
    grown = tessella.rationalize(mesh, design_classes=False)
    assert grown.design_classes == 0
    assert not grown.met_tolerance or grown.class_types >= r.class_types


def test_a_run_that_misses_epsilon_carries_the_caps_that_ended_it(tmp_path):
    """max_types and max_iterations are the caps the run had, so a script can say which one ended a
    run that missed ε, as the CLI's advice line does."""
    membrane = tmp_path / "membrane.obj"
    run_cli("example", "membrane", "-o", membrane)
    mesh = tessella.read_mesh(str(membrane))
    at_class_cap = tessella.rationalize(mesh, tolerance="0.5mm", max_types=8)
    assert not at_class_cap.met_joint_tolerance
    assert at_class_cap.max_types == 8 and at_class_cap.class_types == 8
    assert at_class_cap.to_dict()["max_types"] == 8
    at_iteration_cap = tessella.rationalize(mesh, tolerance="0.5mm", max_iterations=5)
    assert not at_iteration_cap.met_joint_tolerance
    assert at_iteration_cap.iterations == at_iteration_cap.max_iterations == 5
    assert at_iteration_cap.class_types < at_iteration_cap.max_types == 320  # a quarter of 1,280 panels
