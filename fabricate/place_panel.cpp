#include "fabricate/place_panel.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace tessella {
namespace {

struct RigidFit {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  double squared_residual;
};

// Kabsch/Arun: the proper rotation and translation minimising Σ |R p_k + T − q_k|².
RigidFit kabsch(const Eigen::Matrix3d& p, const Eigen::Matrix3d& q) {
  const Eigen::RowVector3d p_mean = p.colwise().mean(), q_mean = q.colwise().mean();
  const Eigen::Matrix3d P = p.rowwise() - p_mean, Q = q.rowwise() - q_mean;
  const Eigen::Matrix3d H = P.transpose() * Q;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  // Planar points leave one singular value at zero; the sign fix keeps the rotation proper.
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1.0;
  RigidFit fit;
  fit.rotation = svd.matrixV() * D * svd.matrixU().transpose();
  fit.translation = q_mean.transpose() - fit.rotation * p_mean.transpose();
  fit.squared_residual = 0.0;
  for (int k = 0; k < 3; ++k)
    fit.squared_residual +=
        (fit.rotation * p.row(k).transpose() + fit.translation - q.row(k).transpose()).squaredNorm();
  return fit;
}

}  // namespace

PanelPlacement place_panel(const Eigen::Matrix3d& corners, const CanonicalTriangle& type, bool is_back) {
  static constexpr std::array<std::array<int, 3>, 3> kFront{{{0, 1, 2}, {1, 2, 0}, {2, 0, 1}}};
  static constexpr std::array<std::array<int, 3>, 3> kBack{{{0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
  const Eigen::Matrix3d drawing = canonical_corners(type);

  PanelPlacement placement;
  double best = std::numeric_limits<double>::infinity();
  for (const std::array<int, 3>& map : is_back ? kBack : kFront) {
    Eigen::Matrix3d source;
    for (int k = 0; k < 3; ++k) source.row(k) = drawing.row(map[k]);
    const RigidFit fit = kabsch(source, corners);
    if (fit.squared_residual < best) {
      best = fit.squared_residual;
      placement.drawing_corner = map;
      placement.rotation = fit.rotation;
      placement.translation = fit.translation;
    }
  }
  placement.fit_rms = std::sqrt(best / 3.0);

  Eigen::Quaterniond q(placement.rotation);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  placement.quaternion_wxyz = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  placement.centroid = corners.colwise().mean().transpose();
  const Eigen::Vector3d e1 = (corners.row(1) - corners.row(0)).transpose();
  const Eigen::Vector3d e2 = (corners.row(2) - corners.row(0)).transpose();
  placement.normal = e1.cross(e2).normalized();
  return placement;
}

}  // namespace tessella
