#pragma once
// Header-only: it calls fabricate/, which only the tests of fabricate and the rooms above link.
#include <algorithm>

#include "fabricate/build_package.h"
#include "package/run_folder.h"

namespace tessella::testing {

/// A hand-built run record made to say what its panels say, as a real run records it: the joint
/// deviations of the panels, and the verdicts they give at the record's ε and surface tolerance.
/// The audit checks these figures against the panels (package/audit_run_record.h).
inline void record_joint_figures(RunFolder& run) {
  RunRecord& info = run.info;
  const Package package =
      build_package(run.panelization, {.tolerance = info.tolerance, .diagonal = info.input_diagonal});
  info.max_joint_dev = package.audit.dev_max;
  info.mean_joint_dev = package.audit.dev_mean;
  info.met_joint_tolerance = info.max_joint_dev <= info.tolerance.absolute(info.input_diagonal);
  info.met_surface_tolerance =
      info.surface_tolerance.value <= 0 ||
      std::max(info.surface_dev_max, info.boundary_dev_max) <= info.surface_tolerance.absolute(info.input_diagonal);
  info.met_tolerance = info.met_joint_tolerance && info.met_surface_tolerance;
}

}  // namespace tessella::testing
