#pragma once
#include "core/units.h"
#include "fabricate/package.h"
#include "optimize/panelization.h"

namespace tessella {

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

/// The fabrication package of docs/design.md (first design §5) as plain data: types reordered and named (order_types),
/// panels numbered along the installation sequence (number_panels) and placed (place_panel), the
/// joint audit (audit_joints), nodes and members (build_nodes_and_members). Package::panelization
/// is the input with its types permuted into T01 … order (type_of_face renumbered to match); panels
/// stay in face order. Throws InvalidInput when sizes disagree, a type index is out of range, or a
/// panel is turned over while allow_mirror is false.
Package build_package(const Panelization& panelization, const PackageOptions& options);

}  // namespace tessella
