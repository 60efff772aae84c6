#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/units.h"
#include "fabricate/repeat_share.h"
#include "optimize/canonical_triangle.h"
#include "optimize/layout_quality.h"
#include "optimize/panelization.h"
#include "optimize/run_history.h"
#include "fabricate/run_record.h"

namespace tessella {

/// One panel type (docs/design.md §8.1): types are ordered by count (descending), then area, and named
/// T01, T02, … in that order. Lengths in model units unless a name says otherwise.
struct PanelType {
  std::string id;                    ///< "T01"
  CanonicalTriangle shape;           ///< drawing frame: c0 at origin, c0→c1 along +x, CCW from the front
  int count = 0;
  int front_count = 0;
  int back_count = 0;
  double area = 0.0;
  std::array<double, 3> edge_lengths{};  ///< l0 = |c1−c0|, l1 = |c2−c1|, l2 = |c0−c2|
  std::array<double, 3> angles_deg{};    ///< interior angles at c0, c1, c2
  double template_deviation = 0.0;       ///< max corner deviation of its panels from their faces
  std::vector<int> panels;               ///< indices into Package::panels, in sequence order
};

/// One placed panel. Its corner k stands for surface vertex `nodes[k]`.
struct Panel {
  std::string id;         ///< "T03-0127": type and number within the type, in installation order
  int face = 0;           ///< face index in surface.obj
  int type = 0;           ///< index into Package::types
  bool is_back = false;   ///< hand: turned over relative to the type's front face
  int zone = 0;           ///< installation zone from 1 (installation_sequence: zone 1 holds the start edge)
  int sequence = 0;       ///< 1-based installation order over all panels
  bool is_closing = false;  ///< fitted last between panels on all three sides (not read back from CSV)
  std::array<int, 3> nodes{};
  std::array<int, 3> drawing_corner{};  ///< corner k of this panel is corner drawing_corner[k] (c0..c2) of its type
  Eigen::Matrix3d corners = Eigen::Matrix3d::Zero();  ///< rows: placed corner k, model units
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward unit normal (the face's orientation)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< drawing frame → model, det +1
  Eigen::Vector4d quaternion_wxyz = Eigen::Vector4d(1, 0, 0, 0);  ///< the same rotation, unit, w ≥ 0
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< model = rotation · drawing + translation
  double area = 0.0;
  double max_joint_dev = 0.0;     ///< worst joint deviation on its edges, model units
  std::vector<int> neighbours;    ///< indices into Package::panels across its edges
};

/// The installation face mark every output spells the same way (docs/design.md §8.3): "F", the
/// type's front face out, or "B", turned over (back face out). Files name it `face_mark`.
inline const char* face_mark(const Panel& panel) { return panel.is_back ? "B" : "F"; }

/// One interior edge shared by two panels (docs/design.md §2). Separation d = B_x − A_x at each end is
/// split into gap (across the joint, in the tangent plane: + opening, − overlap), slip (along the
/// joint) and step (along the surface normal); the joint's figures are the larger-magnitude end.
struct Joint {
  std::string id;          ///< "J00001"
  int panel_a = 0, panel_b = 0;  ///< indices into Package::panels, a < b by sequence
  int node_u = 0, node_v = 0;    ///< surface vertices, u < v
  double length = 0.0;
  double dev_u = 0.0, dev_v = 0.0, dev = 0.0;
  double gap = 0.0, slip = 0.0, step = 0.0;
  bool pass = true;
};

struct Node {
  int index = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int valence = 0;
  bool is_boundary = false;
  std::vector<int> panels;   ///< indices into Package::panels
  std::vector<int> members;  ///< indices into Package::members
};

struct Member {
  std::string id;            ///< "M00001"
  int node_u = 0, node_v = 0;
  double length = 0.0;
  double dihedral_deg = 0.0; ///< kink angle between the two panels' normals (0 = flat); 0 on the boundary
  bool is_boundary = false;
  std::string member_type;   ///< "L01" …: lengths grouped within the member tolerance
};

struct JointRef {
  std::string joint_id;
  std::string panel_a, panel_b;
  double dev = 0.0;
};

/// The audit figures of audit.json (docs/architecture.md §5.7), lengths in model units.
struct AuditSummary {
  double tolerance_absolute = 0.0;
  double tolerance_relative = 0.0;
  double diagonal = 0.0;
  int panels = 0, types = 0, joints = 0;
  RepeatShare repeat;           ///< how many of the panels share their type (counts.types_repeated …)
  double dev_max = 0.0, dev_mean = 0.0, dev_rms = 0.0, dev_p95 = 0.0;
  double max_opening = 0.0, max_overlap = 0.0, max_slip = 0.0, max_step = 0.0;
  double corner_dev_max = 0.0, corner_dev_mean = 0.0, corner_dev_rms = 0.0;
  double surface_dev_max = 0.0, surface_dev_mean = 0.0;
  int violations = 0;           ///< joints with dev > ε
  /// The physical checks beside ε (model units). The cut outline is inset by half the joint width
  /// on every edge, so the glass-to-glass width of a joint end is joint_width + gap: panels clash
  /// where it is below 0 (an overlap wider than the joint), and it must stay within
  /// [joint_min, joint_max] for the sealant or gasket.
  double joint_width = 0.0;     ///< nominal joint width; 0: not checked (a cluster-only package)
  double joint_min = 0.0, joint_max = 0.0;  ///< the allowed glass-to-glass range
  int clashes = 0;              ///< joints where joint_width + gap < 0 at an end
  int out_of_range = 0;         ///< joints whose glass-to-glass width leaves [joint_min, joint_max]
  double surface_tolerance = 0.0;  ///< 0: none stated
  bool surface_pass = true;     ///< surface_dev_max ≤ surface_tolerance (true when none)
  bool pass = true;             ///< every check: ε, clashes, joint range, surface tolerance
  std::vector<JointRef> worst;  ///< up to 20, worst first
};

/// One issue of the drawings, as the project file lists it (`revisions`).
struct Revision {
  std::string revision;     ///< "A"
  std::string date;         ///< ISO 8601 "YYYY-MM-DD"
  std::string description;  ///< "For tender", "Joint width 12 mm" …
};

/// A stock size of the glass order, mm. The first of JobInfo::stock_sizes is the one parts are
/// nested on first (the jumbo); a smaller one takes what is left where it holds it.
struct StockSize {
  double width_mm = 3210.0, height_mm = 6000.0;
};

/// Facts about the job that every export states.
struct JobInfo {
  std::string input_path;
  std::string input_sha256;
  std::string tool_version;
  std::string project_name = "tessella";
  // Title-block facts (`--project-file` or options); empty text prints as a blank field.
  std::string client;
  std::string drawing_prefix = "TS";  ///< drawing numbers are PREFIX-001 …
  std::string revision = "A";
  std::string issue_date;             ///< ISO 8601 "YYYY-MM-DD"; the CLI resolves it deterministically
  std::string drawn_by, checked_by;
  std::string status = "PRELIMINARY";  ///< issue status of the drawings ("FOR CONSTRUCTION")
  std::vector<Revision> revisions;     ///< the revision history, oldest first; empty: this issue only
  std::string glass_makeup;           ///< e.g. "10 mm monolithic toughened, uncoated"; empty: from the thickness
  bool allow_mirror = true;           ///< the run let panels be turned over (no `--no-mirror`)
  LengthUnit units = LengthUnit::m;
  double joint_width_mm = 12.0;
  double kerf_mm = 3.0;
  double glass_thickness_mm = 10.0;
  std::vector<StockSize> stock_sizes = {StockSize{}};  ///< the `--sheet` list, jumbo first
};

/// The options of build_package, kept in Package::options so that a package can be rebuilt and
/// audited from its run files (fabrication.json).
struct PackageOptions {
  Tolerance tolerance = {};         ///< ε of the joint audit
  double diagonal = 0.0;            ///< the input's bounding-box diagonal (model units); 0: the surface's
  double member_tolerance_mm = 1.0; ///< member lengths within this share a member type
  bool allow_mirror = true;         ///< false: a turned-over (back) panel is an error
  double surface_dev_max = 0.0;     ///< optimized surface to the input, from the run (model units)
  double surface_dev_mean = 0.0;
  double surface_tolerance = 0.0;   ///< model units; 0: none stated
  /// Allowed glass-to-glass joint width, mm; negative: half and one and a half times the joint width.
  double joint_min_mm = -1.0, joint_max_mm = -1.0;
  int max_zone_panels = 100;        ///< installation zone size (installation_sequence)
  JobInfo job = {};                 ///< copied into the package; job.units converts member_tolerance_mm
};

/// The allowed glass-to-glass joint width {least, largest}, in the unit of its arguments:
/// `joint_min` and `joint_max`, each where given (not negative), else half and one and a half
/// times the joint width.
inline std::array<double, 2> allowed_joint_range(double joint_width, double joint_min, double joint_max) {
  return {joint_min >= 0 ? joint_min : 0.5 * joint_width, joint_max >= 0 ? joint_max : 1.5 * joint_width};
}


/// Everything the package folder holds, as plain data; formats/ writes it.
struct Package {
  JobInfo job;
  PackageOptions options;      ///< what build_package was given; options.job is left empty (see job)
  Panelization panelization;
  std::vector<PanelType> types;
  std::vector<Panel> panels;   ///< in face order: panels[f] is face f
  std::vector<Joint> joints;
  std::vector<Node> nodes;
  std::vector<Member> members;
  AuditSummary audit;
  /// The run the package was made from (rationalization.json): its history, caps and starts, the
  /// per-vertex surface deviations, the sweep, what reading the input found and, for a remeshed
  /// run, the layout — which the report, the schedule, audit.json and the drawing set state.
  RunRecord run;
};

}  // namespace tessella
