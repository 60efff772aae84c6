"""Arrays in and out: shapes, dtypes, views without copies, and bad arrays rejected with ValueError
before any work."""
import hashlib

import numpy as np
import pytest

import tessella
from conftest import cli_error, grid_roof


def test_mesh_keeps_shapes_dtypes_and_values():
    V, F = grid_roof()
    mesh = tessella.Mesh(V, F)
    assert mesh.V.shape == (49, 3) and mesh.V.dtype == np.float64
    assert mesh.F.shape == (72, 3) and mesh.F.dtype == np.int32
    assert np.array_equal(mesh.V, V) and np.array_equal(mesh.F, F)
    assert mesh.units == "m" and mesh.path == "" and mesh.warnings == []
    assert mesh.diagonal == pytest.approx(np.linalg.norm(V.max(0) - V.min(0)), rel=1e-15)


def test_mesh_arrays_are_views_of_its_storage():
    V, F = grid_roof()
    mesh = tessella.Mesh(V, F)
    first, second = mesh.V, mesh.V
    assert np.shares_memory(first, second)  # no copy per access
    first[0, 2] = 1.25
    assert mesh.V[0, 2] == 1.25  # V is writable in place
    assert not mesh.F.flags.writeable  # F fixes the topology
    with pytest.raises(ValueError):
        mesh.F[0, 0] = 1


def test_mesh_accepts_lists_integer_coordinates_and_any_integer_index_dtype():
    V = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.5]]
    for dtype in (np.int64, np.uint32, np.int16):
        mesh = tessella.Mesh(V, np.array([[0, 1, 2], [1, 3, 2]], dtype=dtype))
        assert mesh.F.dtype == np.int32 and mesh.V.dtype == np.float64
        assert mesh.V[3, 2] == 0.5


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda V, F: (V[:, :2], F), "V must have shape (n, 3); got shape (49, 2)"),
        (lambda V, F: (V.ravel(), F), "V must have shape (n, 3); got shape (147,)"),
        (lambda V, F: (V, F[:, :2]), "F must have shape (m, 3); got shape (72, 2)"),
        (lambda V, F: (V, F.astype(np.float64)), "F must hold integer vertex indices; got dtype float64"),
        (lambda V, F: (V.astype(str), F), "V must hold real numbers"),
        (lambda V, F: (V, np.where(F == 7, 49, F)), "is out of range: V has 49 vertices"),
        (lambda V, F: (V, np.where(F == 7, -1, F)), "= -1 is out of range"),
        (lambda V, F: (np.where(np.arange(49)[:, None] == 3, np.nan, V), F), "vertex 3 has a NaN or infinite coordinate"),
        (lambda V, F: (np.where(np.arange(49)[:, None] == 3, np.inf, V), F), "vertex 3 has a NaN or infinite coordinate"),
        (lambda V, F: (V, np.vstack([F, F[:1]])), "duplicates"),
        (lambda V, F: (V, np.vstack([F, [[0, 1, 0]]])), "degenerate"),
    ],
)
def test_bad_arrays_are_rejected_with_value_error(make, message):
    V, F = make(*grid_roof())
    with pytest.raises(ValueError) as error:
        tessella.Mesh(V, F)
    assert message in str(error.value)
    with pytest.raises(ValueError) as error:  # the same check before any work
        tessella.rationalize(V, F)
    assert message in str(error.value)
    with pytest.raises(ValueError):
        tessella.cluster(V, F, types=2)


def test_a_mesh_with_F_or_without_F_is_refused():
    V, F = grid_roof()
    with pytest.raises(ValueError, match="F is missing"):
        tessella.rationalize(V)
    with pytest.raises(ValueError, match="not a Mesh and F"):
        tessella.rationalize(tessella.Mesh(V, F), F)


def test_obj_round_trip_is_exact_and_records_the_file(tmp_path):
    V, F = grid_roof()
    V = V + 1e-13 * np.arange(V.size).reshape(V.shape)  # digits an %.6f writer would lose
    path = tmp_path / "roof.obj"
    tessella.write_mesh(str(path), V, F)
    mesh = tessella.read_mesh(str(path))
    assert np.array_equal(mesh.V, V) and np.array_equal(mesh.F, F)
    assert mesh.path == str(path)
    assert mesh.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()


def test_read_mesh_errors_are_the_clis(tmp_path):
    with pytest.raises(OSError) as missing:
        tessella.read_mesh(str(tmp_path / "missing.obj"))
    assert str(missing.value) == cli_error("rationalize", tmp_path / "missing.obj", "-o", tmp_path / "out")
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    with pytest.raises(ValueError) as error:
        tessella.read_mesh(str(bad))
    assert str(error.value) == cli_error("rationalize", bad, "-o", tmp_path / "out")
    assert not (tmp_path / "out").exists()
    gltf_units = tmp_path / "x.glb"
    gltf_units.write_bytes(b"")
    with pytest.raises(ValueError, match="glTF is in metres by definition"):
        tessella.read_mesh(str(gltf_units), units="mm")


def test_rationalize_result_arrays_have_the_documented_shapes_dtypes_and_are_read_only_views(roof):
    V, F = roof
    result = tessella.rationalize(V, F, tolerance="3mm")
    n, m = V.shape[0], F.shape[0]
    k = result.types.shape[0]
    expected = {
        "V": ((n, 3), np.float64), "F": ((m, 3), np.int32), "type_of_face": ((m,), np.int32),
        "types": ((k, 3), np.float64), "panel_corners": ((m, 3, 3), np.float64), "is_back": ((m,), np.bool_),
        "vertex_surface_dev": ((n,), np.float64),
    }
    for name, (shape, dtype) in expected.items():
        array = getattr(result, name)
        assert array.shape == shape and array.dtype == dtype, name
    e = result.edges.shape[0]
    assert result.edges.shape == (e, 2) and result.joint_dev.shape == (e,)
    assert e == len({tuple(sorted((int(f[a]), int(f[(a + 1) % 3])))) for f in F for a in range(3)})
    for name in ("V", "F", "type_of_face", "panel_corners", "is_back", "joint_dev", "edges"):
        array = getattr(result, name)
        assert not array.flags.writeable, name
        assert np.shares_memory(array, getattr(result, name)), name  # a view, not a copy per access
    assert set(np.unique(result.type_of_face)) == set(range(k))
    assert np.array_equal(result.F, F)


def test_objects_say_what_they_are(roof):
    V, F = roof
    assert repr(tessella.Mesh(V, F)) == "<tessella.Mesh 49 vertices, 72 faces, m>"
    assert "tolerance met" in repr(tessella.rationalize(V, F))
    assert repr(tessella.cluster(V, F, types=3)).startswith("<tessella.ClusterResult 3 types, max joint dev ")


def test_views_keep_their_result_alive(roof):
    V, F = roof
    corners = tessella.rationalize(V, F).panel_corners  # the result object is dropped here
    import gc

    gc.collect()
    assert np.isfinite(corners).all() and corners.shape == (72, 3, 3)
