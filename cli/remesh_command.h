#pragma once
#include <string>

#include "cli/common.h"
#include "package/remesh_settings.h"
#include "optimize/remesh_surface.h"

namespace tessella {

/// `tessella remesh INPUT [--edge 1.5m|mean] [--direction DEG] [--tolerance 3mm] -o LAYOUT.obj`
/// (docs/design.md §3.8): a new triangulation of the input's surface built for repetition.
struct RemeshCommandOptions : RemeshSettings {
  std::string input;
  std::string output;                ///< .obj or .ply; its first line says it is a remeshed layout
  std::string tolerance = "3mm";     ///< ε the lattice candidates are scored at
  CommonOptions common;
};

struct RemeshCommandResult {
  RemeshResult remesh;
  LayoutQuality input_quality;       ///< the architect's layout, measured the same way
  double edge_length = 0.0;          ///< model units
  LengthUnit units = LengthUnit::m;
};

/// Checks the options, reads the input, remeshes it and writes the layout atomically. Throws
/// InvalidInput / IoError, with nothing written, for bad options or input, an edge the shape
/// refuses, or an output path that is a folder, lies in a missing folder, is the input or is not
/// .obj/.ply.
RemeshCommandResult run_remesh(const RemeshCommandOptions& options);

/// The one-line summary (with the architect's layout beside it) and the --json object.
std::string remesh_summary_line(const RemeshCommandResult& result, const RemeshCommandOptions& options);
std::string remesh_summary_json(const RemeshCommandResult& result, const RemeshCommandOptions& options);

}  // namespace tessella
