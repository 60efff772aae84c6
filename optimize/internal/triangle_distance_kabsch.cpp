#include "optimize/internal/triangle_distance_kabsch.h"

#include <Eigen/Dense>
#include <limits>

#include "optimize/internal/planar_triangle.h"

namespace tessella::internal {

TriangleFit triangle_distance_kabsch(const Eigen::Matrix3d& p, const Eigen::Matrix3d& q, bool allow_mirror) {
  const Eigen::Vector3d p_centroid = p.colwise().mean().transpose();
  const Eigen::Vector3d q_centroid = q.colwise().mean().transpose();
  const Eigen::Vector3d p_normal = (p.row(1) - p.row(0)).cross(p.row(2) - p.row(0)).transpose();
  const Eigen::Vector3d q_normal = (q.row(1) - q.row(0)).cross(q.row(2) - q.row(0)).transpose();
  TriangleFit best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  const int correspondences = allow_mirror ? 6 : 3;
  for (int k = 0; k < correspondences; ++k) {
    const auto& sigma = kCorrespondences[k];
    Eigen::Matrix3d P, Q;  // columns: centred corners in correspondence
    for (int l = 0; l < 3; ++l) {
      P.col(l) = p.row(sigma[l]).transpose() - p_centroid;
      Q.col(l) = q.row(l).transpose() - q_centroid;
    }
    // Kabsch/Arun: maximise tr(Rᵀ Q Pᵀ) over SO(3).
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Q * P.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d d(1, 1, 1);
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2) = -1;
    Eigen::Matrix3d R = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
    // The planar covariance has rank 2, so the third axis is free; without mirroring the normals
    // must keep their side, which for the cyclic correspondences the optimum also does unless
    // the triangle is nearly degenerate.
    if (!allow_mirror && (R * p_normal).dot(q_normal) < 0) continue;
    const double distance = (R * P - Q).squaredNorm();
    if (distance < best.squared_distance) {
      best.squared_distance = distance;
      best.correspondence = sigma;
      best.rotation = R;
      best.translation = q_centroid - R * p_centroid;
      best.is_turned_over = (R * p_normal).dot(q_normal) < 0;
    }
  }
  return best;
}

}  // namespace tessella::internal
