#pragma once
#include <Eigen/Core>

#include "core/units.h"
#include "fabricate/package.h"

namespace tessella::testing {

struct VaultPackageOptions {
  int columns = 5;                   ///< grid cells along the vault's axis (x)
  int rows = 3;                      ///< strips across the arc; strip j has chord `chord[j % 3]`
  double cell_length = 1.2;          ///< model units (metres by default)
  double noise = 0.002;              ///< vertex perturbation amplitude, model units
  double tolerance_absolute = 0.004; ///< ε, model units
  LengthUnit units = LengthUnit::m;
  Eigen::Vector3d site_offset = Eigen::Vector3d::Zero();  ///< added to every vertex (site coordinates)
};

/// A fabrication package for the export tests: a faceted barrel vault (columns × rows rectangles,
/// diagonals alternating so half the panels are turned over), every vertex perturbed by a
/// deterministic `noise`, each face covered by its strip's ideal right triangle placed by an exact
/// rigid (Kabsch) fit, then fabricate/build_package (types, IDs, placement, joint audit, nodes,
/// members) and a synthetic rationalize history converging onto the audit figures. The joint
/// deviations are real corner mismatches of about `noise`. Lengths scale with `cell_length`.
Package vault_package(const VaultPackageOptions& options = {});

/// A remeshed run's layout record as `tessella run --remesh` writes it, for a package of `panels`
/// panels: the two layouts differ in every figure (so a test can tell which column a writer
/// printed); the architect's is recorded unless `compared` is false.
LayoutRecord remeshed_layout_record(int panels, bool compared = true);

}  // namespace tessella::testing
