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

/// Polylines of `curves` between corners (ends are corners, or a closed loop without one starts at
/// its lowest vertex), each sampled into max(1, round(length / edge_length)) pieces of equal arc
/// length (at least 3 for a closed loop). `uv` (#V × 2) is the flattening. Deterministic.
FeatureSamples sample_feature_curves(const Mesh& mesh, const Topology& topology, const FeatureCurves& curves,
                                     const Eigen::MatrixX2d& uv, double edge_length);

}  // namespace tessella::internal
