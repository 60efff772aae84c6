#include "core/find_open_seams.h"

#include <gtest/gtest.h>

namespace tessella {
namespace {

// Two 2 × 1 strips of unit squares side by side along x = 2; `split` gives the right strip its
// own copies of the three vertices on x = 2, moved by `gap` in x: a crack two edges long.
Mesh two_strips(bool split, double gap = 0.0) {
  Mesh mesh;
  std::vector<Eigen::RowVector3d> v;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 5; ++c) v.push_back({double(c), double(r), 0.0});
  const auto at = [](int r, int c) { return 5 * r + c; };
  std::vector<int> copy(15, -1);
  if (split)
    for (int r = 0; r < 3; ++r) {
      copy[at(r, 2)] = static_cast<int>(v.size());
      v.push_back({2.0 + gap, double(r), 0.0});
    }
  std::vector<Eigen::RowVector3i> faces;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) {
      auto corner = [&](int rr, int cc) { return c >= 2 && copy[at(rr, cc)] >= 0 ? copy[at(rr, cc)] : at(rr, cc); };
      faces.push_back({corner(r, c), corner(r, c + 1), corner(r + 1, c + 1)});
      faces.push_back({corner(r, c), corner(r + 1, c + 1), corner(r + 1, c)});
    }
  mesh.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) mesh.V.row(static_cast<Eigen::Index>(i)) = v[i];
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = faces[i];
  return mesh;
}

TEST(FindOpenSeams, a_closed_seam_has_none) {
  const Mesh mesh = two_strips(false);
  EXPECT_EQ(find_open_seams(mesh, build_topology(mesh), 0.036).edge_count(), 0);
}

TEST(FindOpenSeams, an_unwelded_seam_is_found_on_both_sides) {
  const Mesh mesh = two_strips(true);
  const OpenSeams seams = find_open_seams(mesh, build_topology(mesh), 0.036);
  EXPECT_EQ(seams.edge_count(), 4);  // two edges on each side of x = 2
  EXPECT_NEAR(seams.widest_gap, 0.0, 1e-15);
}

TEST(FindOpenSeams, a_crack_narrower_than_the_gap_is_found_and_a_wider_opening_is_not) {
  const Mesh crack = two_strips(true, 0.01);
  const OpenSeams seams = find_open_seams(crack, build_topology(crack), 0.036);
  EXPECT_EQ(seams.edge_count(), 4);
  EXPECT_NEAR(seams.widest_gap, 0.01, 1e-12);
  const Mesh opening = two_strips(true, 0.1);
  EXPECT_EQ(find_open_seams(opening, build_topology(opening), 0.036).edge_count(), 0);
}

TEST(FindOpenSeams, the_opposite_sides_of_a_thin_strip_are_no_seam) {
  // One row of triangles 1 long and 0.02 wide: its long sides are 0.02 apart, within the gap,
  // but a seam must be longer than twice its gap.
  Mesh strip;
  strip.V.resize(6, 3);
  for (int i = 0; i < 3; ++i) {
    strip.V.row(i) << 0.01 * i, 0, 0;
    strip.V.row(3 + i) << 0.01 * i, 0.02, 0;
  }
  strip.F.resize(4, 3);
  strip.F << 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4;
  EXPECT_EQ(find_open_seams(strip, build_topology(strip), 0.036).edge_count(), 0);
}

}  // namespace
}  // namespace tessella
