#pragma once

namespace tessella {

// The rationalize run's history as run folders keep it (rationalization.json's history and sweep)
// and the report plots it: the persisted part of IterationStats and of a surface-tolerance sweep.

/// The figures a rationalize run ends with that its record keeps (rationalization.json's status
/// and surface_dev): defined once, and both the loop's result (RationalizeResult) and the run's
/// record (RunRecord) are one, so that no layer copies them field by field. Model units.
struct RunFigures {
  bool met_tolerance = false;          ///< every joint within ε (and, with a surface tolerance, the surface within it)
  bool met_joint_tolerance = false;    ///< every joint within ε
  bool met_surface_tolerance = true;   ///< the surface within its tolerance (true when there is none)
  int iterations = 0;
  double seconds_total = 0.0;
  /// The iteration whose panels are returned: with merge_types, later iterations may be attempts
  /// with fewer classes that did not meet ε, and the history lists them too (0: unknown).
  int result_iteration = 0;
  /// The class count at which the unmoved input already met ε, when the returned run started from
  /// those classes; 0 when it grew from one class.
  int design_classes = 0;
  /// The k-means start (classes of the unmoved input) the returned run grew from, when a restart
  /// below the design's count won (RationalizeOptions::start_from_design_classes); 0 otherwise.
  int start_classes = 0;
  /// The caps the run had (its options' max_types and max_iterations), so that a caller can say
  /// which one ended a run that did not meet ε (0: not recorded).
  int max_types = 0, max_iterations = 0;
  double max_joint_dev = 0.0, mean_joint_dev = 0.0;      ///< of the result's panels
  double surface_dev_max = 0.0, surface_dev_mean = 0.0;  ///< result vertices and panel corners to the input
  double boundary_dev_max = 0.0;                         ///< result boundary vertices to the input boundary curve
};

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
