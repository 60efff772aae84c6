#pragma once
#include <Eigen/Core>
#include <string>

#include "cli/common.h"
#include "optimize/fair_skew.h"

namespace tessella {

/// `tessella fair INPUT [--mapping …] [--alpha A] [--beta B] [--pin corners|FILE] [--pin-angle D]
/// [--on-surface] [--iterations N] [--surface-tolerance T] -o OUT.obj` (docs/architecture.md §2).
struct FairCommandOptions {
  std::string input;
  std::string output;           ///< OUT.obj or OUT.ply; the error files are written beside it
  std::string mapping = "min";  ///< min, reflection, rotation or parallelogram
  double alpha = 50.0;
  double beta = 50.0;
  std::string pin;              ///< empty, "corners", or a file of 0-based vertex indices
  double pin_angle_deg = 30.0;  ///< turning angle above which a boundary vertex is a corner
  bool on_surface = false;
  int iterations = 50;  ///< Levenberg–Marquardt iterations in total
  /// Every vertex ends within this of the input surface: "2%" (of the diagonal), "50mm", or "none".
  std::string surface_tolerance = "2%";
  CommonOptions common;
};

/// The files `tessella fair` writes for output OUT.obj: OUT-errors.csv (face, error_before,
/// error_after) and OUT-errors-before.ply / OUT-errors-after.ply (faces coloured blue → green
/// on one scale, 0 to the largest face error before fairing).
struct FairOutputPaths {
  std::string mesh, errors_csv, errors_before_ply, errors_after_ply;
};
FairOutputPaths fair_output_paths(const std::string& output);

/// Checks every option and the input (mesh, pin file) before any work, fairs the mesh with
/// fair_skew and writes the four files atomically. Throws InvalidInput / IoError, with nothing
/// written, for bad options, an unreadable or invalid input, a pin file with anything but vertex
/// indices in range, or an output path that is a folder, lies in a missing folder or is not
/// .obj/.ply.
FairSkewResult run_fair(const FairCommandOptions& options);

/// Face colours for error values on the scale [0, scale]: blue (0,0,255) at 0 to green (0,255,0)
/// at scale and above (all blue when scale is 0).
Eigen::Matrix<unsigned char, Eigen::Dynamic, 3> error_colours(const Eigen::VectorXd& error,
                                                              double scale);

/// The one-line summary and the --json object.
std::string fair_summary_line(const FairSkewResult& result, const FairCommandOptions& options);
std::string fair_summary_json(const FairSkewResult& result, const FairCommandOptions& options);

}  // namespace tessella
