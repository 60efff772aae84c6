#include "fabricate/installation_sequence.h"

#include <algorithm>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/topology.h"
#include "examples/examples.h"
#include "tests/support/fab_shapes.h"

namespace tessella {
namespace {

// The properties a site relies on, for any mesh: the sequence is a permutation; every panel but a
// component's first has a neighbour placed before it (contiguous growth); zones never decrease
// along the order, begin again at each component, are edge-connected, and hold at least half
// max_zone_panels panels (leftovers joined a neighbour; the one zone of a smaller component is the
// exception) and under 2 × max_zone_panels (a full zone and leftovers, each under half);
// is_closing says exactly that all three neighbours came earlier.
void expect_site_sequence(const Mesh& mesh, const InstallationSequence& s, int max_zone_panels) {
  const Topology topology = build_topology(mesh);
  const int face_count = static_cast<int>(mesh.F.rows());
  ASSERT_EQ(static_cast<int>(s.order.size()), face_count);
  std::vector<int> sorted = s.sequence;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < face_count; ++i) ASSERT_EQ(sorted[i], i + 1);
  const std::set<int> starts(s.start_faces.begin(), s.start_faces.end());
  std::vector<int> zone_size(face_count + 1, 0);
  for (int i = 0; i < face_count; ++i) {
    const int f = s.order[i];
    EXPECT_EQ(s.sequence[f], i + 1);
    int earlier = 0, neighbours = 0;
    for (int k = 0; k < 3; ++k) {
      const int g = topology.face_neighbours(f, k);
      if (g < 0) continue;
      ++neighbours;
      earlier += s.sequence[g] < s.sequence[f] ? 1 : 0;
    }
    if (starts.count(f)) {
      EXPECT_EQ(earlier, 0) << "a component's first panel is placed alone";
      if (i > 0) { EXPECT_GT(s.zone[f], s.zone[s.order[i - 1]]) << "a new component starts a new zone"; }
    } else {
      EXPECT_GT(earlier, 0) << "face " << f << " (sequence " << i + 1 << ") has no placed neighbour";
    }
    EXPECT_EQ(s.is_closing[f] != 0, neighbours == 3 && earlier == 3) << "face " << f;
    if (i > 0) { EXPECT_GE(s.zone[f], s.zone[s.order[i - 1]]); }
    ASSERT_GE(s.zone[f], 1);
    ASSERT_LE(s.zone[f], face_count);
    ++zone_size[s.zone[f]];
  }
  std::vector<int> component_of_zone(face_count + 1, -1), zones_of_component;
  for (int i = 0; i < face_count; ++i) {
    const int f = s.order[i];
    if (starts.count(f)) zones_of_component.push_back(0);
    if (component_of_zone[s.zone[f]] < 0) {
      component_of_zone[s.zone[f]] = static_cast<int>(zones_of_component.size()) - 1;
      ++zones_of_component.back();
    }
  }
  for (int z = 1; z <= face_count; ++z) {
    if (zone_size[z] == 0) continue;
    EXPECT_LT(zone_size[z], 2 * max_zone_panels) << "zone " << z;
    if (zones_of_component[component_of_zone[z]] > 1) { EXPECT_GE(2 * zone_size[z], max_zone_panels) << "zone " << z; }
    // Edge-connected: a walk over edges between the zone's panels reaches all of them.
    std::vector<int> members;
    for (int f = 0; f < face_count; ++f)
      if (s.zone[f] == z) members.push_back(f);
    std::vector<char> seen(face_count, 0);
    std::vector<int> stack{members[0]};
    seen[members[0]] = 1;
    int reached = 0;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      ++reached;
      for (int k = 0; k < 3; ++k) {
        const int g = topology.face_neighbours(f, k);
        if (g >= 0 && !seen[g] && s.zone[g] == z) seen[g] = 1, stack.push_back(g);
      }
    }
    EXPECT_EQ(reached, static_cast<int>(members.size())) << "zone " << z << " is not edge-connected";
  }
}

bool on_edge_at_height(const Mesh& mesh, const Topology& topology, int f, double z) {
  for (int k = 0; k < 3; ++k)
    if (topology.face_neighbours(f, k) < 0 && mesh.V(mesh.F(f, k), 2) == z &&
        mesh.V(mesh.F(f, (k + 1) % 3), 2) == z)
      return true;
  return false;
}

TEST(InstallationSequence, grows_contiguously_in_bounded_zones_on_every_example_shape) {
  for (const ExampleShape& shape : example_shapes()) {
    SCOPED_TRACE(shape.name);
    const Mesh mesh = shape.make();
    if (mesh.F.rows() > 20000) continue;  // keeps the unit run fast; the rule is the same
    for (const int zone_size : {1, 7, 100}) {
      const InstallationSequence s =
          installation_sequence(mesh, build_topology(mesh), {.max_zone_panels = zone_size});
      expect_site_sequence(mesh, s, zone_size);
    }
  }
}

// Issue 28: on a 12 × 12 grid (288 panels) in zones of 100 every zone holds at least 50 (a
// leftover joins a neighbour). A separate roof of 4 panels beside it is a component of its own:
// its one zone stays at 4, the only zone below half.
TEST(InstallationSequence, leftovers_join_a_neighbouring_zone_and_a_small_separate_roof_keeps_its_own) {
  const Panelization grid = testing::flat_equilateral_grid(12, 12);
  const Panelization small = testing::flat_equilateral_grid(2, 1);
  Mesh roof;
  const long nv = grid.surface.V.rows(), nf = grid.surface.F.rows();
  roof.V.resize(nv + small.surface.V.rows(), 3);
  roof.V << grid.surface.V, small.surface.V.rowwise() + Eigen::RowVector3d(100.0, 0.0, 0.0);
  roof.F.resize(nf + small.surface.F.rows(), 3);
  roof.F << grid.surface.F, small.surface.F.array() + static_cast<int>(nv);
  ASSERT_EQ(small.surface.F.rows(), 4);
  const InstallationSequence s = installation_sequence(roof, build_topology(roof), {.max_zone_panels = 100});
  expect_site_sequence(roof, s, 100);
  ASSERT_EQ(s.start_faces.size(), 2u);
  std::map<int, int> size_of_zone;
  for (int f = 0; f < static_cast<int>(roof.F.rows()); ++f) ++size_of_zone[s.zone[f]];
  int small_zones = 0;
  for (const auto& [zone, size] : size_of_zone) {
    if (2 * size >= 100) continue;
    ++small_zones;
    EXPECT_EQ(size, 4) << "zone " << zone;  // the separate roof's
  }
  EXPECT_EQ(small_zones, 1);
  for (int f = static_cast<int>(nf); f < static_cast<int>(roof.F.rows()); ++f)
    EXPECT_EQ(s.zone[f], s.zone[static_cast<int>(nf)]);  // the 4 panels share one zone
}

TEST(InstallationSequence, starts_on_the_lowest_edge_of_the_lowest_loop) {
  // A square tube of three rings, ring r at z = 2 − r, one ring tilted so that a single bottom
  // edge is the lowest: the first loop traced is the top one, so loop order must not decide.
  Mesh band;
  band.V.resize(12, 3);
  const double ring[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 4; ++i) band.V.row(4 * r + i) << ring[i][0], ring[i][1], 2.0 - r;
  band.V(8 + 2, 2) = 0.5, band.V(8 + 3, 2) = 0.5;  // bottom ring: edge 8–9 stays lowest at z = 0
  band.F.resize(16, 3);
  for (int r = 0, f = 0; r < 2; ++r)
    for (int i = 0; i < 4; ++i) {
      const int a = 4 * r + i, b = 4 * r + (i + 1) % 4, c = 4 * (r + 1) + (i + 1) % 4, d = 4 * (r + 1) + i;
      band.F.row(f++) << a, b, c;
      band.F.row(f++) << a, c, d;
    }
  const Topology topology = build_topology(band);
  ASSERT_EQ(topology.boundary_loops.size(), 2u);
  const InstallationSequence s = installation_sequence(band, topology);
  ASSERT_EQ(s.start_faces.size(), 1u);
  EXPECT_EQ(s.sequence[s.start_faces[0]], 1);
  EXPECT_TRUE(on_edge_at_height(band, topology, s.start_faces[0], 0.0));
  expect_site_sequence(band, s, 100);
}

TEST(InstallationSequence, a_flat_roof_closes_no_hole_at_the_end) {
  // Grown from one edge, the last panels are on the far boundary, not fitted between placed ones.
  const Panelization p = testing::flat_equilateral_grid(12, 12);
  const Topology topology = build_topology(p.surface);
  const InstallationSequence s = installation_sequence(p.surface, topology);
  expect_site_sequence(p.surface, s, 100);
  const int last = s.order.back();
  bool on_boundary = false;
  for (int k = 0; k < 3; ++k) on_boundary = on_boundary || topology.face_neighbours(last, k) < 0;
  EXPECT_TRUE(on_boundary);
  EXPECT_EQ(s.start_faces.size(), 1u);
}

TEST(InstallationSequence, a_closed_surface_starts_from_its_lowest_panel) {
  const Panelization p = testing::octahedron_panelization();
  const Topology topology = build_topology(p.surface);
  ASSERT_TRUE(topology.boundary_loops.empty());
  const InstallationSequence s = installation_sequence(p.surface, topology, {.max_zone_panels = 3});
  // Faces 4–7 share the lowest centroid z = −1/3; ties go to the lowest index.
  EXPECT_EQ(s.sequence[4], 1);
  expect_site_sequence(p.surface, s, 3);
}

TEST(InstallationSequence, refuses_an_empty_zone_size) {
  const Panelization p = testing::octahedron_panelization();
  EXPECT_THROW(installation_sequence(p.surface, build_topology(p.surface), {.max_zone_panels = 0}),
               InvalidInput);
}

}  // namespace
}  // namespace tessella
