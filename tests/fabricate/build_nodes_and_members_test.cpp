#include "fabricate/build_nodes_and_members.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fabricate/build_package.h"
#include "tests/support/fab_shapes.h"

namespace tessella {
namespace {

TEST(BuildNodesAndMembers, octahedron_has_valence_four_nodes_and_equal_kinks) {
  const Package package = build_package(testing::octahedron_panelization(), {});
  ASSERT_EQ(package.nodes.size(), 6u);
  ASSERT_EQ(package.members.size(), 12u);
  for (const Node& node : package.nodes) {
    EXPECT_EQ(node.valence, 4);
    EXPECT_FALSE(node.is_boundary);
    EXPECT_EQ(node.panels.size(), 4u);
    EXPECT_EQ(node.members.size(), 4u);
  }
  // Octahedron dihedral angle acos(−1/3) = 109.47°: normals differ by 180° − that = 70.53°.
  const double kink = 180.0 - std::acos(-1.0 / 3.0) * 180.0 / std::numbers::pi;
  for (const Member& member : package.members) {
    EXPECT_NEAR(member.length, std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(member.dihedral_deg, kink, 1e-9);
    EXPECT_FALSE(member.is_boundary);
    EXPECT_EQ(member.member_type, "L01");
  }
}

TEST(BuildNodesAndMembers, flat_grid_members_have_no_kink_and_boundary_flags) {
  const Panelization p = testing::flat_staircase({2, 2}, {1.0, 1.0}, 1.0);
  const Package package = build_package(p, {.member_tolerance_mm = 1.0});
  int boundary = 0;
  for (const Member& member : package.members) {
    EXPECT_NEAR(member.dihedral_deg, 0.0, 1e-6);
    boundary += member.is_boundary;
  }
  EXPECT_EQ(boundary, 8);  // the 2 × 2 square's outline
  // Lengths 1 (12 sides) and √2 (4 diagonals): two member types, L01 the shorter.
  int short_type = 0, long_type = 0;
  for (const Member& member : package.members) {
    if (std::abs(member.length - 1.0) < 1e-12) short_type += member.member_type == "L01";
    if (std::abs(member.length - std::sqrt(2.0)) < 1e-12) long_type += member.member_type == "L02";
  }
  EXPECT_EQ(short_type, 12);
  EXPECT_EQ(long_type, 4);
  EXPECT_EQ(package.nodes[4].valence, 6);  // the centre vertex: 4 sides and 2 diagonals
  EXPECT_FALSE(package.nodes[4].is_boundary);
}

}  // namespace
}  // namespace tessella
