#pragma once
#include <string>

#include "fabricate/run_record.h"
#include "optimize/panelization.h"
#include "optimize/place_panels.h"
#include "package/load_input.h"

namespace tessella {

/// A clustering and its record: the panels (surface unchanged), their joint and corner
/// deviations, and the run folder's record (one history entry, iteration 0: the clustering).
struct ClusteredRun {
  Panelization panels;
  JointDeviations joints;
  CornerDeviations corners;
  double summed_distance = 0.0;  ///< Σ_f D(face, canonical), model units²
  double diagonal = 0.0;         ///< of the used vertices, model units
  double seconds = 0.0;
  RunRecord record;
};

/// `tessella cluster` composed once, for the CLI and Python alike: `types` congruence classes of
/// the faces (k-means, 50 iterations at most), each face placed as its class's canonical; ε
/// (`tolerance_text`, "3mm" or "0.05%") is only recorded for the audit and the verdict. `label`
/// names the input in messages and the record (empty: input.path). Throws InvalidInput when types
/// is not in [1, #F] or the tolerance does not parse.
ClusteredRun cluster_input(const LoadedInput& input, int types, bool allow_mirror, const std::string& tolerance_text,
                           const std::string& label = "");

}  // namespace tessella
