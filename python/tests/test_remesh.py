"""tessella.remesh: a new layout of the design surface built for repetition (docs/design.md §3.8)."""
import numpy as np
import pytest

import tessella


@pytest.fixture(scope="module")
def membrane():
    return tessella.example("membrane")


def test_remesh_lays_a_lattice_whose_nodes_lie_on_the_design(membrane):
    r = tessella.remesh(membrane, edge="1m")
    assert r.note.startswith("layout: remeshed at 1 m from ")
    assert r.F.shape[1] == 3 and r.F.min() >= 0 and r.F.max() < len(r.V)
    q = r.quality
    assert abs(q["edge_mean"] - 1.0) < 0.05  # the lattice is scaled to the target edge
    assert q["boundary_dev_max"] < 1e-9 * 40  # boundary nodes on the design boundary (a 32 m membrane)
    assert q["min_angle_inside_deg"] > 35 and q["min_angle_strip_deg"] > 15
    assert r.input_quality["faces"] == len(membrane.F)
    # The layout is a Mesh rationalize takes as it is.
    assert len(r.mesh.F) == len(r.F)


def test_remesh_is_deterministic_and_takes_a_direction(membrane):
    a = tessella.remesh(membrane, edge="1.2m", direction_deg=10.0)
    b = tessella.remesh(membrane, edge="1.2m", direction_deg=10.0, threads=1)
    assert a.direction_deg == 10.0
    assert np.array_equal(a.V, b.V) and np.array_equal(a.F, b.F)


def test_remesh_refuses_an_edge_larger_than_the_shape(membrane):
    with pytest.raises(ValueError, match="larger than the shape"):
        tessella.remesh(membrane, edge="40m")


def test_rationalize_with_remesh_runs_on_the_layout_and_records_both(membrane, tmp_path):
    r = tessella.rationalize(membrane, remesh="1m", tolerance="6mm")
    layout = tessella.remesh(membrane, edge="1m", tolerance="6mm")
    assert len(r.F) == len(layout.F)  # the panels are the layout's, not the architect's 1,280
    assert len(membrane.F) == 1280
    tessella.write_run_folder(r, str(tmp_path / "run"))
    import json
    record = json.loads((tmp_path / "run" / "rationalization.json").read_text())
    assert next(iter(record)) == "layout"
    assert record["layout"]["note"].startswith("layout: remeshed at 1 m from ")
    assert record["layout"]["architect"]["faces"] == 1280
    assert record["layout"]["remeshed"]["types"] == len(record["types"])
    if r.met_tolerance:
        assert record["layout"]["remeshed"]["surface_dev_max"] <= 0.05
