#include "optimize/triangle_distance.h"

#include <Eigen/Dense>

#include "optimize/internal/planar_triangle.h"

namespace tessella {

TriangleFit triangle_distance(const Eigen::Matrix3d& p, const Eigen::Matrix3d& q, bool allow_mirror) {
  const internal::PlanarTriangle pp = internal::make_planar(p);
  const internal::PlanarTriangle qq = internal::make_planar(q);
  const internal::PlanarMatch match = internal::match_planar(pp.q, qq.q, allow_mirror);

  TriangleFit fit;
  fit.squared_distance = match.squared_distance;
  fit.correspondence = internal::kCorrespondences[match.correspondence];
  fit.is_turned_over = match.flipped;
  Eigen::Matrix3d in_plane = Eigen::Matrix3d::Identity();
  in_plane.topLeftCorner<2, 2>() << match.cos_theta, -match.sin_theta, match.sin_theta, match.cos_theta;
  const Eigen::Vector3d flip_diagonal = match.flipped ? Eigen::Vector3d(1, -1, -1) : Eigen::Vector3d(1, 1, 1);
  // p's plane frame → mirror in-plane when turned over → rotate in-plane → q's plane frame.
  fit.rotation = qq.frame * in_plane * flip_diagonal.asDiagonal() * pp.frame.transpose();
  fit.translation = qq.centroid - fit.rotation * pp.centroid;
  return fit;
}

}  // namespace tessella
