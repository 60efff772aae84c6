#pragma once
// The tests' reference for triangle_distance(): the same distance by another construction.
#include <Eigen/Core>

#include "optimize/triangle_distance.h"

namespace tessella::internal {

/// triangle_distance by the 3D Kabsch/Arun construction (centroids, SVD of the 3 × 3 covariance,
/// det fixed to +1) over the 6 correspondences. With allow_mirror = false it keeps the 3 cyclic
/// correspondences and the rotations that keep the normals on the same side.
TriangleFit triangle_distance_kabsch(const Eigen::Matrix3d& p, const Eigen::Matrix3d& q,
                                     bool allow_mirror = true);

}  // namespace tessella::internal
