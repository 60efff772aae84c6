// Feature curves: the boundary and the creases where the design folds (docs/design.md §3.3).
#include "optimize/internal/feature_curves.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

using internal::feature_curves;

// A folded plate: the grid bent along x = ridge_x into two planes of slope ±`slope` (a ridge whose
// faces' normals meet at 2·atan(slope)).
Mesh folded_plate(int n, double slope) {
  Mesh mesh = testing::square_grid(n, n, 1.0);
  const double ridge_x = n / 2;
  for (int v = 0; v < mesh.V.rows(); ++v) mesh.V(v, 2) = -slope * std::abs(mesh.V(v, 0) - ridge_x);
  return mesh;
}

bool contains(const std::vector<int>& sorted, int value) { return std::binary_search(sorted.begin(), sorted.end(), value); }

TEST(FeatureCurves, a_flat_grid_has_only_its_boundary_and_four_corners) {
  const Mesh grid = testing::square_grid(4, 3, 1.0);
  const Topology topology = build_topology(grid);
  const internal::FeatureCurves curves = feature_curves(grid, topology);
  EXPECT_EQ(curves.creases, 0);
  EXPECT_EQ(curves.edges.size(), 2u * (4 + 3));
  int boundary_vertices = 0;
  for (int v = 0; v < grid.V.rows(); ++v) boundary_vertices += topology.is_boundary_vertex(v) ? 1 : 0;
  EXPECT_EQ(static_cast<int>(curves.vertices.size()), boundary_vertices);
  EXPECT_EQ(curves.corners, (std::vector<int>{0, 4, 15, 19}));
}

TEST(FeatureCurves, a_ridge_is_a_crease_and_its_ends_on_the_boundary_are_corners) {
  const int n = 6;
  const Mesh plate = folded_plate(n, 1.0);  // normals 90° apart across the ridge
  const Topology topology = build_topology(plate);
  const internal::FeatureCurves curves = feature_curves(plate, topology, {.crease_angle_deg = 30.0});
  EXPECT_EQ(curves.creases, n);  // the ridge's n edges
  for (int j = 0; j <= n; ++j) {
    const int ridge_vertex = j * (n + 1) + n / 2;
    EXPECT_TRUE(contains(curves.vertices, ridge_vertex)) << ridge_vertex;
    // Where the ridge meets the boundary three curve edges meet: a corner; along it, none.
    EXPECT_EQ(contains(curves.corners, ridge_vertex), j == 0 || j == n) << ridge_vertex;
  }
  // A gentler fold than the crease angle is no crease.
  const Mesh gentle = folded_plate(n, std::tan(10.0 * M_PI / 180.0));  // 20° between the normals
  EXPECT_EQ(feature_curves(gentle, build_topology(gentle), {.crease_angle_deg = 30.0}).creases, 0);
  // 180°: creases off.
  EXPECT_EQ(feature_curves(plate, topology, {.crease_angle_deg = 180.0}).creases, 0);
}

TEST(FeatureCurves, a_short_line_of_steep_edges_is_a_sliver_not_a_crease) {
  const int n = 6;
  Mesh plate = folded_plate(n, 1.0);
  const Topology topology = build_topology(plate);
  // Only lines of at least min_crease_edges edges count: the ridge has n.
  EXPECT_EQ(feature_curves(plate, topology, {.min_crease_edges = n}).creases, n);
  EXPECT_EQ(feature_curves(plate, topology, {.min_crease_edges = n + 1}).creases, 0);
}

}  // namespace
}  // namespace tessella
