#pragma once
#include <string>

#include "cli/common.h"
#include "optimize/cluster_triangles.h"

namespace tessella {

/// `tessella cluster INPUT --types N [--no-mirror] -o RUN` (docs/architecture.md §2): congruence classes
/// without deforming the surface, as panel-clustering plug-ins do.
struct ClusterCommandOptions {
  std::string input;
  std::string output;
  int types = 8;
  bool no_mirror = false;
  std::string tolerance = "0.05%";  ///< only for the run folder's audit reference
  CommonOptions common;
};

struct ClusterSummary {
  int types = 0;
  double summed_distance = 0.0;                 ///< model units²
  double corner_mean = 0.0, corner_rms = 0.0, corner_max = 0.0;  ///< model units
  double max_joint_dev = 0.0;
  double diagonal = 0.0;
  double seconds = 0.0;
};

/// Runs the command; throws InvalidInput/IoError before writing anything on bad input.
ClusterSummary run_cluster(const ClusterCommandOptions& options);

}  // namespace tessella
