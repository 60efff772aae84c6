#pragma once
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella::internal {

/// Closest-point queries on a fixed reference surface (the input), built once: a CGAL AABB tree
/// over its triangles and one over its boundary edges (or the curve edges given: the boundary and
/// the creases, optimize/internal/feature_curves.h). Queries are thread-safe. A hint (a face
/// near the answer, e.g. the previous answer for a point that moved a little) starts
/// the search with a small sphere; the answer does not depend on the hint except between
/// equidistant primitives, so callers that keep hints per query stay deterministic.
class SurfaceOracle {
 public:
  /// `curve_edges` (optional): the edges the boundary queries answer for; default the boundary's.
  SurfaceOracle(const Mesh& reference, const Topology& topology, const std::vector<int>* curve_edges = nullptr);
  ~SurfaceOracle();

  struct SurfacePoint {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;  ///< unit, interpolated from area-weighted vertex normals
    int face = -1;           ///< reference face the point lies on
  };
  SurfacePoint closest_point(const Eigen::Vector3d& query) const;
  /// `hint_point` (optional) must lie on `hint_face`; without it the face's centroid is used.
  SurfacePoint closest_point(const Eigen::Vector3d& query, int hint_face, const Eigen::Vector3d* hint_point = nullptr) const;

  struct BoundaryPoint {
    Eigen::Vector3d point;      ///< closest point on the closest boundary (or curve) edge
    Eigen::Vector3d direction;  ///< that edge's unit direction
    /// The reference vertex the point is (an end of that edge, to rounding), or −1 inside it.
    int vertex = -1;
  };
  bool has_boundary() const;
  BoundaryPoint closest_boundary_point(const Eigen::Vector3d& query) const;
  /// Distance from `query` to the reference's boundary curve (0 when it has none).
  double boundary_distance(const Eigen::Vector3d& query) const;

  /// Distances from each point to the reference surface, in parallel; `hint_faces` (optional, one
  /// per point) as for closest_point.
  std::vector<double> distances(const Eigen::MatrixX3d& points, const std::vector<int>* hint_faces = nullptr) const;

 private:
  struct Trees;
  std::unique_ptr<Trees> trees_;
};

}  // namespace tessella::internal
