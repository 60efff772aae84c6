#pragma once
#include <functional>
#include <string>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"
#include "fabricate/package.h"
#include "package/load_input.h"
#include "package/rationalize_settings.h"
#include "package/remesh_settings.h"
#include "optimize/rationalize.h"
#include "optimize/remesh_surface.h"

namespace tessella {

/// A run on a new layout of the input's surface (`tessella run --remesh`, docs/design.md §3.8):
/// the layout, and what the run folder and the report say about it.
struct RemeshedStart {
  Mesh layout;
  Topology topology;
  RemeshResult remesh;
  LayoutQuality input_quality;  ///< the architect's layout, measured the same way
  double edge_length = 0.0;     ///< model units
  std::string note;             ///< "layout: remeshed at 1.5 m from INPUT"
};

/// Remeshes `input` at settings.remesh (the edge) with settings.remesh_direction; ε scores the
/// lattices. Throws InvalidInput prefixed with the input's path when the surface or the edge is refused.
RemeshedStart remesh_for_run(const LoadedInput& input, const RationalizeSettings& settings, LengthUnit units,
                             const Tolerance& tolerance, long max_faces);

/// One layout's outcome for the side by side (LayoutOutcome, fabricate/package.h): `quality`, the
/// run's types, repeat figures, joints and iterations, the surface deviation measured against the
/// design, and the loop's seconds plus `extra_seconds` (the remesh's, for the remeshed layout).
LayoutOutcome layout_outcome(const LayoutQuality& quality, const RationalizeResult& run, double surface_dev_to_design,
                             double extra_seconds);

/// The run's layout record (rationalization.json's "layout", written by write_run_folder): the
/// note, the edge, the lattice, the remeshed layout's outcome and, when compared, the architect's.
LayoutRecord layout_record(const RemeshedStart& start, const LayoutOutcome& remeshed, const LayoutOutcome* architect);

/// What a remeshed run does after the loop has run on the layout, held to the design
/// (HeldDesign; `tessella rationalize --remesh` and Python's rationalize(remesh=…) alike): the
/// result's layout note and, with `compare`, the architect's layout rationalized with
/// `architect_options` at `surface_bound` for the side by side. `progress` (may be empty) receives
/// one line per step. Returns the run's layout record.
LayoutRecord finish_remeshed_run(const LoadedInput& input, const RemeshedStart& start, RationalizeOptions architect_options,
                                 const Tolerance& surface_bound, bool compare, RationalizeResult& result,
                                 const std::function<void(const std::string&)>& progress);

}  // namespace tessella
