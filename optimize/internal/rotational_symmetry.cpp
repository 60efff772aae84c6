#include "optimize/internal/rotational_symmetry.h"

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "optimize/internal/surface_oracle.h"

namespace tessella::internal {
namespace {

Eigen::Vector3d area_centroid(const Mesh& mesh, Eigen::Matrix3d& covariance) {
  double area = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<std::pair<Eigen::Vector3d, double>> centroids;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Matrix3d c = face_corners(mesh, f);
    const double a = 0.5 * (c.row(1) - c.row(0)).cross(c.row(2) - c.row(0)).norm();
    const Eigen::Vector3d m = c.colwise().mean().transpose();
    centroids.push_back({m, a});
    sum += a * m, area += a;
  }
  const Eigen::Vector3d centre = area > 0.0 ? Eigen::Vector3d(sum / area) : Eigen::Vector3d::Zero();
  covariance.setZero();
  for (const auto& [m, a] : centroids) covariance += a * (m - centre) * (m - centre).transpose();
  return centre;
}

// The largest distance of the moved vertices (an orthogonal map about `centre`) to the design,
// stopping early once past `limit`.
double turn_deviation(const Mesh& mesh, const Topology& topology, const SurfaceOracle& oracle, const Eigen::Vector3d& centre,
                      const Eigen::Matrix3d& turn, double limit) {
  double worst = 0.0;
  for (int v = 0; v < mesh.V.rows(); ++v) {
    const Eigen::Vector3d p = centre + turn * (mesh.V.row(v).transpose() - centre);
    double d = (oracle.closest_point(p).point - p).norm();
    if (topology.is_boundary_vertex(v)) d = std::max(d, oracle.boundary_distance(p));
    worst = std::max(worst, d);
    if (worst > limit) break;
  }
  return worst;
}

}  // namespace

bool is_mirror_plane(const Mesh& mesh, const Topology& topology, const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                     double tolerance) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
  const SurfaceOracle oracle(mesh, topology);
  return turn_deviation(mesh, topology, oracle, centre, reflection, tolerance) <= tolerance;
}

Eigen::Matrix3d turn_about(const Eigen::Vector3d& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

RotationalSymmetry find_rotational_symmetry(const Mesh& mesh, const Topology& topology, double tolerance, int max_order) {
  RotationalSymmetry best;
  if (mesh.F.rows() == 0 || !topology.boundary_loops.size()) return best;
  Eigen::Matrix3d covariance;
  best.centre = area_centroid(mesh, covariance);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(covariance);
  const SurfaceOracle oracle(mesh, topology);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = principal.eigenvectors().col(k).normalized();
    for (int n = max_order; n > best.order; --n) {
      const double deviation = turn_deviation(mesh, topology, oracle, best.centre, turn_about(axis, 2.0 * M_PI / n), tolerance);
      if (deviation > tolerance) continue;
      best.order = n, best.axis = axis, best.deviation = deviation;
      break;
    }
  }
  return best;
}

}  // namespace tessella::internal
