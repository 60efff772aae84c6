#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/internal/surface_oracle.h"

namespace tessella::internal {

/// The design's feature curves: the boundary, and creases where the surface folds (the groins of
/// a groined vault, the ridges of a folded plate). Both are lines the architect drew; the surface
/// band holds vertices on them as on the boundary, so that sliding along the surface does not carry
/// a vertex over a fold (where it would tear the panels on either side apart or turn them over).
struct FeatureCurveOptions {
  double crease_angle_deg = 30.0;  ///< an interior edge whose faces' normals differ more is a crease; ≥ 180: none
  double corner_angle_deg = 30.0;  ///< a curve vertex turning more than this is a corner
  int min_crease_edges = 3;        ///< shorter lines of crease edges are slivers, not creases
};

struct FeatureCurves {
  std::vector<int> edges;     ///< boundary edges and creases, ascending edge ids
  std::vector<int> vertices;  ///< vertices on them, ascending
  /// Ascending: curve vertices where other than two curve edges meet (a crease's end, a crease
  /// reaching the boundary, junctions) or where the curve turns by more than the corner angle.
  std::vector<int> corners;
  int creases = 0;            ///< how many of `edges` are interior
};

FeatureCurves feature_curves(const Mesh& mesh, const Topology& topology, const FeatureCurveOptions& options = {});

/// The curves of a new layout of a design (a remeshed layout): its boundary, and of its creases
/// those whose two ends lie on a curve of the design (`design`'s boundary queries answer for the
/// design's curves). A fold of the layout where the design has none is no line the architect drew.
FeatureCurves feature_curves_on(const Mesh& mesh, const Topology& topology, const FeatureCurveOptions& options,
                                const SurfaceOracle& design);

}  // namespace tessella::internal
