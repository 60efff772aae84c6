#include "optimize/internal/design_symmetry.h"

#include <array>
#include <cmath>
#include <optional>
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

// The largest distance to the design of the vertices moved on by `shift` that stay within the
// design's extent (v·direction ≤ end − |shift|), boundary vertices off the first end also to its
// boundary; stops early once past `limit`.
double bay_deviation(const Mesh& mesh, const Topology& topology, const SurfaceOracle& oracle, const Eigen::Vector3d& direction,
                     double start, double end, double length, double tolerance, double limit) {
  double worst = 0.0;
  for (int v = 0; v < mesh.V.rows(); ++v) {
    const double along = mesh.V.row(v).dot(direction);
    if (along > end - length + tolerance) continue;  // moved past the last bay
    const Eigen::Vector3d p = mesh.V.row(v).transpose() + length * direction;
    double d = (oracle.closest_point(p).point - p).norm();
    // The first end's boundary moves onto the cut between two bays, inside the design.
    if (topology.is_boundary_vertex(v) && along > start + tolerance) d = std::max(d, oracle.boundary_distance(p));
    worst = std::max(worst, d);
    if (worst > limit) break;
  }
  return worst;
}

// The bay the translation `shift` makes of the design, when it moves the design onto itself
// within `tolerance`.
std::optional<BaySymmetry> bay_of(const Mesh& mesh, const Topology& topology, const SurfaceOracle& oracle,
                                  const Eigen::Vector3d& shift, double tolerance) {
  const double length = shift.norm();
  if (!(length > 0.0)) return std::nullopt;
  const Eigen::Vector3d direction = shift / length;
  const Eigen::VectorXd along = mesh.V * direction;
  const double start = along.minCoeff(), end = along.maxCoeff();
  const int bays = static_cast<int>(std::lround((end - start) / length));
  if (bays < 2 || std::abs(bays * length - (end - start)) > tolerance) return std::nullopt;
  const double deviation = bay_deviation(mesh, topology, oracle, direction, start, end, length, tolerance, tolerance);
  if (deviation > tolerance) return std::nullopt;
  return BaySymmetry{.bays = bays, .direction = direction, .start = start, .length = length, .deviation = deviation};
}

// The vertex nearest `p` (the lowest index among equals).
int nearest_vertex(const Mesh& mesh, const Eigen::Vector3d& p) {
  int nearest = 0;
  for (int v = 1; v < mesh.V.rows(); ++v)
    if ((mesh.V.row(v).transpose() - p).squaredNorm() < (mesh.V.row(nearest).transpose() - p).squaredNorm()) nearest = v;
  return nearest;
}

}  // namespace

BaySymmetry find_bay_symmetry(const Mesh& mesh, const Topology& topology, double tolerance, int max_bays,
                              double min_length) {
  BaySymmetry best;
  if (mesh.F.rows() == 0 || !topology.boundary_loops.size()) return best;
  Eigen::Matrix3d covariance;
  area_centroid(mesh, covariance);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(covariance);
  const SurfaceOracle oracle(mesh, topology);
  for (int k = 2; k >= 0; --k) {  // the longest axis first
    const Eigen::Vector3d axis = principal.eigenvectors().col(k).normalized();
    const Eigen::VectorXd along = mesh.V * axis;
    Eigen::Index first = 0;
    const double start = along.minCoeff(&first), extent = along.maxCoeff() - start;
    for (int n = max_bays; n > std::max(1, best.bays); --n) {
      const double length = extent / n;
      if (length < min_length) continue;
      // The bays need not run along a principal axis exactly (a vault sloping across tilts the
      // axes): a design arrayed bay by bay has the first end's vertex again one bay on, which
      // gives the translation exactly; the axis is the fallback.
      const Eigen::Vector3d guess = length * axis;
      const Eigen::Vector3d from = mesh.V.row(first).transpose();
      const Eigen::Vector3d snapped = mesh.V.row(nearest_vertex(mesh, from + guess)).transpose() - from;
      std::optional<BaySymmetry> found;
      if ((snapped - guess).norm() < 0.25 * length) found = bay_of(mesh, topology, oracle, snapped, tolerance);
      if (!found) found = bay_of(mesh, topology, oracle, guess, tolerance);
      if (!found || found->bays != n) continue;
      best = *found;
      break;
    }
  }
  return best;
}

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
