#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"
#include "fabricate/package.h"

namespace tessella {

struct JointAuditOptions {
  Tolerance tolerance;            ///< ε, absolute or relative to `diagonal`
  double diagonal = 0.0;          ///< the input's bounding-box diagonal, model units
  double surface_dev_max = 0.0;   ///< optimized surface to the input (from the run), passed through
  double surface_dev_mean = 0.0;
  double joint_width = 0.0;       ///< nominal joint width, model units (0: no physical joint checks)
  double joint_min = 0.0, joint_max = 0.0;  ///< allowed glass-to-glass width, model units
  double surface_tolerance = 0.0; ///< model units; 0: none (surface_dev_max is not checked)
};

struct JointAudit {
  std::vector<Joint> joints;               ///< ordered by (sequence of panel_a, of panel_b), IDs J00001 …
  AuditSummary summary;
  std::vector<double> panel_max_joint_dev; ///< #panels: worst dev over each panel's joints (0 if none)
};

/// The ε test of docs/design.md §2 on every interior edge of `surface`: dev at both ends, the joint's
/// dev = their max, pass iff dev ≤ ε; gap, slip and step by decompose_joint, the joint reporting
/// the end with the larger |d| (u on ties). Summary: dev max, mean, RMS and p95 (nearest rank:
/// the ⌈0.95 N⌉-th smallest); max opening, max overlap (a positive magnitude), max |slip| and
/// max |step| over both ends of every joint; corner deviation (placed corner to its surface
/// vertex) over all corners; the 20 worst joints (dev descending, ties by joint ID); the repeat
/// figures of the panels' types (repeat_share).
/// Physical checks (AuditSummary): clashes where joint_width + gap < 0 at an end, joints whose
/// joint_width + gap leaves [joint_min, joint_max], the surface deviation against its tolerance;
/// `pass` needs every one.
/// Uses only each panel's corners, id and sequence; normals and centroids come from the corners, so
/// an audit recomputed from the package files is identical. Precondition: panels[f] is face f.
JointAudit audit_joints(const Mesh& surface, const Topology& topology, const std::vector<Panel>& panels,
                        const JointAuditOptions& options);

}  // namespace tessella
