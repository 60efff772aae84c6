#include "core/weld_vertices.h"

#include <gtest/gtest.h>

#include "core/topology.h"

namespace tessella {
namespace {

// A 3 × 3 grid of unit squares' corners in z = 0, two triangles per square (8 faces).
Mesh grid() {
  Mesh mesh;
  mesh.V.resize(9, 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mesh.V.row(3 * r + c) << c, r, 0;
  mesh.F.resize(8, 3);
  int f = 0;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      const int a = 3 * r + c;
      mesh.F.row(f++) << a, a + 1, a + 4;
      mesh.F.row(f++) << a, a + 4, a + 3;
    }
  return mesh;
}

// The same faces with three vertices of their own each, as an OBJ soup lists them.
Mesh soup_of(const Mesh& mesh, double jiggle = 0.0) {
  Mesh soup;
  soup.V.resize(3 * mesh.F.rows(), 3);
  soup.F.resize(mesh.F.rows(), 3);
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      soup.V.row(3 * f + k) = mesh.V.row(mesh.F(f, k)) + Eigen::RowVector3d::Constant(jiggle * ((f + k) % 3 - 1));
      soup.F(f, k) = 3 * f + k;
    }
  return soup;
}

TEST(WeldVertices, a_triangle_soup_becomes_the_connected_mesh_it_was_cut_from) {
  const Mesh mesh = grid();
  const WeldResult welded = weld_vertices(soup_of(mesh), {.tolerance = 0.0});
  EXPECT_EQ(welded.mesh.V.rows(), 9);
  EXPECT_EQ(welded.merged_vertices, 24 - 9);
  // Same faces on the same points: every corner of every face is where it was.
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(welded.mesh.V.row(welded.mesh.F(f, k)), mesh.V.row(mesh.F(f, k)));
  // …and connected again: 16 edges, 8 of them interior (the soup had 24 boundary edges).
  const Topology topology = build_topology(welded.mesh);
  int interior = 0;
  for (int e = 0; e < topology.edge_count(); ++e) interior += topology.is_boundary_edge(e) ? 0 : 1;
  EXPECT_EQ(topology.edge_count(), 16);
  EXPECT_EQ(interior, 8);
}

TEST(WeldVertices, merges_within_the_tolerance_only_and_keeps_the_first_vertex_exactly) {
  const Mesh soup = soup_of(grid(), 1e-7);  // corners off by up to 1e-7·√3 per copy
  // Below the jiggle only exact copies merge (each vertex has copies at the same offset).
  const WeldResult tight = weld_vertices(soup, {.tolerance = 1e-9});
  EXPECT_GT(tight.mesh.V.rows(), 9);
  for (int v = 0; v < soup.V.rows(); ++v) EXPECT_EQ(tight.mesh.V.row(tight.new_index[v]), soup.V.row(v));
  const WeldResult welded = weld_vertices(soup, {.tolerance = 1e-6});  // above the 3.5e-7 spread
  EXPECT_EQ(welded.mesh.V.rows(), 9);
  for (int v = 0; v < soup.V.rows(); ++v) {
    EXPECT_LE((welded.mesh.V.row(welded.new_index[v]) - soup.V.row(v)).norm(), 1e-6);
  }
  EXPECT_EQ(welded.mesh.V.row(0), soup.V.row(0));  // the kept vertex is not averaged
}

TEST(WeldVertices, a_negative_tolerance_merges_nothing_and_unused_vertices_are_dropped) {
  Mesh mesh = grid();
  mesh.V.conservativeResize(11, 3);
  mesh.V.row(9) << 100, 100, 100;  // strays that would set a 173-unit diagonal
  mesh.V.row(10) << -100, -100, -100;
  const WeldResult kept = weld_vertices(soup_of(mesh), {.tolerance = -1});
  EXPECT_EQ(kept.merged_vertices, 0);
  EXPECT_EQ(kept.mesh.V.rows(), 24);
  const WeldResult dropped = weld_vertices(mesh, {.tolerance = 0.0});
  EXPECT_EQ(dropped.unreferenced_vertices, 2);
  EXPECT_EQ(dropped.new_index[9], -1);
  EXPECT_EQ(dropped.mesh.V.rows(), 9);
  EXPECT_NEAR(used_bounding_box_diagonal(mesh), std::sqrt(8.0), 1e-15);
  EXPECT_NEAR(bounding_box_diagonal(dropped.mesh), std::sqrt(8.0), 1e-15);
}

TEST(WeldVertices, a_mesh_with_nothing_to_weld_comes_back_unchanged) {
  const Mesh mesh = grid();
  const WeldResult welded = weld_vertices(mesh, {.tolerance = 1e-6 * std::sqrt(8.0)});
  EXPECT_EQ(welded.mesh.V, mesh.V);
  EXPECT_EQ(welded.mesh.F, mesh.F);
}

TEST(WeldVertices, chains_of_near_points_do_not_drift_together) {
  // Points 0.6 apart with tolerance 1: each joins the first kept point within 1, never a chain.
  Mesh line;
  line.V.resize(6, 3);
  for (int i = 0; i < 6; ++i) line.V.row(i) << 0.6 * i, 0, 0;
  line.F.resize(2, 3);
  line.F << 0, 1, 2, 3, 4, 5;
  const WeldResult welded = weld_vertices(line, {.tolerance = 1.0});
  for (int v = 0; v < 6; ++v)
    EXPECT_LE((welded.mesh.V.row(welded.new_index[v]) - line.V.row(v)).norm(), 1.0) << v;
  EXPECT_EQ(welded.mesh.V.rows(), 3);  // 0 takes 1; 2 is new and takes 3; 4 is new and takes 5
}

}  // namespace
}  // namespace tessella
