#pragma once
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella::internal {

/// Closest-point queries on a fixed reference surface (the input), built once: a CGAL AABB tree
/// over its triangles and one over its boundary edges. Queries are thread-safe.
class SurfaceOracle {
 public:
  SurfaceOracle(const Mesh& reference, const Topology& topology);
  ~SurfaceOracle();

  struct SurfacePoint {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;  ///< unit, interpolated from area-weighted vertex normals
  };
  SurfacePoint closest_point(const Eigen::Vector3d& query) const;

  struct BoundaryPoint {
    Eigen::Vector3d point;      ///< closest point on the closest boundary edge
    Eigen::Vector3d direction;  ///< that edge's unit direction
  };
  bool has_boundary() const;
  BoundaryPoint closest_boundary_point(const Eigen::Vector3d& query) const;

  /// Distances from each point to the reference surface, in parallel.
  std::vector<double> distances(const Eigen::MatrixX3d& points) const;

 private:
  struct Trees;
  std::unique_ptr<Trees> trees_;
};

}  // namespace tessella::internal
