#pragma once
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/panelization.h"
#include "optimize/place_panels.h"
#include "optimize/rationalize_options.h"
#include "optimize/run_history.h"

namespace tessella {

/// The loop's result: its figures (RunFigures, what the run's record keeps) and what only the
/// caller of the library sees.
struct RationalizeResult : RunFigures {
  Panelization panels;                 ///< the best iterate (within the surface tolerance first, then the lowest max joint deviation)
  std::vector<IterationStats> history;
  double surface_tolerance_absolute = 0.0;  ///< model units; 0: none
  double tolerance_absolute = 0.0;     ///< ε in model units
  double diagonal = 0.0;               ///< input bounding-box diagonal, model units
  CornerDeviations corner_dev;         ///< of the result, model units
  std::vector<double> vertex_surface_dev;  ///< #V: each result vertex's distance to the input, model units
  /// With a surface tolerance: faces turned over against their input orientation by more than ε
  /// (a corner past its opposite edge by more: the panels overlap their neighbours beyond the joint
  /// tolerance); any makes met_surface_tolerance false.
  int folded_faces = 0;
  int custom_panels = 0;
  double alpha_used = 0.0, beta_used = 0.0;  ///< the proximity weights of the returned run
  int class_types = 0;                 ///< types that are congruence classes (the rest are custom)
  bool stopped = false;                ///< stop_requested ended the run early (the verdicts hold for the iterate returned)
  std::vector<std::string> warnings;
  /// Set by the front ends when the input was a new layout of the design (package/remeshed_run.h):
  /// "layout: remeshed at 1.5 m from INPUT", what their summaries say first. Empty otherwise.
  std::string layout_note;
};

/// The rationalize loop of docs/design.md §3.2 (seed §III.C–D): recluster → refit canonicals → place →
/// fairness rotation → global Poisson solve, until every joint deviation ≤ ε or the caps are hit;
/// returns the best iterate either way. Works in a frame scaled to unit bounding-box diagonal;
/// reports in model units. The surface keeps the input's vertex and face order. Deterministic.
/// Above the loop, one search (docs/design.md §3.2): from the design's own classes and k-means
/// starts below them when the input repeats itself, and the least class count with minimize_types.
/// Throws InvalidInput for options out of range (check_rationalize_options).
RationalizeResult rationalize(const Mesh& input, const Topology& topology, const RationalizeOptions& options = {});

/// The design a run is held to when its input is another layout of it (a remeshed layout,
/// optimize/remesh_surface.h, whose nodes lie on the design and whose flat faces sag off it): the
/// surface tolerance then bounds every node and panel corner against this surface, its boundary and
/// its creases, as the contract of docs/design.md §2 states it, and the result's surface figures
/// are measured against it. The input's vertices, faces, boundary, corners and fold test stay the
/// run's own; of its creases, those on the design's curves are held to them.
struct HeldDesign {
  const Mesh& mesh;
  const Topology& topology;
};

/// rationalize() with the surface held to `design` instead of the input.
RationalizeResult rationalize(const Mesh& input, const Topology& topology, const RationalizeOptions& options,
                              const HeldDesign& design);

}  // namespace tessella
