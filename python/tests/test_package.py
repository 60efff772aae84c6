"""fabricate, write_package, audit and the run folder from Python: the package is the one
`tessella run` writes, byte for byte; its audit recomputes; bad settings and unsafe paths are
refused before anything is written."""
import json
import os

import numpy as np
import pytest

import tessella
from conftest import assert_same_package, cli_error, files_under, run_cli

EPOCH = "1767225600"  # 2026-01-01: title-block dates and the IFC time stamp, the same for both


@pytest.fixture(autouse=True)
def source_date_epoch(monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)


@pytest.fixture
def cli_env():
    return dict(os.environ, SOURCE_DATE_EPOCH=EPOCH)


def test_python_writes_the_package_tessella_run_writes_byte_for_byte(roof_obj, tmp_path, cli_env):
    run_cli("run", roof_obj, "--tolerance", "3mm", "--joint", "10mm", "--project", "Roof", "--quiet",
            "-o", tmp_path / "cli", env=cli_env)
    result = tessella.rationalize(tessella.read_mesh(str(roof_obj)), tolerance="3mm")
    package = tessella.fabricate(result, joint="10mm", project="Roof")
    tessella.write_package(package, str(tmp_path / "python"))
    assert_same_package(tmp_path / "cli", tmp_path / "python")
    assert "drawings/set.pdf" in files_under(tmp_path / "python")


def test_tessella_fabricate_on_a_run_folder_from_python_gives_the_same_package(roof_obj, tmp_path, cli_env):
    result = tessella.rationalize(tessella.read_mesh(str(roof_obj)))
    tessella.write_run_folder(result, str(tmp_path / "run"))
    run_cli("fabricate", tmp_path / "run", "--sheet-size", "A3", "--no-ifc", "--quiet", "-o", tmp_path / "cli", env=cli_env)
    tessella.write_package(tessella.fabricate(result, sheet_size="A3", ifc=False), str(tmp_path / "python"))
    assert_same_package(tmp_path / "cli", tmp_path / "python")
    # fabricate also takes the run folder's path, and a Run read back.
    from_path = tessella.fabricate(str(tmp_path / "run"), sheet_size="A3", ifc=False)
    tessella.write_package(from_path, str(tmp_path / "from-path"))
    assert_same_package(tmp_path / "cli", tmp_path / "from-path")


def test_package_arrays_and_audit(roof):
    V, F = roof
    package = tessella.fabricate(tessella.rationalize(V, F, tolerance="3mm"))
    m = F.shape[0]
    assert len(package.panel_ids) == m and package.panel_corners.shape == (m, 3, 3)
    assert sorted(package.panel_sequence) == list(range(1, m + 1))
    assert sum(t.count for t in package.types) == m
    assert [t.count for t in package.types] == sorted((t.count for t in package.types), reverse=True)
    # Each panel's corners are its type's drawing-frame corners moved by its rotation and translation.
    shapes = np.array([t.shape for t in package.types])
    for f in range(m):
        t = package.panel_type[f]
        x1, x2, y2 = shapes[t]
        drawing = np.array([[0, 0, 0], [x1, 0, 0], [x2, y2, 0]], dtype=float)
        R, T = package.panel_rotation[f], package.panel_translation[f]
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-12)
        placed = {tuple(np.round(R @ c + T, 9)) for c in drawing}
        assert placed == {tuple(np.round(c, 9)) for c in package.panel_corners[f]}
    a = package.audit
    assert a.passed == package.passed and a.joints == len(package.joint_ids) == package.joint_dev.shape[0]
    assert a.dev_max == pytest.approx(package.joint_dev.max(), abs=0) and a.violations == int((~package.joint_pass).sum())
    assert json.loads(json.dumps(package.to_dict()))["audit"]["dev_max"] == a.dev_max
    # One name for the installation face (issue 28): face_mark F/B, the OBJ triangle as mesh_triangle.
    panels = package.to_dict()["panels"]
    assert [p["face_mark"] for p in panels] == ["B" if b else "F" for b in package.panel_is_back]
    assert [p["mesh_triangle"] for p in panels] == list(range(m))
    assert not any("face" in p or "hand" in p for p in panels)
    recomputed = tessella.audit(package)  # written to a temporary folder, rebuilt and compared
    assert recomputed.matches_stored and recomputed.differences == [] and recomputed.files_compared > 10
    assert recomputed.summary.dev_max == a.dev_max
    tight = tessella.audit(package, tolerance="0.001mm")
    assert not tight.passed and tight.summary.violations > 0  # a failed audit is a result


def test_a_written_package_reads_back_and_audits_as_the_cli_audits_it(roof, tmp_path):
    V, F = roof
    package = tessella.fabricate(tessella.rationalize(V, F))
    tessella.write_package(package, str(tmp_path / "pkg"))
    back = tessella.read_package(str(tmp_path / "pkg"))
    assert np.array_equal(back.joint_dev, package.joint_dev)
    assert np.array_equal(back.panel_corners, package.panel_corners)
    assert back.panel_ids == package.panel_ids
    from_files = tessella.audit(str(tmp_path / "pkg"))
    cli = json.loads(run_cli("audit", tmp_path / "pkg", "--json").stdout)
    assert from_files.matches_stored and cli["matches_stored"]
    assert from_files.passed == cli["pass"]
    assert from_files.summary.dev_max == cli["joint_dev"]["max"]


@pytest.mark.parametrize(
    "option, value, flag",
    [
        ("joint", "-3mm", "--joint"),
        ("sheet", "3210", "--sheet"),
        ("dxf_version", "r14", "--dxf-version"),
        ("sheet_size", "B2", "--sheet-size"),
        ("type_sheets", "two", "--type-sheets"),
        ("date", "1st of May", "--date"),
        ("member_section", "60mm", "--member-section"),
        ("joint_min", "wide", "--joint-min"),
    ],
)
def test_bad_fabrication_settings_are_value_errors_with_the_clis_message(roof, tmp_path, option, value, flag):
    V, F = roof
    result = tessella.rationalize(V, F, max_iterations=2)
    tessella.write_run_folder(result, str(tmp_path / "run"))
    with pytest.raises(ValueError) as error:
        tessella.fabricate(result, **{option: value})
    assert str(error.value) == cli_error("fabricate", tmp_path / "run", flag, value, "-o", tmp_path / "pkg")
    assert not (tmp_path / "pkg").exists()


def test_writers_never_replace_a_folder_of_other_files(roof, tmp_path):
    V, F = roof
    result = tessella.rationalize(V, F, max_iterations=2)
    keep = tmp_path / "mine"
    keep.mkdir()
    (keep / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="not a tessella run or package folder"):
        tessella.write_package(tessella.fabricate(result), str(keep))
    with pytest.raises(ValueError, match="not a tessella run or package folder"):
        tessella.write_run_folder(result, str(keep))
    assert files_under(keep) == ["notes.txt"]
    with pytest.raises(ValueError, match="is a file"):
        tessella.write_run_folder(result, str(keep / "notes.txt"))
    with pytest.raises(OSError):
        tessella.write_run_folder(result, str(tmp_path / "missing" / "run"))
    # A tessella folder is replaced whole.
    tessella.write_run_folder(result, str(tmp_path / "run"))
    tessella.write_run_folder(tessella.rationalize(V, F, max_iterations=1), str(tmp_path / "run"))
    assert tessella.read_run_folder(str(tmp_path / "run")).info["iterations"] == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine", "run"]  # no staging folders left


def test_writers_refuse_to_replace_the_folder_their_input_lies_in(roof, tmp_path):
    """As `tessella run pkg/surface.obj -o pkg` is refused: the input would be replaced."""
    V, F = roof
    tessella.write_run_folder(tessella.rationalize(V, F, max_iterations=2), str(tmp_path / "run"))
    surface = tmp_path / "run" / "surface.obj"
    before = surface.read_bytes()
    result = tessella.rationalize(tessella.read_mesh(str(surface)), max_iterations=2)
    with pytest.raises(ValueError, match="is a file of the output folder"):
        tessella.write_run_folder(result, str(tmp_path / "run"))
    with pytest.raises(ValueError, match="is a file of the output folder"):
        tessella.write_package(tessella.fabricate(result), str(tmp_path / "run"))
    assert surface.read_bytes() == before
    tessella.write_run_folder(result, str(tmp_path / "elsewhere"))  # any other folder is fine


def test_run_round_trip_keeps_the_panels_to_the_bit(roof, tmp_path):
    V, F = roof
    result = tessella.rationalize(V, F)
    tessella.write_run_folder(result.run, str(tmp_path / "run"))
    back = tessella.read_run_folder(str(tmp_path / "run"))
    for name in ("V", "F", "type_of_face", "types", "panel_corners", "is_back"):
        assert np.array_equal(getattr(back, name), getattr(result, name)), name
    assert back.info["max_joint_dev"] == result.max_joint_dev
    assert back.info["input_path"] == "mesh"
    assert json.loads(json.dumps(back.to_dict()))["options"]["surface_tolerance"] == "50mm"


def test_rewriting_a_tessella_folder_keeps_the_files_a_user_added(roof, tmp_path):
    V, F = roof
    result = tessella.rationalize(V, F, max_iterations=2)
    tessella.write_package(tessella.fabricate(result), str(tmp_path / "pkg"))
    (tmp_path / "pkg" / "NOTES.txt").write_text("site visit: check T02")
    tessella.write_package(tessella.fabricate(result, joint="10mm"), str(tmp_path / "pkg"))
    assert (tmp_path / "pkg" / "NOTES.txt").read_text() == "site visit: check T02"
    manifest = json.loads((tmp_path / "pkg" / "tessella-manifest.json").read_text())
    assert "NOTES.txt" not in [entry["path"] for entry in manifest["files"]]
    assert json.loads((tmp_path / "pkg" / "fabrication.json").read_text())["job"]["joint_width_mm"] == 10
    tessella.write_run_folder(result, str(tmp_path / "run"))
    (tmp_path / "run" / "photo.jpg").write_bytes(b"\xff\xd8")
    tessella.write_run_folder(result, str(tmp_path / "run"))
    assert (tmp_path / "run" / "photo.jpg").read_bytes() == b"\xff\xd8"


def test_audit_finds_a_changed_file_as_tessella_audit_does(roof, tmp_path):
    V, F = roof
    tessella.write_package(tessella.fabricate(tessella.rationalize(V, F, max_iterations=5)), str(tmp_path / "pkg"))
    clean = tessella.audit(str(tmp_path / "pkg"))
    assert clean.matches_stored and clean.files_compared > 10
    report = tmp_path / "pkg" / "report.html"
    report.write_bytes(report.read_bytes().replace(b"</body>", b"<p>edited</p></body>"))
    changed = tessella.audit(str(tmp_path / "pkg"))
    cli = json.loads(run_cli("audit", tmp_path / "pkg", "--json").stdout)
    assert not changed.matches_stored and not cli["matches_stored"]
    assert changed.differences == cli["differences"]
    assert any("report.html" in line for line in changed.differences)


def test_a_package_file_the_user_edited_is_replaced_only_with_force(roof_obj, tmp_path):
    """Issue 31: a folder stays the user's where its files changed since tessella wrote them."""
    result = tessella.rationalize(tessella.read_mesh(str(roof_obj)), tolerance="3mm")
    package = tessella.fabricate(result, ifc=False)
    out = tmp_path / "pkg"
    tessella.write_package(package, str(out))
    tessella.write_package(package, str(out))  # its own files, unchanged: replaced
    report = out / "report.html"
    report.write_text(report.read_text() + "<!-- checked -->")
    with pytest.raises(ValueError, match="report.html: changed since tessella wrote it"):
        tessella.write_package(package, str(out))
    assert report.read_text().endswith("<!-- checked -->")
    tessella.write_package(package, str(out), force=True)
    assert not report.read_text().endswith("<!-- checked -->")
    run = tmp_path / "run"
    tessella.write_run_folder(result, str(run))
    (run / "types.csv").write_text((run / "types.csv").read_text() + "\n")
    with pytest.raises(ValueError, match="types.csv: changed since tessella wrote it"):
        tessella.write_run_folder(result, str(run))
    tessella.write_run_folder(result, str(run), force=True)
