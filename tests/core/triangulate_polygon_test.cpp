#include "core/triangulate_polygon.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace tessella {
namespace {

using Polygon = std::vector<Eigen::Vector3d>;

Eigen::Vector3d newell_normal(const Polygon& p) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < p.size(); ++i) n += p[i].cross(p[(i + 1) % p.size()]);
  return n;
}

// A valid triangulation of a planar polygon: n − 2 triangles, each wound like the polygon (none
// flipped), whose areas sum to the polygon's (so none overlaps another), each corner used.
void expect_valid(const Polygon& p, const PolygonTriangulation& t) {
  ASSERT_EQ(t.problem, "");
  ASSERT_EQ(t.triangles.size(), p.size() - 2);
  const Eigen::Vector3d n = newell_normal(p);
  double area = 0.0;
  for (const auto& tri : t.triangles) {
    const Eigen::Vector3d m = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]);
    EXPECT_GT(m.dot(n), 0.0) << "a flipped triangle";
    area += m.norm() / 2;
  }
  EXPECT_NEAR(area, n.norm() / 2, 1e-12 * n.norm());
}

TEST(TriangulatePolygon, a_concave_L_started_at_a_corner_that_cannot_see_all_others_is_clipped_validly) {
  // The case: a fan from (2,1) flips the triangle (2,1),(1,1),(1,2).
  const Polygon l = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};
  expect_valid(l, triangulate_polygon(l));
}

TEST(TriangulatePolygon, a_star_with_five_reflex_corners_is_clipped_validly) {
  Polygon star;
  for (int k = 0; k < 10; ++k) {
    const double angle = k * M_PI / 5, radius = k % 2 ? 0.4 : 1.0;
    star.push_back({radius * std::cos(angle), radius * std::sin(angle), 0.0});
  }
  // Rotated out of the xy plane and moved: the best-fit plane is the polygon's own.
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& p : star) p = rotation * p + Eigen::Vector3d(10, -4, 7);
  expect_valid(star, triangulate_polygon(star));
}

TEST(TriangulatePolygon, a_corner_on_a_straight_edge_still_gives_positive_triangles) {
  const Polygon p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  expect_valid(p, triangulate_polygon(p));
}

TEST(TriangulatePolygon, a_non_planar_quad_is_split_along_its_better_diagonal_with_both_halves_facing_out) {
  // A long thin quad with one corner lifted: the short diagonal gives the better triangles.
  const Polygon quad = {{0, 0, 0}, {4, 0, 0}, {4, 1, 0.5}, {0, 1, 0}};
  const PolygonTriangulation t = triangulate_polygon(quad);
  ASSERT_EQ(t.problem, "");
  ASSERT_EQ(t.triangles.size(), 2u);
  const Eigen::Vector3d n = newell_normal(quad);
  for (const auto& tri : t.triangles)
    EXPECT_GT((quad[tri[1]] - quad[tri[0]]).cross(quad[tri[2]] - quad[tri[0]]).dot(n), 0.0);
  // Both diagonals give right triangles of legs 4 and 1 in plan; with the lift, the better one
  // (larger smallest angle) is chosen: compare with the other split explicitly.
  const auto min_angle = [&](int a, int b, int c) {
    const auto angle = [&](int o, int u, int v) {
      return std::acos((quad[u] - quad[o]).normalized().dot((quad[v] - quad[o]).normalized()));
    };
    return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
  };
  const double chosen = std::min(min_angle(t.triangles[0][0], t.triangles[0][1], t.triangles[0][2]),
                                 min_angle(t.triangles[1][0], t.triangles[1][1], t.triangles[1][2]));
  const double split_02 = std::min(min_angle(0, 1, 2), min_angle(0, 2, 3));
  const double split_13 = std::min(min_angle(1, 2, 3), min_angle(1, 3, 0));
  EXPECT_NEAR(chosen, std::max(split_02, split_13), 1e-12);
}

TEST(TriangulatePolygon, a_bow_tie_a_repeated_corner_and_a_line_are_refused) {
  EXPECT_NE(triangulate_polygon({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 2, 0}}).problem.find("crosses itself"),
            std::string::npos);
  EXPECT_NE(triangulate_polygon({{0, 0, 0}, {3, 0, 0}, {0, 2, 0}, {2, 2, 0}}).problem.find("crosses itself"),
            std::string::npos);  // an asymmetric bow tie has a vector area, and still crosses
  EXPECT_NE(triangulate_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 0, 0}}).problem.find("at one point"),
            std::string::npos);
  EXPECT_NE(triangulate_polygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}).problem.find("zero area"),
            std::string::npos);
}

}  // namespace
}  // namespace tessella
