#pragma once
#include <array>

#include <Eigen/Core>

namespace tessella {

/// The two placed panels A and B on one interior edge (u, v): their corners standing for u and v,
/// their outward unit normals and their centroids. Model units.
struct JointEnds {
  Eigen::Vector3d a_u, a_v, b_u, b_v;
  Eigen::Vector3d normal_a, normal_b;
  Eigen::Vector3d centroid_a, centroid_b;
};

/// The joint frame and the split of each end's separation d = B_x − A_x (docs/design.md §2, §8.4).
struct JointDecomposition {
  Eigen::Vector3d across;  ///< in the tangent plane, ⟂ the joint, pointing from A's side to B's
  Eigen::Vector3d along;   ///< the joint direction, u → v
  Eigen::Vector3d normal;  ///< the tangent plane's normal
  std::array<Eigen::Vector3d, 2> separation;  ///< d at u and at v
  std::array<double, 2> gap{}, slip{}, step{};  ///< d = gap·across + slip·along + step·normal
};

/// Tangent plane normal n = normalised n_A + n_B; joint direction = the mean of the two panels'
/// unit edge directions u → v, made orthogonal to n; across = n × along, turned to point from A's
/// centroid towards B's. The three form an orthonormal frame, so gap, slip and step reproduce d
/// exactly (to rounding). gap > 0 when B's edge lies beyond A's (the joint opens), < 0 when the
/// panels overlap. Precondition: non-degenerate panels not folded flat onto each other.
JointDecomposition decompose_joint(const JointEnds& ends);

}  // namespace tessella
