"""to_dict() mirrors the attributes it names: every key's value is the attribute's (arrays as
lists), nothing is left out that the class binds as a plain figure, and the dict is json.dump()-able."""
import json

import numpy as np

import tessella


def plain(value):
    return value.tolist() if isinstance(value, np.ndarray) else value


def figures_of(obj):
    """The class's read-only properties, by name (what its to_dict carries)."""
    return [name for name, v in type(obj).__dict__.items() if isinstance(v, property)]


def test_iteration_stats_dict_is_every_attribute(roof):
    V, F = roof
    stats = tessella.rationalize(V, F, max_iterations=5).history[-1]
    d = stats.to_dict()
    assert list(d) == figures_of(stats) and len(d) >= 11
    assert all(d[name] == getattr(stats, name) for name in d)
    assert json.loads(json.dumps(d)) == d


def test_audit_dict_is_every_attribute_with_pass_for_passed(roof):
    V, F = roof
    audit = tessella.fabricate(tessella.rationalize(V, F, tolerance="3mm")).audit
    d = audit.to_dict()
    assert d["pass"] == audit.passed and "passed" not in d
    assert set(d) == (set(figures_of(audit)) - {"passed"}) | {"pass", "worst"}
    assert all(d[name] == getattr(audit, name) for name in d if name not in ("pass", "worst"))
    assert all({"joint", "panel_a", "panel_b", "dev"} == set(w) for w in d["worst"])
    json.dumps(d)


def test_fair_dict_is_its_attributes(roof):
    V, F = roof
    faired = tessella.fair(V, F, iterations=10)
    d = faired.to_dict()
    assert d["units"] == faired.units == "m"
    assert all(d[name] == plain(getattr(faired, name)) for name in d)
    assert {"energy_before", "energy_after", "ratio", "pinned_vertices", "met_surface_tolerance"} <= set(d)
    assert np.array_equal(np.array(d["pinned_vertices"], dtype=int), faired.pinned_vertices)
    json.dumps(d)
