# Type stubs of the compiled module (python/src). Lengths are in model units unless a name ends
# in _mm or _deg; tolerances and fabrication lengths are text with a unit ("3mm", "0.05%").
# tests: python/tests/test_stubs.py checks every name and parameter here against the module.
from os import PathLike
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int32]
BoolArray = npt.NDArray[np.bool_]
StrPath = Union[str, "PathLike[str]"]

class Mesh:
    """A validated triangle mesh; V and F are views of its own storage."""
    def __init__(self, V: ArrayLike, F: ArrayLike, units: str = "m", *, weld: str = "off", seam_gap_mm: float = 36.0) -> None:
        """weld: "off", a length ("0.1mm") or a share of the diagonal ("0.0001%"); seam_gap_mm: millimetres."""
    @property
    def V(self) -> FloatArray:
        """(n, 3) vertex positions, model units (writable view)."""
    @V.setter
    def V(self, V: ArrayLike) -> None: ...
    @property
    def F(self) -> IntArray:
        """(m, 3) 0-based vertex indices (read-only view)."""
    @property
    def path(self) -> str: ...
    @property
    def sha256(self) -> str: ...
    @property
    def units(self) -> str:
        """m, mm, cm, in or ft."""
    @property
    def warnings(self) -> list[str]: ...
    @property
    def welded_vertices(self) -> int:
        """File vertices merged into another by the weld."""
    @property
    def unreferenced_vertices(self) -> int:
        """File vertices no face uses (dropped)."""
    @property
    def open_seam_edges(self) -> int:
        """Boundary edges along another boundary edge within seam_gap_mm: joints no audit checks."""
    @property
    def open_seam_gap(self) -> float:
        """The widest open-seam gap, model units."""
    @property
    def vertex_of_file_vertex(self) -> IntArray:
        """(n_file,) the mesh vertex each file vertex became (-1: dropped)."""
    @property
    def diagonal(self) -> float:
        """Bounding-box diagonal of the used vertices, model units."""

def read_mesh(
    path: str,
    units: str = "m",
    triangulate: bool = False,
    *,
    weld: str = "0.0001%",
    seam_gap_mm: float = 36.0,
    max_faces: int = 5000000,
) -> Mesh:
    """weld: "off", a length ("0.1mm") or a share of the diagonal; seam_gap_mm: millimetres."""
def write_mesh(path: str, mesh: Union[Mesh, ArrayLike], F: Optional[ArrayLike] = None) -> None: ...
def example(name: str) -> Mesh: ...
def examples() -> dict[str, str]: ...

class IterationStats:
    iteration: int
    types: int
    max_joint_dev: float
    """Model units."""
    mean_joint_dev: float
    energy: float
    seconds: float
    solver_iterations: int
    merging: bool
    surface_dev_max: float
    """Model units."""
    accelerated: bool
    polishing: bool
    """A stalled merge attempt: the step had Lawson's minimax weights."""
    def to_dict(self) -> dict[str, Any]: ...

class _Panelization:
    @property
    def V(self) -> FloatArray:
        """(n, 3) optimized vertices, model units."""
    @property
    def F(self) -> IntArray: ...
    @property
    def type_of_face(self) -> IntArray:
        """(m,) index into types."""
    @property
    def types(self) -> FloatArray:
        """(k, 3) canonical triangles (x1, x2, y2), model units."""
    @property
    def panel_corners(self) -> FloatArray:
        """(m, 3, 3) [face, corner, xyz], model units."""
    @property
    def is_back(self) -> BoolArray: ...

class Run(_Panelization):
    @property
    def info(self) -> dict[str, Any]: ...
    @property
    def units(self) -> str: ...
    @property
    def met_tolerance(self) -> bool: ...
    @property
    def max_joint_dev(self) -> float: ...
    @property
    def vertex_surface_dev(self) -> FloatArray: ...
    def to_dict(self) -> dict[str, Any]: ...

class RationalizeResult(_Panelization):
    met_tolerance: bool
    met_joint_tolerance: bool
    met_surface_tolerance: bool
    tolerance_absolute: float
    surface_tolerance_absolute: float
    diagonal: float
    max_joint_dev: float
    mean_joint_dev: float
    corner_dev_max: float
    corner_dev_mean: float
    corner_dev_rms: float
    surface_dev_max: float
    surface_dev_mean: float
    boundary_dev_max: float
    folded_faces: int
    """Faces turned over against their input orientation by more than ε (surface tolerance only)."""
    class_types: int
    custom_panels: int
    iterations: int
    result_iteration: int
    seconds: float
    design_classes: int
    """The class count at which the unmoved input already met ε, when the result merged from those classes (0: grown from one)."""
    start_classes: int
    """The k-means start (classes of the unmoved input) the result grew from, when a start below the design's own count won (0: none)."""
    max_types: int
    """The class cap the run had (ε not met with class_types at it: more types would give room)."""
    max_iterations: int
    """The iteration cap the run had (ε not met with iterations at it: the cap ended the run)."""
    stopped: bool
    warnings: list[str]
    history: list[IterationStats]
    @property
    def joint_dev(self) -> FloatArray:
        """(e,) per edge, model units."""
    @property
    def edges(self) -> IntArray:
        """(e, 2) vertex indices."""
    @property
    def vertex_surface_dev(self) -> FloatArray: ...
    @property
    def open_seam_edges(self) -> int:
        """The input's boundary edges on open seams."""
    @property
    def open_seam_gap(self) -> float:
        """Model units."""
    @property
    def run(self) -> Run: ...
    def to_dict(self) -> dict[str, Any]: ...

def rationalize(
    mesh: Union[Mesh, ArrayLike],
    F: Optional[ArrayLike] = None,
    *,
    tolerance: str = "3mm",
    surface_tolerance: Optional[str] = "50mm",
    types: int = 1,
    max_types: Optional[int] = None,
    mode: str = "incremental",
    min_types: bool = False,
    merge_types: bool = True,
    design_classes: bool = True,
    merge_budget: float = 1.0,
    allow_mirror: bool = True,
    custom_share: float = 0.0,
    fairness: float = 0.1,
    alpha: float = 0.001,
    beta: float = 0.01,
    max_iterations: int = 10000,
    stall_iterations: int = 6,
    weights: str = "uniform",
    crease_angle: float = 30.0,
    accelerate: bool = False,
    fair: bool = False,
    remesh: Optional[str] = None,
    remesh_direction_deg: Optional[float] = None,
    compare_layouts: bool = True,
    units: Optional[str] = None,
    threads: int = 0,
    on_iteration: Optional[Callable[[IterationStats], object]] = None,
) -> RationalizeResult: ...

class ClusterResult(_Panelization):
    summed_distance: float
    """Model units squared."""
    max_joint_dev: float
    mean_joint_dev: float
    corner_dev_max: float
    corner_dev_mean: float
    corner_dev_rms: float
    met_tolerance: bool
    seconds: float
    @property
    def joint_dev(self) -> FloatArray: ...
    @property
    def edges(self) -> IntArray: ...
    @property
    def run(self) -> Run: ...
    def to_dict(self) -> dict[str, Any]: ...

def cluster(
    mesh: Union[Mesh, ArrayLike],
    F: Optional[ArrayLike] = None,
    *,
    types: int = 8,
    allow_mirror: bool = True,
    tolerance: str = "0.05%",
    units: Optional[str] = None,
    threads: int = 0,
) -> ClusterResult: ...

class FairResult:
    @property
    def V(self) -> FloatArray: ...
    @property
    def F(self) -> IntArray: ...
    @property
    def mesh(self) -> Mesh: ...
    energy_before: float
    energy_after: float
    ratio: float
    max_surface_deviation: float
    mean_surface_deviation: float
    diagonal: float
    units: str
    iterations: int
    solves: int
    seconds: float
    @property
    def face_error_before(self) -> FloatArray: ...
    @property
    def face_error_after(self) -> FloatArray: ...
    @property
    def pinned_vertices(self) -> IntArray: ...
    surface_tolerance: float
    """Model units; 0: none."""
    met_surface_tolerance: bool
    warnings: list[str]
    def to_dict(self) -> dict[str, Any]: ...

def fair(
    mesh: Union[Mesh, ArrayLike],
    F: Optional[ArrayLike] = None,
    *,
    mapping: str = "min",
    alpha: float = 50.0,
    beta: float = 50.0,
    pin: Union[None, str, Sequence[int], ArrayLike] = None,
    pin_angle_deg: float = 30.0,
    on_surface: bool = False,
    iterations: int = 50,
    surface_tolerance: str = "2%",
    units: Optional[str] = None,
    threads: int = 0,
) -> FairResult: ...

class RemeshResult:
    """A new layout of the design surface (`tessella remesh`); lengths in model units."""
    @property
    def V(self) -> FloatArray: ...
    @property
    def F(self) -> IntArray: ...
    @property
    def mesh(self) -> Mesh: ...
    note: str
    edge_length: float
    direction_deg: float
    symmetry_order: int
    mirror_symmetric: bool
    bays: int
    flattening: str
    offset: float
    estimated_classes: int
    @property
    def is_strip_face(self) -> IntArray: ...
    quality: dict[str, Any]
    input_quality: dict[str, Any]
    seconds: float
    warnings: list[str]

def remesh(
    mesh: Union[Mesh, ArrayLike],
    F: Optional[ArrayLike] = None,
    *,
    edge: str = "mean",
    direction_deg: Optional[float] = None,
    directions: int = 6,
    offsets: int = 3,
    tolerance: str = "3mm",
    crease_angle: float = 30.0,
    units: Optional[str] = None,
    threads: int = 0,
) -> RemeshResult:
    """A new triangulation of the design surface built for repetition (`tessella remesh`)."""
    ...

class AuditSummary:
    passed: bool
    tolerance_absolute: float
    tolerance_relative: float
    diagonal: float
    panels: int
    types: int
    joints: int
    dev_max: float
    dev_mean: float
    dev_rms: float
    dev_p95: float
    max_opening: float
    max_overlap: float
    max_slip: float
    max_step: float
    corner_dev_max: float
    corner_dev_mean: float
    corner_dev_rms: float
    surface_dev_max: float
    surface_dev_mean: float
    violations: int
    joint_width: float
    joint_min: float
    joint_max: float
    clashes: int
    out_of_range: int
    surface_tolerance: float
    surface_pass: bool
    def to_dict(self) -> dict[str, Any]: ...

class PanelType:
    id: str
    shape: tuple[float, float, float]
    count: int
    front_count: int
    back_count: int
    area: float
    edge_lengths: list[float]
    angles_deg: list[float]
    template_deviation: float
    panels: list[int]
    def to_dict(self) -> dict[str, Any]: ...

class Package:
    passed: bool
    audit: AuditSummary
    types: list[PanelType]
    job: dict[str, Any]
    units: str
    open_seam_edges: int
    input_warnings: list[str]
    run: Run
    V: FloatArray
    F: IntArray
    panel_ids: list[str]
    panel_type: npt.NDArray[np.int_]
    panel_zone: npt.NDArray[np.int_]
    panel_sequence: npt.NDArray[np.int_]
    panel_is_back: BoolArray
    panel_area: FloatArray
    panel_max_joint_dev: FloatArray
    panel_nodes: npt.NDArray[np.int_]
    panel_corners: FloatArray
    panel_rotation: FloatArray
    panel_translation: FloatArray
    panel_normal: FloatArray
    joint_ids: list[str]
    joint_panels: npt.NDArray[np.int_]
    joint_dev: FloatArray
    joint_gap: FloatArray
    joint_slip: FloatArray
    joint_step: FloatArray
    joint_length: FloatArray
    joint_pass: BoolArray
    member_length: FloatArray
    member_dihedral_deg: FloatArray
    member_types: list[str]
    def to_dict(self) -> dict[str, Any]: ...

class AuditResult:
    summary: AuditSummary
    passed: bool
    matches_stored: bool
    differences: list[str]
    files_compared: int
    units: str
    joint_dev: FloatArray
    def to_dict(self) -> dict[str, Any]: ...

def fabricate(
    run: Union[Run, RationalizeResult, ClusterResult, StrPath],
    *,
    joint: str = "12mm",
    kerf: str = "3mm",
    sheet: str = "3210x6000mm",
    project: str = "tessella",
    glass_thickness: str = "10mm",
    dxf_version: str = "r2000",
    gpu_instancing: bool = False,
    ifc: bool = True,
    member_section: str = "60x120mm",
    member_tolerance: str = "1mm",
    tolerance: Optional[str] = None,
    joint_min: Optional[str] = None,
    joint_max: Optional[str] = None,
    sheet_size: str = "A1",
    project_file: Optional[str] = None,
    client: str = "",
    revision: str = "",
    drawn_by: str = "",
    checked_by: str = "",
    drawing_prefix: str = "",
    glass_makeup: str = "",
    date: Optional[str] = None,
    sheet_trim: str = "20mm",
    zone_size: int = 100,
    type_sheets: str = "packed",
    status: str = "",
    threads: int = 0,
) -> Package: ...
def write_package(package: Package, path: StrPath, *, force: bool = False) -> None: ...
def write_run_folder(run: Union[Run, RationalizeResult, ClusterResult, StrPath], path: StrPath, *,
                     force: bool = False) -> None: ...
def read_run_folder(path: str) -> Run: ...
def read_package(path: StrPath) -> Package: ...
def audit(package: Union[Package, StrPath], tolerance: Optional[str] = None) -> AuditResult: ...
