// core/topology: the connectivity every stage shares, checked on meshes whose counts are known in
// closed form (a square grid, a closed octahedron) and on the two inputs it must refuse.
#include "core/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/errors.h"

namespace tessella {
namespace {

// n × n unit cells in the plane, each cut along the same diagonal, counter-clockwise from +z.
Mesh square_grid(int n) {
  Mesh mesh;
  mesh.V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.V.row(j * (n + 1) + i) << i, j, 0.0;
  mesh.F.resize(2 * n * n, 3);
  for (int j = 0, f = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      mesh.F.row(f++) << a, b, c;
      mesh.F.row(f++) << a, c, d;
    }
  return mesh;
}

Mesh octahedron() {
  Mesh mesh;
  mesh.V.resize(6, 3);
  mesh.V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  mesh.F.resize(8, 3);
  mesh.F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return mesh;
}

TEST(Topology, a_square_grid_has_the_counts_of_euler_and_one_boundary_loop) {
  const int n = 4;
  const Topology t = build_topology(square_grid(n));
  // E = V + F − χ with χ = 1 for a disc: 25 + 32 − 1.
  EXPECT_EQ(t.edge_count(), 56);
  int boundary_edges = 0;
  for (int e = 0; e < t.edge_count(); ++e) {
    EXPECT_LT(t.edges(e, 0), t.edges(e, 1)) << e;
    boundary_edges += t.is_boundary_edge(e);
  }
  EXPECT_EQ(boundary_edges, 4 * n);
  ASSERT_EQ(t.boundary_loops.size(), 1u);
  EXPECT_EQ(t.boundary_loops[0].size(), static_cast<size_t>(4 * n));
  // Consecutive loop vertices are joined by a boundary edge (the loop is in boundary order).
  const std::vector<int>& loop = t.boundary_loops[0];
  for (size_t k = 0; k < loop.size(); ++k) {
    const int a = std::min(loop[k], loop[(k + 1) % loop.size()]), b = std::max(loop[k], loop[(k + 1) % loop.size()]);
    bool found = false;
    for (int e = 0; e < t.edge_count() && !found; ++e)
      found = t.edges(e, 0) == a && t.edges(e, 1) == b && t.is_boundary_edge(e);
    EXPECT_TRUE(found) << a << "-" << b;
  }
  int boundary_vertices = 0;
  for (int v = 0; v < t.is_boundary_vertex.size(); ++v) boundary_vertices += t.is_boundary_vertex(v);
  EXPECT_EQ(boundary_vertices, 4 * n);
  EXPECT_EQ(t.valence(0), 3);       // corner on the cut diagonal
  EXPECT_EQ(t.valence(n), 2);       // the other corner
  EXPECT_EQ(t.valence(n + 2), 6);   // interior vertex
}

TEST(Topology, face_edges_and_neighbours_agree_with_the_faces) {
  const Mesh mesh = square_grid(3);
  const Topology t = build_topology(mesh);
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int e = t.face_edges(f, k);
      const std::set<int> ends = {mesh.F(f, k), mesh.F(f, (k + 1) % 3)};
      EXPECT_EQ(ends, (std::set<int>{t.edges(e, 0), t.edges(e, 1)})) << f << " " << k;
      const int g = t.face_neighbours(f, k);
      EXPECT_TRUE(t.edge_faces(e, 0) == f || t.edge_faces(e, 1) == f);
      if (t.is_boundary_edge(e)) {
        EXPECT_EQ(g, -1);
      } else {
        EXPECT_EQ(g, t.edge_faces(e, 0) == f ? t.edge_faces(e, 1) : t.edge_faces(e, 0));
      }
    }
}

TEST(Topology, a_closed_octahedron_has_no_boundary_and_valence_four) {
  const Topology t = build_topology(octahedron());
  EXPECT_EQ(t.edge_count(), 12);  // V − E + F = 2
  EXPECT_TRUE(t.boundary_loops.empty());
  for (int e = 0; e < t.edge_count(); ++e) EXPECT_FALSE(t.is_boundary_edge(e));
  for (int v = 0; v < 6; ++v) {
    EXPECT_EQ(t.valence(v), 4);
    EXPECT_FALSE(t.is_boundary_vertex(v));
  }
}

TEST(Topology, refuses_an_edge_with_three_faces) {
  Mesh mesh;
  mesh.V.resize(5, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  mesh.F.resize(3, 3);
  mesh.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(build_topology(mesh), InvalidInput);
}

TEST(Topology, refuses_two_faces_that_run_a_shared_edge_the_same_way) {
  Mesh mesh;
  mesh.V.resize(4, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0;
  mesh.F.resize(2, 3);
  mesh.F << 0, 1, 2, 0, 1, 3;  // both traverse 0 → 1
  EXPECT_THROW(build_topology(mesh), InvalidInput);
}

}  // namespace
}  // namespace tessella
