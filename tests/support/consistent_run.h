#pragma once
// Header-only: it calls fabricate/, which only the tests of fabricate and the rooms above link.
#include <algorithm>
#include <filesystem>
#include <string>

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

/// `panelization` written as a run folder at `folder` with a record like a real run's at ε 3 mm:
/// the input's size and a placeholder checksum, the joint figures its panels give.
inline void write_hand_built_run(const std::filesystem::path& folder, const Panelization& panelization) {
  RunFolder run;
  run.panelization = panelization;
  run.info.input_faces = static_cast<int>(panelization.surface.F.rows());
  run.info.input_diagonal = bounding_box_diagonal(panelization.surface);
  run.info.input_sha256 = std::string(64, '1');
  run.info.tolerance = {.value = 0.003, .is_relative = false};
  record_joint_figures(run);
  std::filesystem::create_directories(folder);
  write_run_folder(folder.string(), run, panel_table(panelization));
}

}  // namespace tessella::testing
