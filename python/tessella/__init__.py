"""tessella from Python: rationalize triangulated freeform roofs and facades into few congruent
panel types (Singh & Schaefer 2010) and write their fabrication packages.

The library API over NumPy arrays, with the CLI's defaults and messages::

    import tessella
    mesh = tessella.read_mesh("roof.obj", units="m")
    result = tessella.rationalize(mesh, tolerance="3mm")
    package = tessella.fabricate(result, joint="12mm")
    tessella.write_package(package, "roof-package")
    sweep = tessella.sweep("roof.obj", "roof-sweep", tolerance=["2mm", "3mm", "4mm"])  # tessella/sweep.py

Lengths are in the model's units unless a name ends in _mm; tolerances and fabrication lengths are
text with a unit ("3mm", "0.05%" of the bounding-box diagonal). Bad input raises ValueError with
the CLI's one-line message; an unmet tolerance or a failed audit is a result field, not an error.
"""
from ._tessella import (
    AuditResult,
    AuditSummary,
    ClusterResult,
    FairResult,
    IterationStats,
    Mesh,
    Package,
    PanelType,
    RationalizeResult,
    Run,
    __version__,
    audit,
    cluster,
    example,
    examples,
    fabricate,
    fair,
    remesh,
    RemeshResult,
    rationalize,
    read_mesh,
    read_package,
    read_run_folder,
    write_mesh,
    write_package,
    write_run_folder,
)
from .sweep import SweepResult, sweep

__all__ = [
    "AuditResult",
    "AuditSummary",
    "ClusterResult",
    "FairResult",
    "IterationStats",
    "Mesh",
    "Package",
    "PanelType",
    "RationalizeResult",
    "Run",
    "__version__",
    "audit",
    "cluster",
    "example",
    "examples",
    "fabricate",
    "fair",
    "remesh",
    "RemeshResult",
    "SweepResult",
    "rationalize",
    "read_mesh",
    "read_package",
    "read_run_folder",
    "sweep",
    "write_mesh",
    "write_package",
    "write_run_folder",
]
