// The surface band of the rationalize loop (optimize/internal/surface_band.h): the surface
// tolerance as a constraint. Distances are measured to the closest point of the input; sliding
// along the surface is free; corners of the boundary are pinned.
#include <cmath>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "optimize/internal/surface_band.h"
#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

using internal::SurfaceBand;
using internal::SurfaceOracle;

constexpr double kRounding = 1e-12;  // unit-size grid: closest points are exact up to rounding

TEST(SurfaceBand, the_corners_of_a_rectangular_outline_are_found_and_only_they) {
  const Mesh grid = testing::square_grid(4, 3, 1.0);
  const Topology topology = build_topology(grid);
  const SurfaceOracle oracle(grid, topology);
  const SurfaceBand band(grid, internal::feature_curves(grid, topology), oracle, {.half_width = 0.1});
  ASSERT_EQ(band.corners().size(), 4u);
  for (int v : band.corners()) {
    const Eigen::RowVector3d p = grid.V.row(v);
    EXPECT_TRUE((p.x() == 0 || p.x() == 4) && (p.y() == 0 || p.y() == 3)) << p;
  }
}

TEST(SurfaceBand, projection_puts_vertices_beyond_the_band_on_its_edge_and_leaves_the_others) {
  const Mesh grid = testing::square_grid(4, 4, 1.0);
  const Topology topology = build_topology(grid);
  const SurfaceOracle oracle(grid, topology);
  const double half_width = 0.05;
  SurfaceBand band(grid, internal::feature_curves(grid, topology), oracle, {.half_width = half_width});
  Eigen::MatrixX3d V = grid.V;
  int interior = -1;
  for (int v = 0; v < V.rows(); ++v)
    if (!topology.is_boundary_vertex(v) && interior < 0) interior = v;
  ASSERT_GE(interior, 0);
  V(interior, 2) = 0.3;      // far above the plane
  V(interior, 0) += 0.2;     // and slid along it: sliding is free
  const Eigen::RowVector3d slid = V.row(interior);
  band.project(V);
  EXPECT_NEAR(V(interior, 2), half_width, kRounding);  // back on the band's edge, straight down
  EXPECT_NEAR(V(interior, 0), slid.x(), kRounding);    // the slide kept
  for (int v = 0; v < V.rows(); ++v)
    if (v != interior) { EXPECT_LE((V.row(v) - grid.V.row(v)).norm(), kRounding) << v; }
  band.measure(V);
  EXPECT_LE(band.max_vertex_distance(), half_width + kRounding);
}

TEST(SurfaceBand, boundary_vertices_are_bounded_across_the_boundary_curve_and_corners_are_pinned) {
  const Mesh grid = testing::square_grid(4, 4, 1.0);
  const Topology topology = build_topology(grid);
  const SurfaceOracle oracle(grid, topology);
  const double half_width = 0.05;
  SurfaceBand band(grid, internal::feature_curves(grid, topology), oracle, {.half_width = half_width});
  Eigen::MatrixX3d V = grid.V;
  int edge_vertex = -1;  // on the side y = 0, not a corner
  for (int v = 0; v < V.rows(); ++v)
    if (V(v, 1) == 0 && V(v, 0) == 2) edge_vertex = v;
  ASSERT_GE(edge_vertex, 0);
  V(edge_vertex, 1) = -0.4;  // pushed out of the outline, in the plane
  V(edge_vertex, 0) = 2.3;   // and slid along the side
  const int corner = band.corners().front();
  V.row(corner) += Eigen::RowVector3d(0.2, -0.1, 0.3);
  band.project(V);
  EXPECT_NEAR(V(edge_vertex, 1), -half_width, kRounding);
  EXPECT_NEAR(V(edge_vertex, 0), 2.3, kRounding);
  EXPECT_LE((V.row(corner) - grid.V.row(corner)).norm(), kRounding);
}

TEST(SurfaceBand, only_vertices_at_the_held_share_of_the_band_are_held_and_the_excess_is_their_energy) {
  const Mesh grid = testing::square_grid(4, 4, 1.0);
  const Topology topology = build_topology(grid);
  const SurfaceOracle oracle(grid, topology);
  const internal::SurfaceBandOptions options{.half_width = 0.1, .hold_share = 0.5, .hold_weight = 100.0};
  SurfaceBand band(grid, internal::feature_curves(grid, topology), oracle, options);
  Eigen::MatrixX3d V = grid.V;
  std::vector<int> interior;
  for (int v = 0; v < V.rows(); ++v)
    if (!topology.is_boundary_vertex(v)) interior.push_back(v);
  ASSERT_GE(interior.size(), 2u);
  V(interior[0], 2) = 0.08;  // beyond the held share (0.05) by 0.03
  V(interior[1], 2) = 0.02;  // inside it: free
  band.measure(V);
  std::vector<internal::PoissonSystem::Terms::Hold> holds;
  Eigen::MatrixX3d points, directions;
  std::vector<double> weights;
  band.terms(0.01, holds, points, directions, weights);
  int held = 0;
  for (const auto& hold : holds) {
    if (hold.normal_weight == 0) continue;  // corner pins
    ++held;
    EXPECT_EQ(hold.vertex, interior[0]);
    EXPECT_NEAR(hold.point.z(), 0.05, kRounding);  // held at the share, on the side it left
    EXPECT_NEAR(std::abs(hold.normal.z()), 1.0, kRounding);
  }
  EXPECT_EQ(held, 1);
  EXPECT_NEAR(band.excess_energy(), 100.0 * 0.03 * 0.03, 1e-12);
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

TEST(SurfaceBandSlides, are_free_until_a_face_folds_then_every_vertex_stays_near_its_input_position) {
  const Mesh grid = testing::square_grid(4, 4, 1.0);
  const Topology topology = build_topology(grid);
  const internal::SurfaceOracle oracle(grid, topology);
  internal::SurfaceBand band(grid, internal::feature_curves(grid, topology), oracle,
                             {.half_width = 0.1, .fold_share = 0.1, .slide_share = 0.5});
  const int u = 6, w = 18;  // interior vertices (x, y) = (1, 1) and (3, 3)
  Eigen::MatrixX3d V = grid.V;
  V(u, 0) += 0.4;  // a slide that folds nothing
  V(w, 0) += 0.45;
  band.project(V);
  EXPECT_NEAR(V(u, 0) - grid.V(u, 0), 0.4, 1e-12);
  EXPECT_NEAR(V(w, 0) - grid.V(w, 0), 0.45, 1e-12);
  V(w, 0) = grid.V(w, 0) + 1.5;  // past its neighbour at x = 4: its faces turn over
  band.project(V);
  // Now every vertex is limited to half the mean length of its input edges from its input
  // position: an interior vertex has four edges of 1 and two diagonals of √2.
  const double limit = 0.5 * (4.0 + 2.0 * std::sqrt(2.0)) / 6.0;
  EXPECT_NEAR((V.row(w) - grid.V.row(w)).norm(), limit, 1e-12);
  EXPECT_NEAR(V(u, 0) - grid.V(u, 0), 0.4, 1e-12);
  for (int v = 0; v < V.rows(); ++v) EXPECT_LE((V.row(v) - grid.V.row(v)).norm(), limit + 1e-12) << v;
}

}  // namespace
}  // namespace tessella
