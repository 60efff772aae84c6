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

// A new layout of a design keeps the creases that lie on the design's curves and drops folds of
// its own: the band would otherwise drag their vertices onto the nearest line the architect drew.
TEST(FeatureCurves, a_layout_keeps_the_designs_creases_and_drops_folds_of_its_own) {
  const int n = 6;
  const Mesh plate = folded_plate(n, 1.0);
  const Topology topology = build_topology(plate);
  const internal::FeatureCurves design_curves = feature_curves(plate, topology, {.crease_angle_deg = 30.0});
  const internal::SurfaceOracle design(plate, topology, &design_curves.edges);
  // The design laid out as itself: every crease is on the design's ridge.
  const internal::FeatureCurves same = internal::feature_curves_on(plate, topology, {.crease_angle_deg = 30.0}, design);
  EXPECT_EQ(same.creases, n);
  EXPECT_EQ(same.edges, design_curves.edges);
  EXPECT_EQ(same.corners, design_curves.corners);
  // A flat design, and a layout folded along its middle column 0.4 above it: a fold of the layout
  // only, whose edges have at most one end (on the boundary) on the design's curves.
  const Mesh flat = testing::square_grid(n, n, 1.0);
  const internal::FeatureCurves flat_curves = feature_curves(flat, topology);
  const internal::SurfaceOracle flat_design(flat, topology, &flat_curves.edges);
  Mesh tent = flat;
  for (int j = 1; j < n; ++j) tent.V(j * (n + 1) + n / 2, 2) = 0.4 * n;
  ASSERT_GT(feature_curves(tent, topology, {.crease_angle_deg = 30.0}).creases, 0);  // it folds more than 30°
  const internal::FeatureCurves on_flat = internal::feature_curves_on(tent, topology, {.crease_angle_deg = 30.0}, flat_design);
  EXPECT_EQ(on_flat.creases, 0);
  EXPECT_EQ(on_flat.edges, flat_curves.edges);  // the boundary alone
}

}  // namespace
}  // namespace tessella
