#include "optimize/internal/loop_geometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "optimize/place_panels.h"

namespace tessella::internal {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Faces per task of the parallel closest-point and rotation loop: each face's work is a
// closest-point query, far more than TBB's scheduling per task.
constexpr int kFacesPerTask = 512;
// A panel whose normal is this close to the input normal (sine of the angle) is not rotated: the
// axis of the rotation is undefined there, and the rotation would be nil anyway.
constexpr double kMinRotationSine = 1e-12;
// A degenerate target triangle's cotangent weight divides by this instead of 0.
constexpr double kMinDoubleArea = 1e-300;

// Rotation by `angle` about unit `axis` (Rodrigues).
Eigen::Matrix3d axis_angle(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

}  // namespace

UnitFrame unit_frame(const Mesh& input, const RationalizeOptions& options) {
  UnitFrame frame;
  frame.diagonal = bounding_box_diagonal(input);
  frame.center = 0.5 * (input.V.colwise().maxCoeff() + input.V.colwise().minCoeff()).transpose();
  frame.reference.F = input.F;
  frame.reference.V = (input.V.rowwise() - frame.center.transpose()) / frame.diagonal;
  frame.epsilon = options.tolerance.absolute(frame.diagonal) / frame.diagonal;
  frame.surface_tolerance =
      options.surface_tolerance.value > 0 ? options.surface_tolerance.absolute(frame.diagonal) / frame.diagonal : 0.0;
  return frame;
}

Mesh in_frame(const UnitFrame& frame, const Mesh& mesh) {
  return Mesh{.V = (mesh.V.rowwise() - frame.center.transpose()) / frame.diagonal, .F = mesh.F};
}

HeldSurface::HeldSurface(const Mesh& reference, const Topology& topology, const Design& design, double crease_angle_deg,
                         double half_width, double fold_depth)
    : held_to_design(design.mesh != nullptr),
      surface_curves(held_to_design ? feature_curves(*design.mesh, *design.topology, {.crease_angle_deg = crease_angle_deg})
                                    : feature_curves(reference, topology, {.crease_angle_deg = crease_angle_deg})),
      oracle(std::make_unique<SurfaceOracle>(held_to_design ? *design.mesh : reference,
                                             held_to_design ? *design.topology : topology, &surface_curves.edges)),
      curves(held_to_design ? feature_curves_on(reference, topology, {.crease_angle_deg = crease_angle_deg}, *oracle)
                            : surface_curves),
      band(std::make_unique<SurfaceBand>(reference, curves, *oracle,
                                         SurfaceBandOptions{.half_width = half_width, .fold_depth = fold_depth},
                                         held_to_design)),
      boundary_vertices(band->boundary_vertices()) {}

GlobalStep::GlobalStep(const Mesh& reference, const HeldSurface& surface, const Options& options)
    : surface_(surface), options_(options), system_(reference.F, static_cast<int>(reference.V.rows())) {
  // Closest-point hints: each face's last answer; at first the face itself and its centroid (on a
  // design other than the reference, the centroid's closest point found without a hint).
  foot_face_.resize(reference.F.rows());
  std::iota(foot_face_.begin(), foot_face_.end(), 0);
  foot_point_.resize(reference.F.rows(), 3);
  for (int f = 0; f < reference.F.rows(); ++f) foot_point_.row(f) = face_corners(reference, f).colwise().mean();
  if (!surface.held_to_design) return;
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(reference.F.rows()), kFacesPerTask),
                    [&](const tbb::blocked_range<int>& r) {
                      for (int f = r.begin(); f < r.end(); ++f) {
                        const SurfaceOracle::SurfacePoint foot = surface.oracle->closest_point(foot_point_.row(f).transpose());
                        foot_face_[f] = foot.face;
                        foot_point_.row(f) = foot.point.transpose();
                      }
                    });
}

double GlobalStep::take(Mesh& current, const Panelization& panels, double alpha, double beta, double distance_sum,
                        const std::vector<double>* face_weight, IterationTimings& timings) {
  const int face_count = static_cast<int>(current.F.rows());
  const SurfaceOracle& oracle = *surface_.oracle;
  auto t = Clock::now();
  Eigen::MatrixX3d normals(face_count, 3);
  Eigen::MatrixX3d& feet = foot_point_;  // last iteration's feet: each query's hint
  Eigen::MatrixXd targets = panels.panel_corners;
  tbb::parallel_for(tbb::blocked_range<int>(0, face_count, kFacesPerTask), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f < r.end(); ++f) {
      const Eigen::Matrix3d corners = face_corners(current, f);
      const Eigen::Vector3d centroid = corners.colwise().mean().transpose();
      const Eigen::Vector3d m =
          (corners.row(1) - corners.row(0)).cross(corners.row(2) - corners.row(0)).normalized().transpose();
      const Eigen::Vector3d hint = feet.row(f).transpose();
      const SurfaceOracle::SurfacePoint foot = oracle.closest_point(centroid, foot_face_[f], &hint);
      foot_face_[f] = foot.face;
      normals.row(f) = foot.normal.transpose();
      feet.row(f) = foot.point.transpose();
      if (options_.fairness > 0) {
        const Eigen::Vector3d axis = m.cross(foot.normal);
        const double s = axis.norm();
        if (s > kMinRotationSine) {
          const double angle = std::atan2(s, m.dot(foot.normal)) * options_.fairness;
          const Eigen::Matrix3d R = axis_angle(axis / s, angle);
          Eigen::Vector3d c = Eigen::Vector3d::Zero();
          for (int k = 0; k < 3; ++k) c += targets.block<1, 3>(f, 3 * k).transpose() / 3.0;
          for (int k = 0; k < 3; ++k)
            targets.block<1, 3>(f, 3 * k) = (c + R * (targets.block<1, 3>(f, 3 * k).transpose() - c)).transpose();
        }
      }
    }
  });
  Eigen::MatrixX3d boundary_points, boundary_directions;
  std::vector<double> boundary_weights;
  std::vector<PoissonSystem::Terms::Hold> holds;
  surface_.band->terms(oracle.has_boundary() ? beta : 0.0, holds, boundary_points, boundary_directions,
                       boundary_weights);
  timings.closest_points += seconds_since(t);

  const Eigen::MatrixX3d weights = edge_weights(panels, face_weight);
  // E at the iterate: gradient term from the unrotated placement equals Σ D for uniform weights.
  double energy = 0.0;
  for (int f = 0; f < face_count; ++f) {
    const Eigen::Vector3d c = face_corners(current, f).colwise().mean().transpose();
    const double off = normals.row(f).dot(c - feet.row(f).transpose());
    energy += alpha * off * off;
  }
  energy += distance_sum;

  PoissonSystem::Terms terms;
  terms.targets = &targets;
  terms.edge_weights = weights.rows() > 0 ? &weights : nullptr;  // none: uniform ⅓
  terms.edge_weights_vary = face_weight != nullptr;
  terms.face_normals = &normals;
  terms.face_feet = &feet;
  terms.alpha = alpha;
  terms.boundary_vertices = &surface_.boundary_vertices;
  terms.boundary_points = &boundary_points;
  terms.boundary_directions = &boundary_directions;
  terms.beta = oracle.has_boundary() ? beta : 0.0;
  terms.boundary_weights = oracle.has_boundary() ? &boundary_weights : nullptr;
  terms.holds = &holds;
  terms.anchor = &current.V;
  current.V = system_.solve(terms);
  timings.assembly = system_.assembly_seconds();
  timings.factorisation = system_.factor_seconds();
  timings.solve = system_.solve_seconds();
  return energy;
}

// The gradient term's weight of each face's edges: uniform (⅓, none returned) or cotangent, and
// while a stalled attempt is polished, times the face's Lawson weight.
Eigen::MatrixX3d GlobalStep::edge_weights(const Panelization& panels, const std::vector<double>* face_weight) const {
  const int face_count = static_cast<int>(panels.panel_corners.rows());
  Eigen::MatrixX3d weights = base_edge_weights(panels);
  if (face_weight == nullptr) return weights;
  if (weights.rows() == 0) weights.setConstant(face_count, 3, 1.0 / 3.0);
  for (int f = 0; f < face_count; ++f) weights.row(f) *= (*face_weight)[f];
  return weights;
}

Eigen::MatrixX3d GlobalStep::base_edge_weights(const Panelization& panels) const {
  const int face_count = static_cast<int>(panels.panel_corners.rows());
  if (options_.gradient_weights == GradientWeights::uniform) return {};  // the solve's default, ⅓
  Eigen::MatrixX3d weights(face_count, 3);
  for (int f = 0; f < face_count; ++f) {
    const Eigen::Matrix3d c = panel_corner_rows(panels, f);
    for (int k = 0; k < 3; ++k) {
      // Edge k → k+1 faces the corner k+2.
      const Eigen::Vector3d u = (c.row(k) - c.row((k + 2) % 3)).transpose();
      const Eigen::Vector3d v = (c.row((k + 1) % 3) - c.row((k + 2) % 3)).transpose();
      weights(f, k) = 0.5 * u.dot(v) / std::max(u.cross(v).norm(), kMinDoubleArea);
    }
  }
  return weights;
}

void measure_result(RationalizeResult& result, const UnitFrame& frame, const HeldSurface& surface,
                    const std::vector<int>& foot_faces, const Topology& topology) {
  Panelization& p = result.panels;
  const SurfaceOracle& oracle = *surface.oracle;
  const double diagonal = frame.diagonal;
  const JointDeviations joints = joint_deviations(p, topology);
  const CornerDeviations corners = corner_deviations(p);
  std::vector<int> vertex_hint(p.surface.V.rows(), 0), corner_hint(3 * p.panel_corners.rows());
  for (int f = 0; f < p.surface.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) vertex_hint[p.surface.F(f, k)] = foot_faces[f], corner_hint[3 * f + k] = foot_faces[f];
  std::vector<double> vertex_dev = oracle.distances(p.surface.V, &vertex_hint);
  std::vector<char> is_used(vertex_dev.size(), 0);
  for (int f = 0; f < p.surface.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) is_used[p.surface.F(f, k)] = 1;
  for (size_t v = 0; v < vertex_dev.size(); ++v)
    if (!is_used[v]) vertex_dev[v] = 0.0;  // isolated vertices are no part of the surface
  Eigen::MatrixX3d corner_points(3 * p.panel_corners.rows(), 3);
  for (int f = 0; f < p.panel_corners.rows(); ++f)
    for (int k = 0; k < 3; ++k) corner_points.row(3 * f + k) = p.panel_corners.block<1, 3>(f, 3 * k);
  const std::vector<double> corner_dev = oracle.distances(corner_points, &corner_hint);
  double max = 0.0, sum = 0.0;
  for (double d : vertex_dev) max = std::max(max, d), sum += d;
  for (double d : corner_dev) max = std::max(max, d);
  double boundary_max = 0.0;
  for (int v : surface.boundary_vertices)
    boundary_max = std::max(boundary_max, oracle.boundary_distance(p.surface.V.row(v).transpose()));
  result.boundary_dev_max = boundary_max * diagonal;
  result.vertex_surface_dev.resize(vertex_dev.size());
  for (size_t v = 0; v < vertex_dev.size(); ++v) result.vertex_surface_dev[v] = vertex_dev[v] * diagonal;
  result.surface_dev_max = max * diagonal;
  const long used = std::count(is_used.begin(), is_used.end(), 1);
  result.surface_dev_mean = used == 0 ? 0.0 : sum / used * diagonal;
  result.max_joint_dev = joints.max * diagonal;
  result.mean_joint_dev = joints.mean * diagonal;
  result.corner_dev = {corners.max * diagonal, corners.mean * diagonal, corners.rms * diagonal};
  result.tolerance_absolute = frame.epsilon * diagonal;
  result.diagonal = diagonal;
  result.surface_tolerance_absolute = frame.surface_tolerance * diagonal;
  result.met_joint_tolerance = joints.max <= frame.epsilon;
  result.folded_faces = surface.band->enabled() ? surface.band->folded_faces(p.surface.V) : 0;
  result.met_surface_tolerance = frame.surface_tolerance <= 0 ||
                                 (std::max(max, boundary_max) <= frame.surface_tolerance && result.folded_faces == 0);
  result.met_tolerance = result.met_joint_tolerance && result.met_surface_tolerance;
  // Back to model units: surface and panels scaled and moved; canonicals scaled.
  p.surface.V = (p.surface.V * diagonal).rowwise() + frame.center.transpose();
  for (int f = 0; f < p.panel_corners.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      p.panel_corners.block<1, 3>(f, 3 * k) = p.panel_corners.block<1, 3>(f, 3 * k) * diagonal + frame.center.transpose();
  for (auto& type : p.types) type = {type.x1 * diagonal, type.x2 * diagonal, type.y2 * diagonal};
}

}  // namespace tessella::internal
