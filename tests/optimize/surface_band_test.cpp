// The surface band of the rationalize loop (optimize/internal/surface_band.h): the surface
// tolerance as a constraint. Distances are measured to the closest point of the input; sliding
// along the surface is free; corners of the boundary are pinned.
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
  const SurfaceBand band(grid, topology, oracle, {.half_width = 0.1});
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
  SurfaceBand band(grid, topology, oracle, {.half_width = half_width});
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
    if (v != interior) EXPECT_LE((V.row(v) - grid.V.row(v)).norm(), kRounding) << v;
  band.measure(V);
  EXPECT_LE(band.max_vertex_distance(), half_width + kRounding);
}

TEST(SurfaceBand, boundary_vertices_are_bounded_across_the_boundary_curve_and_corners_are_pinned) {
  const Mesh grid = testing::square_grid(4, 4, 1.0);
  const Topology topology = build_topology(grid);
  const SurfaceOracle oracle(grid, topology);
  const double half_width = 0.05;
  SurfaceBand band(grid, topology, oracle, {.half_width = half_width});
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
  SurfaceBand band(grid, topology, oracle, options);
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
