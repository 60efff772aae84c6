#include "optimize/internal/surface_band.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>


namespace tessella::internal {

SurfaceBand::SurfaceBand(const Mesh& reference, const FeatureCurves& curves, const SurfaceOracle& oracle,
                         const SurfaceBandOptions& options, bool oracle_on_other_surface)
    : reference_(reference), oracle_(oracle), options_(options) {
  const int n = static_cast<int>(reference.V.rows());
  boundary_vertices_ = curves.vertices;
  if (enabled()) corners_ = curves.corners;
  foot_face_.assign(n, 0);
  is_used_.assign(n, 0);
  for (int f = static_cast<int>(reference.F.rows()) - 1; f >= 0; --f)
    for (int k = 0; k < 3; ++k) foot_face_[reference.F(f, k)] = f, is_used_[reference.F(f, k)] = 1;  // the lowest face
  foot_point_ = reference.V;
  if (oracle_on_other_surface)
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& r) {
      for (int v = r.begin(); v < r.end(); ++v) {
        const SurfaceOracle::SurfacePoint foot = oracle.closest_point(reference.V.row(v).transpose());
        foot_face_[v] = foot.face;
        foot_point_.row(v) = foot.point.transpose();
      }
    });
  foot_normal_ = Eigen::MatrixX3d::Zero(n, 3);
  if (enabled()) {
    input_area_normal_.resize(reference.F.rows(), 3);
    for (int f = 0; f < reference.F.rows(); ++f) {
      const Eigen::Vector3d p0 = reference.V.row(reference.F(f, 0)), p1 = reference.V.row(reference.F(f, 1)),
                            p2 = reference.V.row(reference.F(f, 2));
      input_area_normal_.row(f) = (p1 - p0).cross(p2 - p0).transpose();
    }
    // Faces no taller than ten fold depths (slivers, and panels not much larger than ε) turn over
    // at moves within the tolerance: they do not trigger the limit.
    is_small_.resize(reference.F.rows());
    for (int f = 0; f < reference.F.rows(); ++f) {
      const double longest = std::max({(reference.V.row(reference.F(f, 1)) - reference.V.row(reference.F(f, 0))).norm(),
                                       (reference.V.row(reference.F(f, 2)) - reference.V.row(reference.F(f, 1))).norm(),
                                       (reference.V.row(reference.F(f, 0)) - reference.V.row(reference.F(f, 2))).norm()});
      is_small_[f] = longest <= 0 || input_area_normal_.row(f).norm() / longest <= 10.0 * options.fold_depth;
    }
  }
  offset_.assign(n, 0.0);
  distance_.assign(n, 0.0);
  const int b = static_cast<int>(boundary_vertices_.size());
  boundary_point_ = Eigen::MatrixX3d::Zero(b, 3);
  boundary_direction_ = Eigen::MatrixX3d::Zero(b, 3);
  boundary_offset_ = Eigen::MatrixX3d::Zero(b, 3);
}

void SurfaceBand::measure_vertex(const Eigen::MatrixX3d& V, int v) {
  const Eigen::Vector3d p = V.row(v).transpose();
  const Eigen::Vector3d hint = foot_point_.row(v).transpose();
  const SurfaceOracle::SurfacePoint foot = oracle_.closest_point(p, foot_face_[v], &hint);
  foot_face_[v] = foot.face;
  foot_point_.row(v) = foot.point.transpose();
  // Held along the direction to the closest point, not the interpolated normal: at a crease or
  // past the input's edge the two differ, and only the distance is bounded.
  const Eigen::Vector3d away = p - foot.point;
  const double distance = away.norm();
  foot_normal_.row(v) = (distance > 0 ? Eigen::Vector3d(away / distance) : foot.normal).transpose();
  offset_[v] = distance;
  distance_[v] = distance;
}

void SurfaceBand::measure_boundary_vertex(const Eigen::MatrixX3d& V, int i) {
  const int v = boundary_vertices_[i];
  const Eigen::Vector3d p = V.row(v).transpose();
  const SurfaceOracle::BoundaryPoint hit = oracle_.closest_boundary_point(p);
  boundary_point_.row(i) = hit.point.transpose();
  boundary_direction_.row(i) = hit.direction.transpose();
  const Eigen::Vector3d across = (p - hit.point) - hit.direction * hit.direction.dot(p - hit.point);
  boundary_offset_.row(i) = across.transpose();
  if (enabled()) distance_[v] = std::max(distance_[v], across.norm());
}

void SurfaceBand::measure(const Eigen::MatrixX3d& V) {
  if (V.rows() == measured_.rows() && V == measured_) return;  // project() measured these positions
  const int n = static_cast<int>(V.rows());
  // Without a band only the boundary's closest points are needed (for β's term).
  if (enabled())
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& r) {
      for (int v = r.begin(); v < r.end(); ++v)
        if (is_used_[v]) measure_vertex(V, v);  // an isolated vertex is no part of the surface
    });
  if (oracle_.has_boundary())
    tbb::parallel_for(0, static_cast<int>(boundary_vertices_.size()), [&](int i) { measure_boundary_vertex(V, i); });
  measured_.resize(0, 3);
}

void SurfaceBand::project(Eigen::MatrixX3d& V) {
  if (!enabled()) return;
  const Eigen::MatrixX3d before = V;
  limit_slides(V);
  measure(V);
  const double edge = options_.half_width;
  // A boundary vertex within the band across the boundary curve is within it of the surface too
  // (the curve lies on the surface), so it is projected across the curve only.
  std::vector<char> on_boundary(offset_.size(), 0);
  for (int v : boundary_vertices_) on_boundary[v] = 1;
  for (int v = 0; v < static_cast<int>(offset_.size()); ++v)
    if (!on_boundary[v] && offset_[v] > edge) V.row(v) = foot_point_.row(v) + foot_normal_.row(v) * edge;
  for (size_t i = 0; i < boundary_vertices_.size(); ++i) {
    const double across = boundary_offset_.row(i).norm();
    if (across > edge) V.row(boundary_vertices_[i]) -= boundary_offset_.row(i) * (1.0 - edge / across);
  }
  for (int v : corners_) V.row(v) = reference_.V.row(v);
  // The moved vertices measured again (few), so that the next measure() of V can be skipped.
  std::vector<int> moved;
  for (int v = 0; v < V.rows(); ++v)
    if (V.row(v) != before.row(v)) moved.push_back(v);
  for (int v : moved) {
    if (!is_used_[v]) continue;
    measure_vertex(V, v);
    const auto at = std::lower_bound(boundary_vertices_.begin(), boundary_vertices_.end(), v);
    if (at != boundary_vertices_.end() && *at == v) measure_boundary_vertex(V, static_cast<int>(at - boundary_vertices_.begin()));
  }
  measured_ = V;
}

// How far the corner facing the shortest edge of face f has crossed that edge, seen along the
// input normal (negative: it has not; twice the signed area over the shortest edge).
double SurfaceBand::crossing(const Eigen::MatrixX3d& V, int f) const {
  const Eigen::Vector3d p0 = V.row(reference_.F(f, 0)), p1 = V.row(reference_.F(f, 1)), p2 = V.row(reference_.F(f, 2));
  const double signed_area = (p1 - p0).cross(p2 - p0).dot(input_area_normal_.row(f).normalized().transpose());
  const double shortest = std::min({(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()});
  return shortest > 0 ? -signed_area / shortest : 0.0;
}

bool SurfaceBand::is_folding(const Eigen::MatrixX3d& V) const {
  for (int f = 0; f < reference_.F.rows(); ++f) {
    if (is_small_[f]) continue;
    const Eigen::Vector3d p0 = V.row(reference_.F(f, 0)), p1 = V.row(reference_.F(f, 1)), p2 = V.row(reference_.F(f, 2));
    const Eigen::Vector3d n0 = input_area_normal_.row(f).transpose();
    if ((p1 - p0).cross(p2 - p0).dot(n0) < options_.fold_share * n0.squaredNorm()) return true;
  }
  return false;
}

void SurfaceBand::limit_slides(Eigen::MatrixX3d& V) {
  if (options_.slide_share <= 0) return;
  // Sliding is free until a face, seen along its input normal, has shrunk below the fold share:
  // from then on every vertex stays within the slide share of its mean input edge of where it
  // was, so that neighbours cannot pass each other and turn panels over.
  if (slide_limit_.empty()) {
    if (!is_folding(V)) return;
    const int n = static_cast<int>(reference_.V.rows());
    // Half the mean length of its input edges: a vertex of a sliver keeps the freedom of its
    // neighbourhood, not of its shortest edge.
    std::vector<double> length_sum(n, 0.0);
    std::vector<int> edge_count(n, 0);
    for (int f = 0; f < reference_.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = reference_.F(f, k), b = reference_.F(f, (k + 1) % 3);
        const double length = (reference_.V.row(a) - reference_.V.row(b)).norm();
        length_sum[a] += length, length_sum[b] += length;
        ++edge_count[a], ++edge_count[b];
      }
    slide_limit_.assign(n, std::numeric_limits<double>::infinity());
    for (int v = 0; v < n; ++v)
      if (edge_count[v] > 0) slide_limit_[v] = options_.slide_share * length_sum[v] / edge_count[v];
  }
  for (int v = 0; v < static_cast<int>(slide_limit_.size()); ++v) {
    const Eigen::RowVector3d moved = V.row(v) - reference_.V.row(v);
    const double distance = moved.norm();
    if (distance > slide_limit_[v]) V.row(v) = reference_.V.row(v) + moved * (slide_limit_[v] / distance);
  }
}

int SurfaceBand::folded_faces(const Eigen::MatrixX3d& V) const {
  if (!enabled()) return 0;
  int folded = 0;
  for (int f = 0; f < reference_.F.rows(); ++f)
    if (crossing(V, f) > options_.fold_depth) ++folded;
  return folded;
}

double SurfaceBand::max_vertex_distance() const {
  return distance_.empty() ? 0.0 : *std::max_element(distance_.begin(), distance_.end());
}

double SurfaceBand::excess_energy() const {
  if (!enabled()) return 0.0;
  const double held = options_.hold_share * options_.half_width;
  double energy = 0.0;
  for (double h : offset_) {
    const double excess = std::max(0.0, std::abs(h) - held);
    energy += options_.hold_weight * excess * excess;
  }
  for (int i = 0; i < boundary_offset_.rows(); ++i) {
    const double excess = std::max(0.0, boundary_offset_.row(i).norm() - held);
    energy += options_.hold_weight * excess * excess;
  }
  return energy;
}

void SurfaceBand::terms(double beta, std::vector<PoissonSystem::Terms::Hold>& holds, Eigen::MatrixX3d& boundary_points,
                        Eigen::MatrixX3d& boundary_directions, std::vector<double>& boundary_weights) const {
  holds.clear();
  boundary_points = boundary_point_;
  boundary_directions = boundary_direction_;
  boundary_weights.assign(boundary_vertices_.size(), beta);
  if (!enabled()) return;
  const double held = options_.hold_share * options_.half_width;
  std::vector<char> is_corner(offset_.size(), 0);
  for (int v : corners_) is_corner[v] = 1;
  for (int v = 0; v < static_cast<int>(offset_.size()); ++v) {
    PoissonSystem::Terms::Hold hold;
    hold.vertex = v;
    if (is_corner[v]) {
      hold.point = reference_.V.row(v).transpose();
      hold.full_weight = options_.pin_weight;
    }
    if (offset_[v] >= held) {
      hold.normal = foot_normal_.row(v).transpose();
      hold.normal_weight = options_.hold_weight;
      if (!is_corner[v]) hold.point = foot_point_.row(v).transpose() + hold.normal * held;
    }
    // A corner's pin and a normal hold share one target: the input vertex, inside the band.
    if (hold.full_weight > 0 || hold.normal_weight > 0) holds.push_back(hold);
  }
  for (size_t i = 0; i < boundary_vertices_.size(); ++i) {
    const Eigen::Vector3d across = boundary_offset_.row(i).transpose();
    const double distance = across.norm();
    if (distance < held) continue;
    boundary_weights[i] = options_.hold_weight;
    boundary_points.row(i) += (across * (held / distance)).transpose();
  }
}

}  // namespace tessella::internal
