#include "optimize/fair_skew.h"
#include "optimize/internal/fair_reference.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/topology.h"
#include "tests/support/skew_shapes.h"

namespace tessella {
namespace {

using testing::height_grid;

Mesh bump_patch(unsigned seed = 4) {
  return height_grid({.cells = 9, .jitter = 0.4, .seed = seed, .height = [](double x, double y) {
                        return 0.8 * std::exp(-1.5 * (x * x + y * y));
                      }});
}

Mesh saddle_patch() {
  return height_grid({.cells = 8, .jitter = 0.4, .seed = 9, .height = [](double x, double y) {
                        return 0.3 * (x * x - y * y);
                      }});
}

FairSkewResult fair(const Mesh& mesh, const FairSkewOptions& options = {}) {
  return fair_skew(mesh, build_topology(mesh), options);
}

TEST(FairSkew, lowers_the_skew_energy_and_keeps_the_topology) {
  const Mesh mesh = bump_patch();
  const FairSkewResult result = fair(mesh);
  ASSERT_GT(result.energy_before, 1.0);
  EXPECT_LT(result.ratio, 0.2);
  EXPECT_NEAR(result.ratio, result.energy_after / result.energy_before, 1e-15);
  EXPECT_TRUE((result.surface.F.array() == mesh.F.array()).all());
  EXPECT_EQ(result.surface.V.rows(), mesh.V.rows());
  EXPECT_GE(result.iterations, 1);
  EXPECT_GE(result.solves, 1);
  ASSERT_EQ(result.face_error_before.size(), mesh.F.rows());
  ASSERT_EQ(result.face_error_after.size(), mesh.F.rows());
  EXPECT_NEAR(result.face_error_before.sum(), 2.0 * result.energy_before,
              1e-10 * result.energy_before);
  EXPECT_NEAR(result.face_error_after.sum(), 2.0 * result.energy_after,
              1e-10 * result.energy_before);
  const SkewEnergyResult recomputed = skew_energy(result.surface, build_topology(result.surface));
  EXPECT_NEAR(recomputed.total, result.energy_after, 1e-12 * result.energy_before);
}

TEST(FairSkew, objective_never_rises_across_accepted_steps) {
  for (SkewMapping mapping : {SkewMapping::min, SkewMapping::reflection, SkewMapping::rotation,
                              SkewMapping::parallelogram}) {
    const FairSkewResult result = fair(saddle_patch(), {.mapping = mapping});
    ASSERT_FALSE(result.history.empty());
    int accepted = 0;
    double last = 0.0;
    for (size_t i = 0; i < result.history.size(); ++i) {
      const FairSkewStep& step = result.history[i];
      if (step.iteration == 0) {
        last = step.objective;  // a new solve: footpoints and mappings were refreshed
        continue;
      }
      if (!step.is_accepted) continue;
      ++accepted;
      // Ceres reports the cost after each accepted step; relative rounding of the cost sum only.
      EXPECT_LE(step.objective, last * (1.0 + 1e-12))
          << "solve " << step.solve << " iteration " << step.iteration;
      last = step.objective;
    }
    EXPECT_GT(accepted, 0);
    EXPECT_LT(result.ratio, 1.0) << static_cast<int>(mapping);
  }
}

TEST(FairSkew, pinned_vertices_do_not_move) {
  const Mesh mesh = bump_patch(6);
  const std::vector<int> pins = {0, 17, 33, 50, 64, 99};
  const FairSkewResult result = fair(mesh, {.pinned_vertices = {64, 17, 0, 33, 50, 99, 17}});
  EXPECT_EQ(result.pinned_vertices, pins);
  for (int v : pins) EXPECT_EQ(result.surface.V.row(v), mesh.V.row(v)) << v;
  // The others do move.
  EXPECT_GT((result.surface.V - mesh.V).rowwise().norm().maxCoeff(), 1e-3);
}

TEST(FairSkew, pinned_corners_are_the_four_corners_of_a_square_patch) {
  const Mesh mesh = bump_patch(7);
  const FairSkewResult result = fair(mesh, {.pin_corners = true});
  const int n = 10;  // vertices per side
  EXPECT_EQ(result.pinned_vertices, (std::vector<int>{0, n - 1, n * (n - 1), n * n - 1}));
  for (int v : result.pinned_vertices) EXPECT_EQ(result.surface.V.row(v), mesh.V.row(v));
}

TEST(FairSkew, reported_surface_deviation_bounds_every_vertex) {
  const Mesh mesh = bump_patch(8);
  const FairSkewResult result = fair(mesh);
  const double diagonal = bounding_box_diagonal(mesh);
  EXPECT_NEAR(result.diagonal, diagonal, 1e-15 * diagonal);
  double max = 0.0, sum = 0.0;
  for (int v = 0; v < mesh.V.rows(); ++v) {
    const double distance =
        testing::brute_force_distance(mesh, result.surface.V.row(v).transpose());
    max = std::max(max, distance);
    sum += distance;
  }
  // AABB tree and brute force find the same closest point; they differ by rounding only.
  const double rounding = 1e-12 * diagonal;
  EXPECT_LE(max, result.max_surface_deviation + rounding);
  EXPECT_NEAR(max, result.max_surface_deviation, rounding);
  EXPECT_NEAR(sum / mesh.V.rows(), result.mean_surface_deviation, rounding);
  EXPECT_GT(result.max_surface_deviation, 0.0);              // vertices left the input surface ...
  EXPECT_LT(result.max_surface_deviation, 0.02 * diagonal);  // ... but stayed near it
}

TEST(FairSkew, on_surface_puts_every_vertex_on_the_input) {
  const Mesh mesh = bump_patch(9);
  const FairSkewResult result = fair(mesh, {.on_surface = true});
  const double diagonal = bounding_box_diagonal(mesh);
  EXPECT_LT(result.max_surface_deviation, 1e-12 * diagonal);
  for (int v = 0; v < mesh.V.rows(); v += 7)
    EXPECT_LT(testing::brute_force_distance(mesh, result.surface.V.row(v).transpose()),
              1e-12 * diagonal);
  EXPECT_LT(result.ratio, 0.5);
}

TEST(FairSkew, result_does_not_depend_on_units) {
  const Mesh mesh = bump_patch(10);
  // A power-of-two scale commutes with every rounding: the same iterations, bit for bit.
  const Mesh scaled =
      testing::moved(mesh, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 1024.0);
  const FairSkewResult a = fair(mesh), b = fair(scaled);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.ratio, b.ratio);
  EXPECT_TRUE((b.surface.V.array() == 1024.0 * a.surface.V.array()).all());
  EXPECT_EQ(b.max_surface_deviation, 1024.0 * a.max_surface_deviation);
  // Metres to millimetres and a shift: rounding differs, and a non-convex descent amplifies it
  // (an edge whose two mappings are nearly tied may choose differently), so only close.
  const Mesh millimetres =
      testing::moved(mesh, Eigen::Matrix3d::Identity(), {2500.0, -400.0, 30.0}, 1000.0);
  const FairSkewResult c = fair(millimetres);
  EXPECT_NEAR(c.ratio, a.ratio, 0.1 * a.ratio);
  EXPECT_NEAR(c.max_surface_deviation, 1000.0 * a.max_surface_deviation,
              0.25 * c.max_surface_deviation);
}

TEST(FairSkew, is_deterministic) {
  const Mesh mesh = bump_patch(11);
  const FairSkewResult a = fair(mesh), b = fair(mesh);
  EXPECT_TRUE((a.surface.V.array() == b.surface.V.array()).all());
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(FairSkew, result_does_not_depend_on_the_thread_count) {
  // 1600 vertices: the per-vertex footpoint loops split into several TBB tasks.
  const Mesh torus = testing::jittered_torus(40, 40, 2.0, 0.7, 0.3, 8);
  const Topology topology = build_topology(torus);
  FairSkewResult one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = fair_skew(torus, topology, {.on_surface = true, .max_iterations = 20});
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = fair_skew(torus, topology, {.on_surface = true, .max_iterations = 20});
  }
  EXPECT_TRUE((one.surface.V.array() == two.surface.V.array()).all());
  EXPECT_EQ(one.energy_after, two.energy_after);
  EXPECT_EQ(one.iterations, two.iterations);
}

TEST(FairSkew, closed_surface_improves_freely_and_on_the_surface) {
  const Mesh torus = testing::jittered_torus(24, 12, 2.0, 0.7, 0.3, 5);
  const Topology topology = build_topology(torus);
  ASSERT_TRUE(topology.boundary_loops.empty());
  const FairSkewResult free = fair_skew(torus, topology);
  EXPECT_LT(free.ratio, 0.1);
  // Vertices may leave the surface a little (α = 50 per squared mean edge length), never far.
  EXPECT_LT(free.max_surface_deviation, 0.02 * free.diagonal);
  const FairSkewResult on_surface = fair_skew(torus, topology, {.on_surface = true});
  EXPECT_LT(on_surface.ratio, 0.1);
  EXPECT_LT(on_surface.max_surface_deviation, 1e-12 * on_surface.diagonal);
}

TEST(FairSkew, every_linear_solver_descends_and_automatic_follows_the_vertex_limit) {
  const Mesh mesh = saddle_patch();
  const FairSkewResult automatic = fair(mesh);
  EXPECT_EQ(automatic.linear_solver, FairLinearSolver::conjugate_gradients);
  const FairSkewResult cg = fair(mesh, {.linear_solver = FairLinearSolver::conjugate_gradients});
  EXPECT_TRUE((automatic.surface.V.array() == cg.surface.V.array()).all());
  const FairSkewResult cholesky = fair(mesh, {.linear_solver = FairLinearSolver::sparse_cholesky});
  const FairSkewResult ceres = internal::fair_skew_reference(mesh, build_topology(mesh));
  EXPECT_EQ(cholesky.linear_solver, FairLinearSolver::sparse_cholesky);
  EXPECT_EQ(ceres.linear_solver, FairLinearSolver::sparse_cholesky);
  // Exact and inexact steps reach neighbouring minima, not the same one.
  for (const FairSkewResult* r : {&cg, &cholesky, &ceres}) EXPECT_LT(r->ratio, 0.3);
  // Our exact path and Ceres' take the same steps up to rounding of different factorisations.
  EXPECT_NEAR(cholesky.ratio, ceres.ratio, 0.1 * ceres.ratio);
  const FairSkewResult factorised = fair(mesh, {.cholesky_vertex_limit = 81});  // 81 free vertices
  EXPECT_EQ(factorised.linear_solver, FairLinearSolver::sparse_cholesky);
  EXPECT_TRUE((factorised.surface.V.array() == cholesky.surface.V.array()).all());
  const FairSkewResult too_many = fair(mesh, {.cholesky_vertex_limit = 80});
  EXPECT_EQ(too_many.linear_solver, FairLinearSolver::conjugate_gradients);
}

// The conjugate-gradient path (internal::block_levenberg_marquardt): the same guarantees as the
// Ceres path — monotone accepted steps, exact pins, on-surface vertices, determinism.
TEST(FairSkew, block_solver_path_keeps_every_guarantee) {
  constexpr FairLinearSolver cg = FairLinearSolver::conjugate_gradients;
  for (SkewMapping mapping : {SkewMapping::min, SkewMapping::reflection, SkewMapping::rotation,
                              SkewMapping::parallelogram}) {
    const FairSkewResult result = fair(saddle_patch(), {.mapping = mapping, .linear_solver = cg});
    EXPECT_EQ(result.linear_solver, cg);
    double last = 0.0;
    int accepted = 0;
    for (const FairSkewStep& step : result.history) {
      if (step.iteration == 0) {
        last = step.objective;
        continue;
      }
      if (!step.is_accepted) continue;
      ++accepted;
      EXPECT_LE(step.objective, last * (1.0 + 1e-12)) << static_cast<int>(mapping);
      last = step.objective;
    }
    EXPECT_GT(accepted, 0);
    EXPECT_LT(result.ratio, mapping == SkewMapping::parallelogram ? 1.0 : 0.3)
        << static_cast<int>(mapping);
  }
  const Mesh mesh = bump_patch(6);
  const FairSkewResult pinned =
      fair(mesh, {.pinned_vertices = {0, 17, 33, 50}, .linear_solver = cg});
  for (int v : {0, 17, 33, 50}) EXPECT_EQ(pinned.surface.V.row(v), mesh.V.row(v)) << v;
  EXPECT_GT((pinned.surface.V - mesh.V).rowwise().norm().maxCoeff(), 1e-3);
  const FairSkewResult on_surface = fair(mesh, {.on_surface = true, .linear_solver = cg});
  EXPECT_LT(on_surface.max_surface_deviation, 1e-12 * on_surface.diagonal);
  EXPECT_LT(on_surface.ratio, 0.5);
  const FairSkewResult again = fair(mesh, {.on_surface = true, .linear_solver = cg});
  EXPECT_TRUE((again.surface.V.array() == on_surface.surface.V.array()).all());
  EXPECT_EQ(again.iterations, on_surface.iterations);
  const FairSkewResult budget = fair(mesh, {.max_iterations = 3, .linear_solver = cg});
  EXPECT_LE(budget.iterations, 3);
  EXPECT_LT(budget.ratio, 1.0);
}

// The Ceres reference path keeps the same guarantees (it is no longer the default).
TEST(FairSkew, ceres_reference_path_keeps_pins_and_the_surface) {
  const Mesh mesh = bump_patch(6);
  const Topology topology = build_topology(mesh);
  const FairSkewResult pinned =
      internal::fair_skew_reference(mesh, topology, {.pinned_vertices = {0, 17, 33, 50}});
  for (int v : {0, 17, 33, 50}) EXPECT_EQ(pinned.surface.V.row(v), mesh.V.row(v)) << v;
  EXPECT_LT(pinned.ratio, 0.3);
  const FairSkewResult on_surface = internal::fair_skew_reference(mesh, topology, {.on_surface = true});
  EXPECT_LT(on_surface.max_surface_deviation, 1e-12 * on_surface.diagonal);
  EXPECT_LT(on_surface.ratio, 0.5);
  double last = 0.0;
  for (const FairSkewStep& step : on_surface.history) {
    if (step.iteration == 0) last = step.objective;
    if (step.iteration == 0 || !step.is_accepted) continue;
    EXPECT_LE(step.objective, last * (1.0 + 1e-12));
    last = step.objective;
  }
}

TEST(FairSkew, iteration_budget_is_respected) {
  const FairSkewResult result = fair(bump_patch(), {.max_iterations = 3});
  EXPECT_LE(result.iterations, 3);
  EXPECT_LT(result.ratio, 1.0);
}

TEST(FairSkew, refuses_bad_options) {
  const Mesh mesh = bump_patch();
  EXPECT_THROW(fair(mesh, {.pinned_vertices = {static_cast<int>(mesh.V.rows())}}), InvalidInput);
  EXPECT_THROW(fair(mesh, {.pinned_vertices = {-1}}), InvalidInput);
  EXPECT_THROW(fair(mesh, {.alpha = -1.0}), InvalidInput);
  EXPECT_THROW(fair(mesh, {.beta = NAN}), InvalidInput);
  EXPECT_THROW(fair(mesh, {.max_iterations = 0}), InvalidInput);
  EXPECT_THROW(fair(mesh, {.function_tolerance = -1e-3}), InvalidInput);
  EXPECT_THROW(fair(mesh, {.face_turn_weight = INFINITY}), InvalidInput);
  EXPECT_THROW(fair(mesh, {.pin_corners = true, .corner_angle_deg = 180.0}), InvalidInput);
}

}  // namespace
}  // namespace tessella
