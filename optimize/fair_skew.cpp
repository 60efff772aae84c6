#include "optimize/fair_skew.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <ceres/ceres.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/errors.h"
#include "optimize/internal/boundary_corners.h"
#include "optimize/internal/skew_edge.h"
#include "optimize/internal/skew_edge_corners.h"
#include "optimize/internal/skew_lm.h"

namespace tessella {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using CgalPoint = Kernel::Point_3;
using CgalTriangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<CgalTriangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using RowMatrixX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// A point of the input surface with the surface normal there.
struct Footpoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// The line through an input boundary edge: origin y1 and unit direction d.
struct BoundaryLine {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

CgalPoint to_cgal(const Eigen::Vector3d& x) { return {x.x(), x.y(), x.z()}; }
Eigen::Vector3d to_eigen(const CgalPoint& p) { return {p.x(), p.y(), p.z()}; }

// The input surface, built once: closest points (AABB tree), normals interpolated from
// area-weighted vertex normals (so that a vertex sitting on an input vertex sees that vertex's
// normal, not one arbitrary face's), and the input boundary edges.
class InputSurface {
 public:
  InputSurface(const RowMatrixX3d& V, const Eigen::MatrixX3i& F, const Topology& topology,
               const std::vector<int>& corners)
      : V_(V), F_(F), is_corner_(V.rows(), 0) {
    for (int v : corners) is_corner_[v] = 1;
    triangles_.reserve(F.rows());
    normals_.setZero(V.rows(), 3);
    for (int f = 0; f < F.rows(); ++f) {
      const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      triangles_.emplace_back(to_cgal(a), to_cgal(b), to_cgal(c));
      const Eigen::Vector3d weighted = (b - a).cross(c - a);
      for (int k = 0; k < 3; ++k) normals_.row(F(f, k)) += weighted.transpose();
    }
    for (int v = 0; v < normals_.rows(); ++v) {
      const double length = normals_.row(v).norm();
      if (length > 0.0) normals_.row(v) /= length;
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
    for (int e = 0; e < topology.edge_count(); ++e)
      if (topology.is_boundary_edge(e))
        boundary_edges_.push_back({topology.edges(e, 0), topology.edges(e, 1)});
  }

  Footpoint closest(const Eigen::Vector3d& x) const {
    const auto [point, primitive] = tree_.closest_point_and_primitive(to_cgal(x));
    const int f = static_cast<int>(primitive - triangles_.begin());
    Footpoint foot;
    foot.point = to_eigen(point);
    const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
    const Eigen::Vector3d e0 = b - a, e1 = c - a, ex = foot.point - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
    const double d20 = ex.dot(e0), d21 = ex.dot(e1);
    const double denominator = d00 * d11 - d01 * d01;
    const double wb = (d11 * d20 - d01 * d21) / denominator;
    const double wc = (d00 * d21 - d01 * d20) / denominator;
    const Eigen::Vector3d blended = (1.0 - wb - wc) * normals_.row(F_(f, 0)).transpose() +
                                    wb * normals_.row(F_(f, 1)).transpose() +
                                    wc * normals_.row(F_(f, 2)).transpose();
    const double length = blended.norm();
    foot.normal = length > 1e-12 ? Eigen::Vector3d(blended / length)
                                 : Eigen::Vector3d(e0.cross(e1).normalized());
    return foot;
  }

  double squared_distance(const Eigen::Vector3d& x) const {
    return tree_.squared_distance(to_cgal(x));
  }

  bool has_boundary() const { return !boundary_edges_.empty(); }

  // The closest point of the input boundary polyline (lowest edge index on ties).
  Eigen::Vector3d closest_boundary_point(const Eigen::Vector3d& x) const {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d closest = x;
    for (const auto& [i, j] : boundary_edges_) {
      const Eigen::Vector3d a = V_.row(i), b = V_.row(j);
      const Eigen::Vector3d ab = b - a;
      const Eigen::Vector3d point =
          a + std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) * ab;
      const double distance = (point - x).squaredNorm();
      if (distance < best) {
        best = distance;
        closest = point;
      }
    }
    return closest;
  }

  // The line of the input boundary edge closest to x (lowest index on ties). When the closest
  // boundary point is a corner (when corners are held), a zero direction: the whole offset counts.
  BoundaryLine closest_boundary_line(const Eigen::Vector3d& x) const {
    double best = std::numeric_limits<double>::infinity();
    BoundaryLine line;
    for (const auto& [i, j] : boundary_edges_) {
      const Eigen::Vector3d a = V_.row(i), b = V_.row(j);
      const Eigen::Vector3d ab = b - a;
      const double lambda = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double distance = (a + lambda * ab - x).squaredNorm();
      if (distance < best) {
        best = distance;
        const int end = lambda < 1e-9 ? i : (lambda > 1.0 - 1e-9 ? j : -1);  // rounding at a vertex
        if (end >= 0 && is_corner_[end]) {
          line.origin = V_.row(end);
          line.direction.setZero();
        } else {
          line.origin = a;
          line.direction = ab.normalized();
        }
      }
    }
    return line;
  }

 private:
  const RowMatrixX3d& V_;
  const Eigen::MatrixX3i& F_;
  std::vector<CgalTriangle> triangles_;
  Tree tree_;
  Eigen::MatrixX3d normals_;
  std::vector<std::pair<int, int>> boundary_edges_;
  std::vector<char> is_corner_;
};

// Skew residuals of one interior edge (internal::skew_edge_residuals) under the mapping the outer
// loop last chose for it. A step that turns one of the two faces over relative to the input is
// refused (Evaluate returns false, so Levenberg–Marquardt rejects the step): the energy uses
// unsigned areas and would otherwise not notice a fold.
class SkewEdgeCost final
    : public ceres::SizedCostFunction<internal::skew_edge_residual_count, 3, 3, 3, 3> {
 public:
  SkewEdgeCost(const char* uses_rotation, const Eigen::Vector3d& normal_p,
               const Eigen::Vector3d& normal_q)
      : uses_rotation_(uses_rotation), normal_p_(normal_p), normal_q_(normal_q) {}

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    const Eigen::Vector3d u(x[0]), v(x[1]), p(x[2]), q(x[3]);
    if ((v - u).cross(p - u).dot(normal_p_) <= 0.0 || (v - u).cross(q - u).dot(normal_q_) <= 0.0)
      return false;
    internal::SkewEdgeJacobian jacobian;
    if (!internal::skew_edge_residuals(*uses_rotation_ != 0, u, v, p, q, residuals,
                                       jacobians ? &jacobian : nullptr))
      return false;
    if (jacobians)
      for (int block = 0; block < 4; ++block)
        if (jacobians[block]) {
          Eigen::Map<Eigen::Matrix<double, internal::skew_edge_residual_count, 3, Eigen::RowMajor>>
              out(jacobians[block]);
          out = jacobian.block<internal::skew_edge_residual_count, 3>(0, 3 * block);
        }
    return true;
  }

 private:
  const char* uses_rotation_;
  Eigen::Vector3d normal_p_, normal_q_;
};

// Linear parallelogram residual (p + q − u − v) / length.
class ParallelogramCost final
    : public ceres::SizedCostFunction<internal::parallelogram_residual_count, 3, 3, 3, 3> {
 public:
  explicit ParallelogramCost(double length) : length_(length) {}

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    internal::parallelogram_edge_residuals(Eigen::Vector3d(x[0]), Eigen::Vector3d(x[1]),
                                           Eigen::Vector3d(x[2]), Eigen::Vector3d(x[3]), length_,
                                           residuals);
    if (jacobians)
      for (int block = 0; block < 4; ++block)
        if (jacobians[block]) {
          Eigen::Map<Eigen::Matrix3d> out(jacobians[block]);
          out = Eigen::Matrix3d::Identity() * ((block < 2 ? -1.0 : 1.0) / length_);
        }
    return true;
  }

 private:
  double length_;
};

// The face-turn barrier (internal::face_turn_residual): the skew energy uses unsigned areas and
// cannot see a face turning over, and without a barrier the few faces that reach the refusal wall
// veto every step for the whole mesh; with it Levenberg–Marquardt's linear model sees the wall.
class FaceTurnCost final : public ceres::SizedCostFunction<1, 3, 3, 3> {
 public:
  FaceTurnCost(const Eigen::Vector3d& input_normal, double weight)
      : input_normal_(input_normal.normalized()), weight_(weight) {}

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    Eigen::Matrix<double, 1, 9> gradient;
    if (!internal::face_turn_residual(Eigen::Vector3d(x[0]), Eigen::Vector3d(x[1]),
                                      Eigen::Vector3d(x[2]), input_normal_, residuals[0],
                                      jacobians ? &gradient : nullptr, weight_))
      return false;
    if (jacobians)
      for (int k = 0; k < 3; ++k)
        if (jacobians[k]) {
          Eigen::Map<Eigen::RowVector3d> out(jacobians[k]);
          out = gradient.segment<3>(3 * k);
        }
    return true;
  }

 private:
  Eigen::Vector3d input_normal_;
  double weight_;
};

// √α n·(x − p): distance to the tangent plane at the footpoint (eq. 4.9); free to slide along it.
class SurfaceCost final : public ceres::SizedCostFunction<1, 3> {
 public:
  SurfaceCost(const Footpoint* foot, const double* sqrt_weight)
      : foot_(foot), sqrt_weight_(sqrt_weight) {}

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    residuals[0] = *sqrt_weight_ * foot_->normal.dot(Eigen::Vector3d(x[0]) - foot_->point);
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::RowVector3d> out(jacobians[0]);
      out = *sqrt_weight_ * foot_->normal.transpose();
    }
    return true;
  }

 private:
  const Footpoint* foot_;
  const double* sqrt_weight_;
};

// √β (I − d dᵀ)(x − y1): the offset of a boundary vertex from the line of its closest input
// boundary edge (seed §IV.G, docs/design.md (first design §3.4)).
class BoundaryCost final : public ceres::SizedCostFunction<3, 3> {
 public:
  BoundaryCost(const BoundaryLine* line, const double* sqrt_weight)
      : line_(line), sqrt_weight_(sqrt_weight) {}

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    const Eigen::Matrix3d projector =
        *sqrt_weight_ *
        (Eigen::Matrix3d::Identity() - line_->direction * line_->direction.transpose());
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = projector * (Eigen::Vector3d(x[0]) - line_->origin);
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> out(jacobians[0]);
      out = projector;
    }
    return true;
  }

 private:
  const BoundaryLine* line_;
  const double* sqrt_weight_;
};

// In `on_surface` mode a free vertex moves, during a solve, in the tangent plane of its footpoint
// and a boundary vertex along the line of its closest input boundary edge: x ⊞ δ = x + B δ, B an
// orthonormal basis of that plane or line (a zero column for a line, zero for a held corner),
// refreshed between solves. The projection onto the input that follows corrects only the
// second-order (curvature) offset.
class SlidingManifold final : public ceres::Manifold {
 public:
  void set_plane(const Eigen::Vector3d& normal) {
    const Eigen::Vector3d axis =
        std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    basis_.col(0) = normal.cross(axis).normalized();
    basis_.col(1) = normal.cross(basis_.col(0));
  }
  void set_line(const Eigen::Vector3d& direction) {
    basis_.col(0) = direction;
    basis_.col(1).setZero();
  }
  int AmbientSize() const override { return 3; }
  int TangentSize() const override { return 2; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    Eigen::Map<Eigen::Vector3d> out(x_plus_delta);
    out = Eigen::Vector3d(x) + basis_ * Eigen::Vector2d(delta);
    return true;
  }
  bool PlusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, 3, 2, Eigen::RowMajor>> out(jacobian);
    out = basis_;
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    Eigen::Map<Eigen::Vector2d> out(y_minus_x);
    out = basis_.transpose() * (Eigen::Vector3d(y) - Eigen::Vector3d(x));
    return true;
  }
  bool MinusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> out(jacobian);
    out = basis_.transpose();
    return true;
  }

 private:
  Eigen::Matrix<double, 3, 2> basis_ = Eigen::Matrix<double, 3, 2>::Identity();
};

class HistoryRecorder final : public ceres::IterationCallback {
 public:
  explicit HistoryRecorder(std::vector<FairSkewStep>& history) : history_(history) {}
  void start_solve(int solve) { solve_ = solve; }

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    history_.push_back({.solve = solve_,
                        .iteration = summary.iteration,
                        .objective = 2.0 * summary.cost,
                        .is_accepted = summary.step_is_successful});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<FairSkewStep>& history_;
  int solve_ = 0;
};

void check_options(const Mesh& mesh, const Topology& topology, const FairSkewOptions& options) {
  if (topology.face_edges.rows() != mesh.F.rows() || topology.valence.size() != mesh.V.rows())
    throw InvalidInput("fair_skew: topology does not match the mesh");
  if (!(options.alpha >= 0.0) || !std::isfinite(options.alpha))
    throw InvalidInput("fair_skew: alpha must be a finite number >= 0");
  if (!(options.beta >= 0.0) || !std::isfinite(options.beta))
    throw InvalidInput("fair_skew: beta must be a finite number >= 0");
  if (options.max_iterations < 1)
    throw InvalidInput("fair_skew: max_iterations must be at least 1");
  if (options.max_solves < 1) throw InvalidInput("fair_skew: max_solves must be at least 1");
  if (!(options.function_tolerance >= 0.0) || !std::isfinite(options.function_tolerance))
    throw InvalidInput("fair_skew: function tolerance must be a finite number >= 0");
  if (!(options.face_turn_weight >= 0.0) || !std::isfinite(options.face_turn_weight))
    throw InvalidInput("fair_skew: face-turn weight must be a finite number >= 0");
  if (options.max_cg_iterations < 1)
    throw InvalidInput("fair_skew: max_cg_iterations must be at least 1");
  if ((options.pin_corners || options.hold_boundary_corners) &&
      !(options.corner_angle_deg > 0.0 && options.corner_angle_deg < 180.0))
    throw InvalidInput("fair_skew: corner angle must lie strictly between 0 and 180 degrees");
  for (int v : options.pinned_vertices)
    if (v < 0 || v >= mesh.V.rows())
      throw InvalidInput("fair_skew: pinned vertex " + std::to_string(v) +
                         " is out of range (mesh has " + std::to_string(mesh.V.rows()) +
                         " vertices)");
  if (mesh.V.rows() == 0 || mesh.F.rows() == 0) throw InvalidInput("fair_skew: mesh has no faces");
}

}  // namespace

FairSkewResult fair_skew(const Mesh& mesh, const Topology& topology,
                         const FairSkewOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  check_options(mesh, topology, options);
  FairSkewResult result;
  const int vertex_count = static_cast<int>(mesh.V.rows());

  // Working frame: centred on the bounding box and scaled to unit mean edge length. The skew
  // energy is dimension-free per edge; measuring the proximity offsets in edge lengths too keeps
  // α and β independent of the units and of the mesh resolution (in a unit-diagonal frame α = 50
  // lets the small triangles of a fine mesh stand up off the surface).
  result.diagonal = bounding_box_diagonal(mesh);
  if (!(result.diagonal > 0.0)) throw InvalidInput("fair_skew: mesh has a zero bounding box");
  const double mean_edge = internal::mean_edge_length(mesh, topology);
  if (!(mean_edge > 0.0)) throw InvalidInput("fair_skew: mesh has no edge of positive length");
  const Eigen::RowVector3d centre =
      0.5 * (mesh.V.colwise().minCoeff() + mesh.V.colwise().maxCoeff());
  const double scale = 1.0 / mean_edge;
  const RowMatrixX3d input_V = (mesh.V.rowwise() - centre) * scale;
  RowMatrixX3d X = input_V;

  const std::vector<internal::SkewEdgeCorners> corners =
      internal::skew_edge_corners(mesh, topology);
  const double parallelogram_length = mean_edge;
  const SkewEnergyOptions energy_options{.mapping = options.mapping,
                                         .parallelogram_length = parallelogram_length};
  const SkewEnergyResult before = skew_energy(mesh, topology, energy_options);
  result.energy_before = before.total;
  result.face_error_before = before.face_error;

  std::vector<char> is_pinned(vertex_count, 0);
  for (int v : options.pinned_vertices) is_pinned[v] = 1;
  if (options.pin_corners)
    for (int v : internal::boundary_corners(mesh, topology, options.corner_angle_deg)) is_pinned[v] = 1;
  for (int v = 0; v < vertex_count; ++v)
    if (is_pinned[v]) result.pinned_vertices.push_back(v);

  const InputSurface surface(input_V, mesh.F, topology,
                             options.hold_boundary_corners
                                 ? internal::boundary_corners(mesh, topology, options.corner_angle_deg)
                                 : std::vector<int>{});
  std::vector<Footpoint> feet(vertex_count);
  std::vector<BoundaryLine> lines(vertex_count);
  std::vector<char> uses_rotation(topology.edge_count(),
                                  options.mapping == SkewMapping::rotation ? 1 : 0);

  // A sparse Cholesky factorisation costs ~n² here (closed surfaces have long separators, and the
  // edge residuals couple each vertex with its 2-ring; Ceres needed 2 s per step on 30k triangles):
  // an inexact step by a few block-Jacobi preconditioned CG iterations is far cheaper and, this
  // early in the descent, almost as good (same ratios on the patches and the 30k models).
  // internal::block_levenberg_marquardt (below) takes both kinds of step; Ceres, the reference,
  // solves the same terms when asked for ceres_sparse_cholesky.
  int free_vertices = 0;
  for (int v = 0; v < vertex_count; ++v) free_vertices += topology.valence(v) > 0 && !is_pinned[v];
  result.linear_solver = options.linear_solver;
  if (result.linear_solver == FairLinearSolver::automatic)
    result.linear_solver = free_vertices <= options.cholesky_vertex_limit
                               ? FairLinearSolver::sparse_cholesky
                               : FairLinearSolver::conjugate_gradients;
  const bool use_block_lm = result.linear_solver != FairLinearSolver::ceres_sparse_cholesky;

  ceres::Problem problem;
  for (int e = 0; e < topology.edge_count() && !use_block_lm; ++e) {
    const internal::SkewEdgeCorners& c = corners[e];
    if (c.p < 0 || c.p == c.q || c.p == c.u || c.p == c.v || c.q == c.u || c.q == c.v) continue;
    double* blocks[4] = {X.row(c.u).data(), X.row(c.v).data(), X.row(c.p).data(),
                         X.row(c.q).data()};
    if (options.mapping == SkewMapping::parallelogram) {
      problem.AddResidualBlock(new ParallelogramCost(parallelogram_length * scale), nullptr, blocks,
                               4);
    } else {
      const Eigen::Vector3d u = X.row(c.u), v = X.row(c.v), p = X.row(c.p), q = X.row(c.q);
      problem.AddResidualBlock(
          new SkewEdgeCost(&uses_rotation[e], (v - u).cross(p - u), (v - u).cross(q - u)), nullptr,
          blocks, 4);
    }
  }
  for (int f = 0; f < mesh.F.rows() && options.face_turn_weight > 0.0 && !use_block_lm; ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    if (a == b || b == c || a == c || (is_pinned[a] && is_pinned[b] && is_pinned[c])) continue;
    const Eigen::Vector3d xa = X.row(a), xb = X.row(b), xc = X.row(c);
    problem.AddResidualBlock(new FaceTurnCost((xb - xa).cross(xc - xa), options.face_turn_weight),
                             nullptr, X.row(a).data(), X.row(b).data(), X.row(c).data());
  }
  const bool has_boundary_term = options.beta > 0.0 && surface.has_boundary();
  const double sqrt_alpha = std::sqrt(options.alpha), sqrt_beta = std::sqrt(options.beta);
  for (int v = 0; v < vertex_count && !use_block_lm; ++v) {
    if (is_pinned[v] || topology.valence(v) == 0) continue;
    if (options.alpha > 0.0)
      problem.AddResidualBlock(new SurfaceCost(&feet[v], &sqrt_alpha), nullptr, X.row(v).data());
    if (has_boundary_term && topology.is_boundary_vertex(v))
      problem.AddResidualBlock(new BoundaryCost(&lines[v], &sqrt_beta), nullptr, X.row(v).data());
  }
  std::vector<SlidingManifold*> manifolds(vertex_count, nullptr);
  for (int v = 0; v < vertex_count; ++v) {
    if (!problem.HasParameterBlock(X.row(v).data())) continue;
    if (is_pinned[v]) {
      problem.SetParameterBlockConstant(X.row(v).data());
    } else if (options.on_surface) {
      manifolds[v] = new SlidingManifold;  // owned by the problem
      problem.SetManifold(X.row(v).data(), manifolds[v]);
    }
  }
  // Input face normals, to tell when a projection onto the surface would turn a face over.
  std::vector<Eigen::Vector3d> input_normals(mesh.F.rows());
  for (int f = 0; f < mesh.F.rows(); ++f)
    input_normals[f] = (input_V.row(mesh.F(f, 1)) - input_V.row(mesh.F(f, 0)))
                           .cross(input_V.row(mesh.F(f, 2)) - input_V.row(mesh.F(f, 0)))
                           .transpose();
  auto project_onto_surface = [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, vertex_count, 256),
                      [&](const tbb::blocked_range<int>& range) {
                        for (int v = range.begin(); v < range.end(); ++v) {
                          if (is_pinned[v] || topology.valence(v) == 0) continue;
                          const Eigen::Vector3d x = X.row(v);
                          // Boundary vertices go back onto the input boundary, not just anywhere on
                          // the surface.
                          X.row(v) = (has_boundary_term && topology.is_boundary_vertex(v)
                                          ? surface.closest_boundary_point(x)
                                          : surface.closest(x).point)
                                         .transpose();
                        }
                      });
  };

  HistoryRecorder recorder(result.history);
  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  solver_options.num_threads =
      1;  // Ceres sums costs per thread in schedule order: keep it deterministic
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  // Most of the gain comes early; footpoint and mapping refreshes between solves matter more than
  // polishing one linearisation, so each solve stops at a 0.1 % relative decrease per iteration.
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = 1e-12;
  solver_options.parameter_tolerance = 1e-10;
  solver_options.callbacks.push_back(&recorder);

  bool has_problem = problem.NumResidualBlocks() > 0;
  // Projects onto the input, except the corners of faces that the projection would turn over (a
  // vertex near a thin part may find its closest point on the far sheet): those stay where they
  // were, repeatedly until no face is turned (at worst all of them, which was a valid state).
  // Returns the number of vertices left off the surface.
  auto project_where_possible = [&] {
    const RowMatrixX3d unprojected = X;
    project_onto_surface();
    std::vector<char> is_kept(vertex_count, 0);
    for (bool changed = true; changed;) {
      changed = false;
      for (int f = 0; f < mesh.F.rows(); ++f) {
        const Eigen::Vector3d a = X.row(mesh.F(f, 0)), b = X.row(mesh.F(f, 1)),
                              c = X.row(mesh.F(f, 2));
        if ((b - a).cross(c - a).dot(input_normals[f]) > 0.0) continue;
        for (int k = 0; k < 3; ++k) {
          const int v = mesh.F(f, k);
          if (is_kept[v]) continue;
          is_kept[v] = 1;
          X.row(v) = unprojected.row(v);
          changed = true;
        }
      }
    }
    int kept = 0;
    for (int v = 0; v < vertex_count; ++v) kept += is_kept[v] && !is_pinned[v];
    return kept;
  };
  // The conjugate-gradient path runs internal::block_levenberg_marquardt on the same terms as the
  // Ceres problem above (same residuals, refusals and step rule), with JᵀJ assembled in vertex
  // blocks: far cheaper per iteration on large meshes than Ceres' CGNR.
  struct EdgeTerm {
    int e = 0;
    int vertex[4] = {0, 0, 0, 0};
    int block[16] = {};
    Eigen::Vector3d normal_p = Eigen::Vector3d::Zero(), normal_q = Eigen::Vector3d::Zero();  // input orientations of the two faces
  };
  struct FaceTerm {
    int vertex[3] = {0, 0, 0};
    int block[9] = {};
    Eigen::Vector3d normal;  // unit input normal
  };
  std::vector<EdgeTerm> edge_terms;
  std::vector<FaceTerm> face_terms;
  std::vector<Eigen::Matrix3d> projector;
  std::unique_ptr<internal::BlockHessian> hessian;
  std::vector<int> diagonal_block;
  if (use_block_lm) {
    std::vector<std::vector<int>> stencils;
    for (int e = 0; e < topology.edge_count(); ++e) {
      const internal::SkewEdgeCorners& c = corners[e];
      if (c.p < 0 || c.p == c.q || c.p == c.u || c.p == c.v || c.q == c.u || c.q == c.v) continue;
      EdgeTerm term{.e = e, .vertex = {c.u, c.v, c.p, c.q}};
      const Eigen::Vector3d u = X.row(c.u), v = X.row(c.v), p = X.row(c.p), q = X.row(c.q);
      term.normal_p = (v - u).cross(p - u);
      term.normal_q = (v - u).cross(q - u);
      edge_terms.push_back(term);
      stencils.push_back({c.u, c.v, c.p, c.q});
    }
    for (int f = 0; f < mesh.F.rows() && options.face_turn_weight > 0.0; ++f) {
      const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
      if (a == b || b == c || a == c || (is_pinned[a] && is_pinned[b] && is_pinned[c])) continue;
      face_terms.push_back({.vertex = {a, b, c}, .normal = input_normals[f].normalized()});
      stencils.push_back({a, b, c});
    }
    hessian = std::make_unique<internal::BlockHessian>(vertex_count, stencils);
    for (EdgeTerm& term : edge_terms)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          term.block[4 * i + j] = hessian->find(term.vertex[i], term.vertex[j]);
    for (FaceTerm& term : face_terms)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          term.block[3 * i + j] = hessian->find(term.vertex[i], term.vertex[j]);
    projector.assign(vertex_count, Eigen::Matrix3d::Zero());
    for (int v = 0; v < vertex_count; ++v) diagonal_block.push_back(hessian->find(v, v));
    has_problem =
        !edge_terms.empty() || !face_terms.empty() || (options.alpha > 0.0 && free_vertices > 0);
  }
  const double parallelogram_scaled = parallelogram_length * scale;
  const internal::BlockLmEvaluate evaluate = [&](const internal::VertexMatrix& x, double& cost,
                                                 internal::BlockHessian* H,
                                                 internal::VertexMatrix* gradient) {
    double sum = 0.0;  // Σ r²
    for (const EdgeTerm& term : edge_terms) {
      const Eigen::Vector3d u = x.row(term.vertex[0]), v = x.row(term.vertex[1]),
                            p = x.row(term.vertex[2]), q = x.row(term.vertex[3]);
      if (options.mapping == SkewMapping::parallelogram) {
        double r[internal::parallelogram_residual_count];
        internal::parallelogram_edge_residuals(u, v, p, q, parallelogram_scaled, r);
        sum += r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        if (!H) continue;
        const Eigen::Vector3d residual(r[0], r[1], r[2]);
        const double sign[4] = {-1.0, -1.0, 1.0, 1.0};
        const double inverse_length = 1.0 / parallelogram_scaled;
        for (int i = 0; i < 4; ++i) {
          gradient->row(term.vertex[i]) += (sign[i] * inverse_length * residual).transpose();
          for (int j = 0; j < 4; ++j)
            H->block(term.block[4 * i + j]).diagonal().array() +=
                sign[i] * sign[j] * inverse_length * inverse_length;
        }
        continue;
      }
      if ((v - u).cross(p - u).dot(term.normal_p) <= 0.0 ||
          (v - u).cross(q - u).dot(term.normal_q) <= 0.0)
        return false;
      double r[internal::skew_edge_residual_count];
      internal::SkewEdgeJacobian jacobian;
      if (!internal::skew_edge_residuals(uses_rotation[term.e] != 0, u, v, p, q, r,
                                         H ? &jacobian : nullptr))
        return false;
      const Eigen::Map<const Eigen::Matrix<double, internal::skew_edge_residual_count, 1>> residual(
          r);
      sum += residual.squaredNorm();
      if (!H) continue;
      const Eigen::Matrix<double, 12, 1> g = jacobian.transpose() * residual;
      const Eigen::Matrix<double, 12, 12> JtJ = jacobian.transpose().lazyProduct(jacobian);
      for (int i = 0; i < 4; ++i) {
        gradient->row(term.vertex[i]) += g.segment<3>(3 * i).transpose();
        for (int j = 0; j < 4; ++j)
          H->block(term.block[4 * i + j]) += JtJ.block<3, 3>(3 * i, 3 * j);
      }
    }
    for (const FaceTerm& term : face_terms) {
      double r = 0.0;
      Eigen::Matrix<double, 1, 9> row;
      if (!internal::face_turn_residual(x.row(term.vertex[0]).transpose(),
                                        x.row(term.vertex[1]).transpose(),
                                        x.row(term.vertex[2]).transpose(), term.normal, r,
                                        H ? &row : nullptr, options.face_turn_weight))
        return false;
      sum += r * r;
      if (!H) continue;
      for (int i = 0; i < 3; ++i) {
        gradient->row(term.vertex[i]) += r * row.segment<3>(3 * i);
        for (int j = 0; j < 3; ++j)
          H->block(term.block[3 * i + j]) +=
              row.segment<3>(3 * i).transpose() * row.segment<3>(3 * j);
      }
    }
    for (int v = 0; v < vertex_count; ++v) {
      if (is_pinned[v] || topology.valence(v) == 0) continue;
      const Eigen::Vector3d xv = x.row(v).transpose();
      if (options.alpha > 0.0) {
        const Eigen::Vector3d n = sqrt_alpha * feet[v].normal;
        const double r = n.dot(xv - feet[v].point);
        sum += r * r;
        if (H) {
          gradient->row(v) += r * n.transpose();
          H->block(diagonal_block[v]) += n * n.transpose();
        }
      }
      if (has_boundary_term && topology.is_boundary_vertex(v)) {
        const Eigen::Vector3d& d = lines[v].direction;
        const Eigen::Matrix3d projection =
            sqrt_beta * (Eigen::Matrix3d::Identity() - d * d.transpose());
        const Eigen::Vector3d r = projection * (xv - lines[v].origin);
        sum += r.squaredNorm();
        if (H) {
          gradient->row(v) += (projection.transpose() * r).transpose();
          H->block(diagonal_block[v]) += projection.transpose() * projection;
        }
      }
    }
    cost = 0.5 * sum;
    return std::isfinite(cost);
  };

  int off_surface = 0;
  while (has_problem && result.solves < options.max_solves &&
         result.iterations < options.max_iterations) {
    if (options.on_surface) off_surface = project_where_possible();
    tbb::parallel_for(
        tbb::blocked_range<int>(0, vertex_count, 256), [&](const tbb::blocked_range<int>& range) {
          for (int v = range.begin(); v < range.end(); ++v) {
            if (is_pinned[v] || topology.valence(v) == 0) continue;
            const Eigen::Vector3d x = X.row(v);
            if (options.alpha > 0.0 || manifolds[v]) feet[v] = surface.closest(x);
            const bool is_boundary = has_boundary_term && topology.is_boundary_vertex(v);
            if (is_boundary) lines[v] = surface.closest_boundary_line(x);
            if (manifolds[v] && is_boundary)
              manifolds[v]->set_line(lines[v].direction);
            else if (manifolds[v])
              manifolds[v]->set_plane(feet[v].normal);
            if (use_block_lm) {
              const Eigen::Vector3d& n = feet[v].normal;
              const Eigen::Vector3d& d = lines[v].direction;
              projector[v] = !options.on_surface ? Eigen::Matrix3d::Identity()
                             : is_boundary
                                 ? Eigen::Matrix3d(d * d.transpose())
                                 : Eigen::Matrix3d(Eigen::Matrix3d::Identity() - n * n.transpose());
            }
          }
        });
    if (options.mapping == SkewMapping::min) {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, topology.edge_count(), 512),
          [&](const tbb::blocked_range<int>& range) {
            for (int e = range.begin(); e < range.end(); ++e) {
              const internal::SkewEdgeCorners& c = corners[e];
              if (c.p < 0) continue;
              const Eigen::Vector3d u = X.row(c.u), v = X.row(c.v), p = X.row(c.p), q = X.row(c.q);
              uses_rotation[e] =
                  internal::skew_edge_error(SkewMapping::rotation, u, v, p, q, 0.0) <
                          internal::skew_edge_error(SkewMapping::reflection, u, v, p, q, 0.0)
                      ? 1
                      : 0;
            }
          });
    }
    if (use_block_lm) {
      const int solve = result.solves;
      const internal::BlockLmResult lm = internal::block_levenberg_marquardt(
          X, *hessian, projector, evaluate,
          {.max_iterations = options.max_iterations - result.iterations,
           .exact_steps = result.linear_solver == FairLinearSolver::sparse_cholesky,
           .max_cg_iterations = options.max_cg_iterations,
           .function_tolerance = options.function_tolerance},
          [&](const internal::BlockLmIteration& step) {
            result.history.push_back({.solve = solve,
                                      .iteration = step.iteration,
                                      .objective = 2.0 * step.cost,
                                      .is_accepted = step.is_accepted});
          });
      ++result.solves;
      result.iterations += lm.iterations;
      if (lm.failed) {
        result.warnings.push_back("fair_skew: solve " + std::to_string(result.solves) +
                                  " failed: the start turns a face over");
        break;
      }
      if (lm.initial_cost - lm.final_cost <= options.solve_tolerance * lm.initial_cost) break;
      continue;
    }
    solver_options.max_num_iterations = options.max_iterations - result.iterations;
    recorder.start_solve(result.solves);
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    ++result.solves;
    result.iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    if (summary.termination_type == ceres::FAILURE) {
      result.warnings.push_back("fair_skew: solve " + std::to_string(result.solves) +
                                " failed: " + summary.message);
      break;
    }
    if (summary.initial_cost - summary.final_cost <= options.solve_tolerance * summary.initial_cost)
      break;
  }

  if (options.on_surface) off_surface = project_where_possible();
  if (off_surface > 0)
    result.warnings.push_back(
        "fair_skew: " + std::to_string(off_surface) +
        " vertices left off the input surface: projecting them would turn faces over");

  result.surface.F = mesh.F;
  result.surface.V = (X / scale).rowwise() + centre;
  for (int v : result.pinned_vertices) result.surface.V.row(v) = mesh.V.row(v);

  Eigen::VectorXd deviation(vertex_count);
  tbb::parallel_for(
      tbb::blocked_range<int>(0, vertex_count, 256), [&](const tbb::blocked_range<int>& range) {
        for (int v = range.begin(); v < range.end(); ++v)
          deviation(v) = std::sqrt(surface.squared_distance(X.row(v).transpose())) / scale;
      });
  result.max_surface_deviation = deviation.maxCoeff();
  result.mean_surface_deviation = deviation.mean();

  const SkewEnergyResult after = skew_energy(result.surface, topology, energy_options);
  result.energy_after = after.total;
  result.face_error_after = after.face_error;
  result.ratio = result.energy_before > 0.0 ? result.energy_after / result.energy_before : 0.0;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace tessella
