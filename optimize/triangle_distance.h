#pragma once
#include <array>

#include <Eigen/Core>

namespace tessella {

/// The best rigid placement of triangle p onto triangle q (both as corner rows, 3 × 3).
/// Corner correspondence[l] of p lands on corner l of q:  R · p.row(correspondence[l]) + T ≈ q.row(l).
struct TriangleFit {
  double squared_distance = 0.0;          ///< Σ_l |R p_corr(l) + T − q_l|², model units²
  std::array<int, 3> correspondence{0, 1, 2};
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< proper rotation, det = +1
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  bool is_turned_over = false;            ///< p's front face (its right-hand normal) ends up facing away from q's
};

/// Rigid distance between two triangles, seed eq. 3.1 (docs/design.md §3.1): the least sum of squared
/// corner distances over proper rotations, translations and corner correspondences — all 6 when
/// `allow_mirror` (a panel may be turned over), only the 3 cyclic ones keeping the front face on
/// q's side otherwise. Both triangles are planar, so this uses the 2D closed form (atan2 per
/// correspondence and side). Symmetric in p and q; invariant under rigid motions of either.
/// Precondition: both non-degenerate. (The tests check it against internal::triangle_distance_kabsch.)
TriangleFit triangle_distance(const Eigen::Matrix3d& p, const Eigen::Matrix3d& q, bool allow_mirror = true);

}  // namespace tessella
