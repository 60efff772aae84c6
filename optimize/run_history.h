#pragma once

namespace tessella {

// The rationalize run's history as run folders keep it (rationalization.json's history and sweep)
// and the report plots it: the persisted part of IterationStats and of a surface-tolerance sweep.

/// One row of the rationalize history (rationalization.json), for the convergence plot.
struct IterationRecord {
  int iteration = 0;
  int types = 0;
  double max_joint_dev = 0.0;
  double mean_joint_dev = 0.0;
  double energy = 0.0;
  double seconds = 0.0;
};

/// One run of a surface-tolerance sweep (rationalize at several bounds for the same ε).
struct SweepRecord {
  double surface_tolerance = 0.0;  ///< model units; 0: none
  int types = 0;
  bool met_tolerance = false;      ///< ε and the surface tolerance
  double max_joint_dev = 0.0, surface_dev_max = 0.0;  ///< model units
  int iterations = 0;
  double seconds = 0.0;
  bool kept = false;               ///< the run whose panels the folder holds
};

}  // namespace tessella
