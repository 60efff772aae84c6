#include "fabricate/decompose_joint.h"

#include <cmath>

#include <Eigen/Geometry>

namespace tessella {
namespace {

// Any unit vector orthogonal to n: only reached for degenerate input, keeps the frame orthonormal.
Eigen::Vector3d any_orthogonal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).normalized();
}

}  // namespace

JointDecomposition decompose_joint(const JointEnds& ends) {
  JointDecomposition result;
  Eigen::Vector3d n = ends.normal_a + ends.normal_b;
  result.normal = n.norm() > 1e-12 ? n.normalized() : ends.normal_a.normalized();

  Eigen::Vector3d along = (ends.a_v - ends.a_u).normalized() + (ends.b_v - ends.b_u).normalized();
  along -= along.dot(result.normal) * result.normal;
  result.along = along.norm() > 1e-12 ? along.normalized() : any_orthogonal(result.normal);

  result.across = result.normal.cross(result.along);
  if (result.across.dot(ends.centroid_b - ends.centroid_a) < 0) result.across = -result.across;

  result.separation = {ends.b_u - ends.a_u, ends.b_v - ends.a_v};
  for (int end = 0; end < 2; ++end) {
    result.gap[end] = result.separation[end].dot(result.across);
    result.slip[end] = result.separation[end].dot(result.along);
    result.step[end] = result.separation[end].dot(result.normal);
  }
  return result;
}

}  // namespace tessella
