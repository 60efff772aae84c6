#include "optimize/fair_skew.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <Eigen/Geometry>

#include "core/errors.h"
#include "optimize/internal/boundary_corners.h"
#include "optimize/internal/fair_loop.h"
#include "optimize/internal/skew_edge_corners.h"
#include "optimize/internal/surface_oracle.h"

namespace tessella {
namespace {

using internal::FairTerms;
using internal::SurfaceOracle;
using internal::VertexMatrix;

void check_options(const Mesh& mesh, const Topology& topology, const FairSkewOptions& options) {
  if (topology.face_edges.rows() != mesh.F.rows() || topology.valence.size() != mesh.V.rows())
    throw InvalidInput("fair_skew: topology does not match the mesh");
  const auto check_finite = [](double value, const char* what) {
    if (!(value >= 0.0) || !std::isfinite(value))
      throw InvalidInput(std::string("fair_skew: ") + what + " must be a finite number >= 0");
  };
  check_finite(options.alpha, "alpha");
  check_finite(options.beta, "beta");
  check_finite(options.function_tolerance, "function tolerance");
  check_finite(options.face_turn_weight, "face-turn weight");
  check_finite(options.surface_tolerance, "surface tolerance");
  check_finite(options.band_weight, "band weight");
  if (options.max_iterations < 1)
    throw InvalidInput("fair_skew: max_iterations must be at least 1");
  if (options.max_solves < 1) throw InvalidInput("fair_skew: max_solves must be at least 1");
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

void for_each_vertex(int count, const std::function<void(int)>& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, count, 256), [&](const tbb::blocked_range<int>& range) {
    for (int v = range.begin(); v < range.end(); ++v) body(v);
  });
}

// Everything one call works on. Positions are in the working frame: centred on the bounding box
// and scaled to unit mean edge length. The skew energy is dimension-free per edge; measuring the
// proximity offsets in edge lengths too keeps α and β independent of the units and of the mesh
// resolution (in a unit-diagonal frame α = 50 lets the small triangles of a fine mesh stand up).
struct FairState {
  const Mesh& mesh;
  const Topology& topology;
  const FairSkewOptions& options;
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  double scale = 1.0;
  Mesh input{};  // the input in the working frame: the oracle's reference surface
  std::unique_ptr<SurfaceOracle> oracle{};
  VertexMatrix X{};
  std::vector<char> is_pinned{}, is_held_corner{};
  std::vector<int> foot_face{};              // per vertex: the last closest input face (a hint)
  // Per input boundary vertex: the boundary curve's unit tangent there (the mean of its two edges'
  // directions), the line a vertex whose closest boundary point is that vertex slides along: either
  // edge's own line would be an arbitrary choice between equidistant edges.
  std::vector<Eigen::Vector3d> boundary_tangent{};
  std::vector<Eigen::Vector3d> face_normals{};  // input, area-weighted: tells a face turned over
  FairTerms terms{};
  std::vector<Eigen::Matrix3d> projector{};   // per vertex: admissible moves in the next solve
  bool has_boundary_term = false;

  int vertex_count() const { return static_cast<int>(mesh.V.rows()); }
  bool is_boundary_anchor(int v) const { return has_boundary_term && topology.is_boundary_vertex(v); }
};

void set_up_frame(FairState& s, FairSkewResult& result) {
  result.diagonal = bounding_box_diagonal(s.mesh);
  if (!(result.diagonal > 0.0)) throw InvalidInput("fair_skew: mesh has a zero bounding box");
  const double mean_edge = internal::mean_edge_length(s.mesh, s.topology);
  if (!(mean_edge > 0.0)) throw InvalidInput("fair_skew: mesh has no edge of positive length");
  s.centre = 0.5 * (s.mesh.V.colwise().minCoeff() + s.mesh.V.colwise().maxCoeff());
  s.scale = 1.0 / mean_edge;
  s.input.F = s.mesh.F;
  s.input.V = (s.mesh.V.rowwise() - s.centre) * s.scale;
  s.X = s.input.V;
  s.oracle = std::make_unique<SurfaceOracle>(s.input, s.topology);
  s.foot_face.assign(s.vertex_count(), 0);
  for (int f = s.mesh.F.rows() - 1; f >= 0; --f)
    for (int k = 0; k < 3; ++k) s.foot_face[s.mesh.F(f, k)] = f;  // a face through each vertex
  s.boundary_tangent.assign(s.vertex_count(), Eigen::Vector3d::Zero());
  for (int e = 0; e < s.topology.edge_count(); ++e) {
    if (!s.topology.is_boundary_edge(e)) continue;
    const int a = s.topology.edges(e, 0), b = s.topology.edges(e, 1);
    const Eigen::Vector3d d = (s.input.V.row(b) - s.input.V.row(a)).transpose().normalized();
    for (int v : {a, b}) s.boundary_tangent[v] += s.boundary_tangent[v].dot(d) < 0.0 ? -d : d;
  }
  for (Eigen::Vector3d& t : s.boundary_tangent)
    if (t.norm() > 1e-12) t.normalize();
  s.face_normals.resize(s.mesh.F.rows());
  for (int f = 0; f < s.mesh.F.rows(); ++f)
    s.face_normals[f] = (s.X.row(s.mesh.F(f, 1)) - s.X.row(s.mesh.F(f, 0)))
                            .cross(s.X.row(s.mesh.F(f, 2)) - s.X.row(s.mesh.F(f, 0)))
                            .transpose();
}

void set_up_pins(FairState& s, FairSkewResult& result) {
  const FairSkewOptions& o = s.options;
  s.is_pinned.assign(s.vertex_count(), 0);
  for (int v : o.pinned_vertices) s.is_pinned[v] = 1;
  const std::vector<int> corners =
      o.pin_corners || o.hold_boundary_corners
          ? internal::boundary_corners(s.mesh, s.topology, o.corner_angle_deg)
          : std::vector<int>{};
  if (o.pin_corners)
    for (int v : corners) s.is_pinned[v] = 1;
  s.is_held_corner.assign(s.vertex_count(), 0);
  if (o.hold_boundary_corners)
    for (int v : corners) s.is_held_corner[v] = 1;
  for (int v = 0; v < s.vertex_count(); ++v)
    if (s.is_pinned[v]) result.pinned_vertices.push_back(v);
}

// The terms' fixed part: which edges, faces and vertices they join, the input orientations, weights.
void set_up_terms(FairState& s) {
  const FairSkewOptions& o = s.options;
  FairTerms& t = s.terms;
  t.mapping = o.mapping;
  t.parallelogram_length = 1.0;  // the mean edge length, in the working frame
  t.face_turn_weight = o.face_turn_weight;
  t.alpha = o.alpha;
  t.beta = o.beta;
  t.band_hold = 0.8 * o.surface_tolerance * s.scale;
  t.band_weight = o.surface_tolerance > 0.0 ? o.band_weight : 0.0;
  for (const internal::SkewEdgeCorners& c : internal::skew_edge_corners(s.mesh, s.topology)) {
    if (c.p < 0 || c.p == c.q || c.p == c.u || c.p == c.v || c.q == c.u || c.q == c.v) continue;
    const Eigen::Vector3d u = s.X.row(c.u), v = s.X.row(c.v), p = s.X.row(c.p), q = s.X.row(c.q);
    t.edges.push_back({.edge = static_cast<int>(t.edges.size()),
                       .vertex = {c.u, c.v, c.p, c.q},
                       .normal_p = (v - u).cross(p - u),
                       .normal_q = (v - u).cross(q - u)});
  }
  t.uses_rotation.assign(t.edges.size(), o.mapping == SkewMapping::rotation ? 1 : 0);
  for (int f = 0; f < s.mesh.F.rows() && o.face_turn_weight > 0.0; ++f) {
    const int a = s.mesh.F(f, 0), b = s.mesh.F(f, 1), c = s.mesh.F(f, 2);
    if (a == b || b == c || a == c || (s.is_pinned[a] && s.is_pinned[b] && s.is_pinned[c])) continue;
    t.faces.push_back({.vertex = {a, b, c}, .normal = s.face_normals[f].normalized()});
  }
  for (int v = 0; v < s.vertex_count(); ++v)
    if (!s.is_pinned[v] && s.topology.valence(v) > 0) t.anchored.push_back(v);
  t.anchors.assign(s.vertex_count(), {});
  s.has_boundary_term = o.beta > 0.0 && s.oracle->has_boundary();
  s.projector.assign(s.vertex_count(), Eigen::Matrix3d::Zero());
}

// Footpoints, offset projectors and boundary lines for the next solve, and each vertex's moves.
void refresh_anchors(FairState& s) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for_each_vertex(static_cast<int>(s.terms.anchored.size()), [&](int i) {
    const int v = s.terms.anchored[i];
    const Eigen::Vector3d x = s.X.row(v).transpose();
    internal::FairAnchor& anchor = s.terms.anchors[v];
    const SurfaceOracle::SurfacePoint foot = s.oracle->closest_point(x, s.foot_face[v]);
    s.foot_face[v] = foot.face;
    anchor.foot = foot.point;
    anchor.offset_projector = foot.normal * foot.normal.transpose();
    anchor.has_boundary_term = s.is_boundary_anchor(v);
    if (s.oracle->has_boundary()) {
      const SurfaceOracle::BoundaryPoint edge = s.oracle->closest_boundary_point(x);
      // An interior vertex whose closest input point is on the boundary has left the surface
      // across it: that offset counts in full, not only along the normal.
      if (!anchor.has_boundary_term && (edge.point - foot.point).norm() < 1e-9)
        anchor.offset_projector = I - edge.direction * edge.direction.transpose();
      const bool at_corner = edge.vertex >= 0 && s.is_held_corner[edge.vertex];
      anchor.boundary_origin = at_corner ? Eigen::Vector3d(s.input.V.row(edge.vertex).transpose()) : edge.point;
      anchor.boundary_direction = at_corner             ? Eigen::Vector3d::Zero()
                                  : edge.vertex >= 0 ? s.boundary_tangent[edge.vertex]
                                                     : edge.direction;
    }
    const Eigen::Vector3d& d = anchor.boundary_direction;
    s.projector[v] = !s.options.on_surface      ? I
                     : anchor.has_boundary_term ? Eigen::Matrix3d(d * d.transpose())
                                                : Eigen::Matrix3d(I - foot.normal * foot.normal.transpose());
  });
}

// The `min` mapping: per edge, whichever of rotation and reflection fits better now.
void choose_mappings(FairState& s) {
  if (s.options.mapping != SkewMapping::min) return;
  for_each_vertex(static_cast<int>(s.terms.edges.size()), [&](int k) {
    const std::array<int, 4>& c = s.terms.edges[k].vertex;
    const Eigen::Vector3d u = s.X.row(c[0]), v = s.X.row(c[1]), p = s.X.row(c[2]), q = s.X.row(c[3]);
    s.terms.uses_rotation[k] = internal::skew_edge_error(SkewMapping::rotation, u, v, p, q, 0.0) <
                                       internal::skew_edge_error(SkewMapping::reflection, u, v, p, q, 0.0)
                                   ? 1
                                   : 0;
  });
}

// Moves every free vertex to target(v, x), except the corners of faces that the move would turn
// over (a vertex near a thin part may find its closest point on the far sheet): those stay where
// they were, repeatedly until no face is turned (at worst all of them, which was a valid state).
// Returns the number of free vertices kept back.
int move_where_possible(FairState& s, const std::function<Eigen::Vector3d(int, const Eigen::Vector3d&)>& target) {
  const VertexMatrix before = s.X;
  for_each_vertex(static_cast<int>(s.terms.anchored.size()), [&](int i) {
    const int v = s.terms.anchored[i];
    s.X.row(v) = target(v, s.X.row(v).transpose()).transpose();
  });
  std::vector<char> is_kept(s.vertex_count(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (int f = 0; f < s.mesh.F.rows(); ++f) {
      const Eigen::Vector3d a = s.X.row(s.mesh.F(f, 0)), b = s.X.row(s.mesh.F(f, 1)), c = s.X.row(s.mesh.F(f, 2));
      if ((b - a).cross(c - a).dot(s.face_normals[f]) > 0.0) continue;
      for (int k = 0; k < 3; ++k) {
        const int v = s.mesh.F(f, k);
        if (is_kept[v]) continue;
        is_kept[v] = 1;
        s.X.row(v) = before.row(v);
        changed = true;
      }
    }
  }
  int kept = 0;
  for (int v : s.terms.anchored) kept += is_kept[v];
  return kept;
}

// On-surface mode: onto the input, boundary vertices onto the input boundary.
int project_onto_input(FairState& s) {
  return move_where_possible(s, [&](int v, const Eigen::Vector3d& x) {
    if (s.is_boundary_anchor(v)) return s.oracle->closest_boundary_point(x).point;
    return s.oracle->closest_point(x, s.foot_face[v]).point;
  });
}

// The surface tolerance, enforced: a vertex farther from the input moves onto the band's edge.
int clamp_into_band(FairState& s) {
  const double band = s.options.surface_tolerance * s.scale;
  return move_where_possible(s, [&](int v, const Eigen::Vector3d& x) {
    const Eigen::Vector3d p = s.oracle->closest_point(x, s.foot_face[v]).point;
    const double distance = (x - p).norm();
    return distance <= band ? x : Eigen::Vector3d(p + (0.999 * band / distance) * (x - p));
  });
}

void run_solves(FairState& s, const internal::FairSolver& solver, FairSkewResult& result) {
  const FairSkewOptions& o = s.options;
  const bool has_problem = !s.terms.edges.empty() || !s.terms.faces.empty() || !s.terms.anchored.empty();
  while (has_problem && result.solves < o.max_solves && result.iterations < o.max_iterations) {
    if (o.on_surface) project_onto_input(s);
    refresh_anchors(s);
    choose_mappings(s);
    const int solve = result.solves;
    const internal::FairSolveOutcome outcome = solver(
        {.terms = s.terms,
         .projector = s.projector,
         .max_iterations = o.max_iterations - result.iterations,
         .function_tolerance = o.function_tolerance,
         .exact_steps = result.linear_solver == FairLinearSolver::sparse_cholesky,
         .max_cg_iterations = o.max_cg_iterations},
        s.X, [&](const internal::BlockLmIteration& step) {
          result.history.push_back({.solve = solve,
                                    .iteration = step.iteration,
                                    .objective = 2.0 * step.cost,
                                    .is_accepted = step.is_accepted});
        });
    ++result.solves;
    result.iterations += outcome.iterations;
    if (outcome.failed) {
      result.warnings.push_back("fair_skew: solve " + std::to_string(result.solves) + " failed: " + outcome.message);
      break;
    }
    if (outcome.initial_cost - outcome.final_cost <= o.solve_tolerance * outcome.initial_cost) break;
  }
}

// Back to model units; deviations from the input, the energy after, the tolerance's verdict.
void finish(FairState& s, const SkewEnergyOptions& energy_options, FairSkewResult& result) {
  const FairSkewOptions& o = s.options;
  const int off_surface = o.on_surface ? project_onto_input(s) : 0;
  if (off_surface > 0)
    result.warnings.push_back("fair_skew: " + std::to_string(off_surface) +
                              " vertices left off the input surface: projecting them would turn faces over");
  const int outside = o.surface_tolerance > 0.0 ? clamp_into_band(s) : 0;
  result.surface.F = s.mesh.F;
  result.surface.V = (s.X / s.scale).rowwise() + s.centre;
  for (int v : result.pinned_vertices) result.surface.V.row(v) = s.mesh.V.row(v);

  Eigen::VectorXd deviation = Eigen::VectorXd::Zero(s.vertex_count());
  for_each_vertex(static_cast<int>(s.terms.anchored.size()), [&](int i) {
    const int v = s.terms.anchored[i];
    const Eigen::Vector3d x = s.X.row(v).transpose();
    deviation(v) = (s.oracle->closest_point(x, s.foot_face[v]).point - x).norm() / s.scale;
  });
  result.max_surface_deviation = deviation.maxCoeff();
  result.mean_surface_deviation = deviation.mean();
  result.surface_tolerance = o.surface_tolerance;
  result.met_surface_tolerance = o.surface_tolerance <= 0.0 || result.max_surface_deviation <= o.surface_tolerance;
  if (!result.met_surface_tolerance)
    result.warnings.push_back("fair_skew: " + std::to_string(outside) +
                              " vertices outside the surface tolerance: moving them back would turn faces over");

  const SkewEnergyResult after = skew_energy(result.surface, s.topology, energy_options);
  result.energy_after = after.total;
  result.face_error_after = after.face_error;
  result.ratio = result.energy_before > 0.0 ? result.energy_after / result.energy_before : 0.0;
}

// The solver of fair_skew(): internal::block_levenberg_marquardt on JᵀJ assembled in vertex blocks
// (the pattern is fixed by the terms, so it is built at the first solve and kept).
internal::FairSolver block_solver() {
  auto assembly = std::make_shared<std::unique_ptr<internal::FairAssembly>>();
  return [assembly](const internal::FairSolveRequest& request, VertexMatrix& X,
                    const std::function<void(const internal::BlockLmIteration&)>& record) {
    if (!*assembly)
      *assembly = std::make_unique<internal::FairAssembly>(request.terms, static_cast<int>(X.rows()));
    internal::FairAssembly& a = **assembly;
    const internal::BlockLmResult lm = internal::block_levenberg_marquardt(
        X, a.hessian(), request.projector,
        [&a](const VertexMatrix& x, double& cost, internal::BlockHessian* H, VertexMatrix* gradient) {
          return a.evaluate(x, cost, H, gradient);
        },
        {.max_iterations = request.max_iterations,
         .exact_steps = request.exact_steps,
         .max_cg_iterations = request.max_cg_iterations,
         .function_tolerance = request.function_tolerance},
        record);
    return internal::FairSolveOutcome{.iterations = lm.iterations,
                                      .initial_cost = lm.initial_cost,
                                      .final_cost = lm.final_cost,
                                      .failed = lm.failed,
                                      .message = lm.failed ? "the start turns a face over" : ""};
  };
}

}  // namespace

namespace internal {

FairSkewResult fair_skew_with(const Mesh& mesh, const Topology& topology, const FairSkewOptions& options,
                              const FairSolver& solver) {
  const auto start_time = std::chrono::steady_clock::now();
  check_options(mesh, topology, options);
  FairSkewResult result;
  FairState s{.mesh = mesh, .topology = topology, .options = options};
  set_up_frame(s, result);
  const SkewEnergyOptions energy_options{.mapping = options.mapping,
                                         .parallelogram_length = 1.0 / s.scale};
  const SkewEnergyResult before = skew_energy(mesh, topology, energy_options);
  result.energy_before = before.total;
  result.face_error_before = before.face_error;
  set_up_pins(s, result);
  set_up_terms(s);
  // A sparse Cholesky factorisation costs ~n² here (closed surfaces have long separators, and the
  // edge residuals couple each vertex with its 2-ring): a few block-Jacobi preconditioned CG
  // iterations per step are far cheaper and, this early in the descent, almost as good.
  result.linear_solver = options.linear_solver;
  if (result.linear_solver == FairLinearSolver::automatic)
    result.linear_solver = static_cast<int>(s.terms.anchored.size()) <= options.cholesky_vertex_limit
                               ? FairLinearSolver::sparse_cholesky
                               : FairLinearSolver::conjugate_gradients;
  run_solves(s, solver, result);
  finish(s, energy_options, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace internal

FairSkewResult fair_skew(const Mesh& mesh, const Topology& topology, const FairSkewOptions& options) {
  return internal::fair_skew_with(mesh, topology, options, block_solver());
}

}  // namespace tessella
