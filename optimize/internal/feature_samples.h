#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/internal/feature_curves.h"

namespace tessella::internal {

/// The design's feature curves (boundary and creases) cut at their corners into polylines of input
/// vertices, and resampled for a new layout: each polyline into equal pieces of arc length near
/// the target edge, the samples lying on the input's edges (so exactly on the design curve) and
/// every corner kept as a sample (docs/design.md §3.8).
struct FeatureSamples {
  std::vector<Eigen::Vector3d> xyz;           ///< sample positions on the design curves, model units
  std::vector<Eigen::Vector2d> uv;            ///< the same samples in the flattening (linear along each edge)
  std::vector<int> input_vertex;              ///< the input vertex a sample is (corners, polyline ends), −1 inside an edge
  std::vector<std::array<int, 2>> segments;   ///< consecutive samples along a curve (indices into xyz)
  std::vector<char> segment_is_boundary;      ///< 1: on the boundary; 0: on a crease
};

/// A feature curve between two corners (or a closed loop without one, from its lowest vertex):
/// input vertices in order; `vertices.front() == vertices.back()` for a closed loop.
struct FeaturePolyline {
  std::vector<int> vertices;
  bool is_boundary = true;  ///< false: a crease
};

/// The polylines of `curves`, cut at its corners. Deterministic.
std::vector<FeaturePolyline> feature_polylines(const Mesh& mesh, const Topology& topology, const FeatureCurves& curves);

/// A point a layout wants on polyline `line`: at arc length `at` (model units, from its first
/// vertex), wanted the more the smaller `distance` is (a lattice node that far from the curve).
struct WantedSample {
  int line = 0;
  double at = 0.0, distance = 0.0;
};

/// Two polylines to be sampled alike (the two cuts of a symmetric wedge, one the other's image):
/// the follower takes the leader's positions, at the same arc length from the start, or from the
/// end when `reversed`.
struct LinkedLines {
  int leader = 0, follower = 0;
  bool reversed = false;
};

/// Samples every polyline: its ends, then the wanted points in order of distance, each kept when
/// it is at least `min_gap` (arc length) from the ends and from every point kept before it, and
/// any gap longer than `max_gap` split into pieces near `edge_length`. Without wanted points a
/// polyline is split into max(1, round(length / edge_length)) equal pieces (at least 3 if closed).
/// `uv` (#V × 2) gives each sample's place in the flattening.
FeatureSamples sample_polylines(const Mesh& mesh, const Eigen::MatrixX2d& uv, const std::vector<FeaturePolyline>& lines,
                                const std::vector<WantedSample>& wanted, const std::vector<LinkedLines>& links,
                                double edge_length, double min_gap, double max_gap);

}  // namespace tessella::internal
