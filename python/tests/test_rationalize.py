"""rationalize, cluster and fair from Python: geometric invariants of the results, the progress
callback and its interruption, the GIL released while computing, and the CLI's figures."""
import json
import sys
import threading
import time

import numpy as np
import pytest

import tessella
from conftest import grid_roof, recomputed_joint_deviations, run_cli

# Lengths of a 6 m roof patch: round-off of the loop's unit-diagonal frame is ~1e-15 of it.
LENGTH_TOLERANCE = 1e-9


def edge_lengths(corners):
    return np.sort(np.linalg.norm(corners - np.roll(corners, -1, axis=-2), axis=-1), axis=-1)


def canonical_corners(types):
    x1, x2, y2 = types[:, 0], types[:, 1], types[:, 2]
    zero = np.zeros_like(x1)
    return np.stack([np.stack([zero, zero, zero], -1), np.stack([x1, zero, zero], -1), np.stack([x2, y2, zero], -1)], 1)


def assert_valid_panelization(result):
    # Every panel is its type moved rigidly: the same edge lengths.
    panel = edge_lengths(np.asarray(result.panel_corners))
    canonical = edge_lengths(canonical_corners(np.asarray(result.types)))[result.type_of_face]
    np.testing.assert_allclose(panel, canonical, rtol=0, atol=LENGTH_TOLERANCE)


def test_panels_are_congruent_to_their_types_and_joint_figures_recompute_from_the_corners(roof):
    V, F = roof
    result = tessella.rationalize(V, F, tolerance="3mm")
    assert_valid_panelization(result)
    devs = recomputed_joint_deviations(F, np.asarray(result.panel_corners))
    by_edge = {tuple(e): d for e, d in zip(result.edges.tolist(), result.joint_dev)}
    for edge, dev in devs.items():
        assert by_edge[edge] == pytest.approx(dev, abs=1e-15)
    assert result.max_joint_dev == pytest.approx(max(devs.values()), abs=1e-15)
    assert result.mean_joint_dev == pytest.approx(np.mean(list(devs.values())), abs=1e-15)
    # The verdict is the recomputed figure against ε (3 mm in metres), not a separate flag.
    assert result.tolerance_absolute == pytest.approx(0.003, rel=1e-15)
    assert result.met_joint_tolerance == (max(devs.values()) <= result.tolerance_absolute)
    assert result.met_tolerance == (result.met_joint_tolerance and result.met_surface_tolerance)
    assert result.met_tolerance  # 3 mm is reachable on a gently curved 6 m patch
    assert result.surface_dev_max <= result.surface_tolerance_absolute == pytest.approx(0.05)
    # surface_dev_max also covers the panel corners, the per-vertex figures only the vertices.
    assert 0 < result.vertex_surface_dev.max() <= result.surface_dev_max


def test_an_unmet_tolerance_is_a_result_not_an_exception(roof):
    V, F = roof
    result = tessella.rationalize(V, F, tolerance="0.001mm", mode="fixed", types=2, max_iterations=5)
    assert not result.met_tolerance and not result.met_joint_tolerance
    assert result.max_joint_dev > result.tolerance_absolute
    assert result.class_types == 2
    assert_valid_panelization(result)


def test_units_convert_absolute_tolerances(roof):
    V, F = roof
    in_mm = tessella.rationalize(tessella.Mesh(V * 1000.0, F, units="mm"), tolerance="3mm", max_iterations=3)
    assert in_mm.tolerance_absolute == pytest.approx(3.0, rel=1e-15)
    relative = tessella.rationalize(V, F, tolerance="0.05%", max_iterations=3)
    assert relative.tolerance_absolute == pytest.approx(0.0005 * relative.diagonal, rel=1e-15)


def test_history_and_to_dict(roof):
    V, F = roof
    result = tessella.rationalize(V, F)
    assert len(result.history) == result.iterations >= 1
    assert [s.iteration for s in result.history] == list(range(1, result.iterations + 1))
    assert all(isinstance(s, tessella.IterationStats) for s in result.history)
    assert 1 <= result.result_iteration <= result.iterations
    assert result.history[result.result_iteration - 1].max_joint_dev == pytest.approx(result.max_joint_dev, abs=1e-15)
    d = json.loads(json.dumps(result.to_dict()))  # plain values only
    assert d["max_joint_dev"] == result.max_joint_dev and d["units"] == "m"
    assert len(d["history"]) == result.iterations
    # Polishing (Lawson's weights) happens only inside merge attempts, and the dict says which.
    assert [h["polishing"] for h in d["history"]] == [s.polishing for s in result.history]
    assert all(s.merging for s in result.history if s.polishing)
    assert np.array_equal(np.array(d["panelization"]["panel_corners"]), result.panel_corners)
    assert d["options"]["tolerance"] == "3mm" and d["options"]["command"] == "rationalize"


def test_on_iteration_sees_every_iteration_in_order(roof):
    V, F = roof
    seen = []
    result = tessella.rationalize(V, F, on_iteration=lambda s: seen.append((s.iteration, s.max_joint_dev)))
    assert [i for i, _ in seen] == list(range(1, result.iterations + 1))
    assert [d for _, d in seen] == [s.max_joint_dev for s in result.history]


def test_keyboard_interrupt_from_the_callback_stops_cleanly_with_the_best_iterate(roof):
    V, F = roof

    def stop_at_three(stats):
        if stats.iteration == 3:
            raise KeyboardInterrupt

    result = tessella.rationalize(V, F, tolerance="0.01mm", on_iteration=stop_at_three)
    assert result.stopped and result.iterations == 3 and len(result.history) == 3
    assert any("stopped on request after 3 iterations" in w for w in result.warnings)
    best = min(s.max_joint_dev for s in result.history)
    assert result.max_joint_dev == pytest.approx(best, abs=1e-15)  # the best of the three, returned
    assert not result.met_tolerance
    assert_valid_panelization(result)
    # The same first iterations as an uninterrupted run: stopping changes nothing before it.
    full = tessella.rationalize(V, F, tolerance="0.01mm", max_iterations=3)
    assert [s.max_joint_dev for s in full.history] == [s.max_joint_dev for s in result.history]


def test_other_exceptions_from_the_callback_stop_the_run_and_propagate(roof):
    V, F = roof
    calls = []

    def fail(stats):
        calls.append(stats.iteration)
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        tessella.rationalize(V, F, tolerance="0.01mm", on_iteration=fail)
    assert calls == [1]  # stopped at once, not called again
    with pytest.raises(TypeError):
        tessella.rationalize(V, F, on_iteration=42)


@pytest.mark.parametrize("call", ["rationalize", "cluster", "fair"])
def test_the_gil_is_released_while_computing(call):
    V, F = grid_roof(n=30)  # 1,800 triangles: each call takes 0.1–0.4 s
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.0005)  # releases the GIL: the caller can take it back at once

    # A long switch interval: a thread that held the GIL while computing would starve the counter.
    interval = sys.getswitchinterval()
    sys.setswitchinterval(5.0)
    counter = threading.Thread(target=count)
    try:
        counter.start()
        time.sleep(0.01)
        start = time.perf_counter()
        if call == "rationalize":
            tessella.rationalize(V, F, tolerance="0.1mm", max_iterations=15)
        elif call == "cluster":
            tessella.cluster(V, F, types=40)
        else:
            tessella.fair(V, F, iterations=30)
        end = time.perf_counter()
    finally:
        done.set()
        counter.join()
        sys.setswitchinterval(interval)
    during = [t for t in ticks if start < t < end]
    assert end - start > 0.05, "too quick to tell"
    # The counter kept ticking (at most ~2 kHz) through the call.
    assert len(during) >= 0.1 * (end - start) / 0.0005, (len(during), end - start)


def test_the_same_figures_as_the_cli(roof_obj, tmp_path):
    cli = json.loads(run_cli("rationalize", roof_obj, "--tolerance", "3mm", "--json", "--quiet", "-o", tmp_path / "run").stdout)
    result = tessella.rationalize(tessella.read_mesh(str(roof_obj)), tolerance="3mm")
    assert cli["types"] == result.class_types and cli["custom_panels"] == result.custom_panels
    assert cli["iterations"] == result.iterations
    assert cli["met_tolerance"] == result.met_tolerance
    for key in ("max_joint_dev", "mean_joint_dev", "tolerance_absolute", "diagonal", "surface_tolerance_absolute"):
        assert cli[key] == getattr(result, key), key
    assert cli["corner_dev"] == {"max": result.corner_dev_max, "mean": result.corner_dev_mean, "rms": result.corner_dev_rms}
    assert cli["surface_dev"]["max"] == result.surface_dev_max
    # The run folder the CLI wrote holds the same panels, to the bit.
    run = tessella.read_run_folder(str(tmp_path / "run"))
    assert np.array_equal(run.panel_corners, result.panel_corners)
    assert np.array_equal(run.type_of_face, result.type_of_face)


def test_cluster_matches_the_cli_and_leaves_the_surface(roof_obj, tmp_path):
    cli = json.loads(run_cli("cluster", roof_obj, "--types", "5", "--json", "--quiet", "-o", tmp_path / "run").stdout)
    mesh = tessella.read_mesh(str(roof_obj))
    clustered = tessella.cluster(mesh, types=5)
    assert clustered.types.shape == (cli["types"], 3)
    assert clustered.summed_distance == cli["summed_distance"]
    assert clustered.max_joint_dev == cli["max_joint_dev"]
    assert clustered.corner_dev_rms == cli["corner_dev_rms"]
    assert np.array_equal(clustered.V, mesh.V)  # clustering moves nothing
    assert_valid_panelization(clustered)
    with pytest.raises(ValueError, match="must be between 1 and the face count 72"):
        tessella.cluster(mesh, types=73)


def test_fair_lowers_the_skew_energy_and_pins_what_it_is_told(roof):
    V, F = roof
    V = V.copy()
    V[24, 2] += 0.2  # a bump for fairing to smooth
    result = tessella.fair(V, F, pin=[0, 6], iterations=20)
    assert result.energy_after < result.energy_before and result.ratio == pytest.approx(result.energy_after / result.energy_before)
    assert result.V.shape == V.shape and result.face_error_after.shape == (F.shape[0],)
    assert np.array_equal(result.V[[0, 6]], V[[0, 6]])
    assert list(result.pinned_vertices) == [0, 6]
    again = tessella.rationalize(result.mesh, max_iterations=2)  # chains on
    assert again.V.shape == V.shape
    with pytest.raises(ValueError, match="pin\\[0\\] = 49 is out of range"):
        tessella.fair(V, F, pin=[49])
    with pytest.raises(ValueError, match="mapping 'x' must be"):
        tessella.fair(V, F, mapping="x")


@pytest.mark.parametrize(
    "options, message",
    [
        ({"tolerance": "3parsecs"}, "unknown length unit 'parsecs'"),
        ({"tolerance": "-3mm"}, "-3mm"),
        ({"mode": "greedy"}, "mode 'greedy' must be incremental or fixed"),
        ({"types": 100}, "--types 100 must not exceed the face count 72"),
        ({"types": 5, "max_types": 3}, "--max-types 3 is below --types 5"),
        ({"surface_tolerance": "20mm,50mm"}, "one bound per call"),
        ({"surface_tolerance": "wide"}, "--surface-tolerance 'wide'"),
        ({"units": "furlong"}, "furlong"),
        ({"weights": "random"}, "weights 'random'"),
    ],
)
def test_bad_options_are_value_errors_with_the_clis_wording(roof, options, message):
    V, F = roof
    with pytest.raises(ValueError) as error:
        tessella.rationalize(V, F, **options)
    assert message in str(error.value)
