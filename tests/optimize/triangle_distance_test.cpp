#include "optimize/triangle_distance.h"
#include "optimize/internal/triangle_distance_kabsch.h"

#include <gtest/gtest.h>

#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

using testing::mirrored;
using testing::random_rotation;
using testing::random_triangle;
using testing::rigidly_moved;

// Corners are O(1); rounding in the closed forms leaves ~1e-15 per coordinate.
constexpr double kZero = 1e-20;
constexpr double kRelative = 1e-9;

const std::array<std::array<int, 3>, 6> kAllOrders{{{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};

TEST(TriangleDistance, congruent_triangles_are_at_zero_distance_under_any_motion_and_order) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d p = random_triangle(rng);
    for (const auto& order : kAllOrders) {
      const Eigen::Matrix3d q = rigidly_moved(p, random_rotation(trial + 100), {3.0, -1.0, 2.0}, order);
      EXPECT_NEAR(triangle_distance(p, q).squared_distance, 0.0, 1e-18);
      EXPECT_NEAR(internal::triangle_distance_kabsch(p, q).squared_distance, 0.0, 1e-18);
    }
  }
}

TEST(TriangleDistance, fit_reproduces_the_target_corners) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d p = random_triangle(rng), q = random_triangle(rng);
    const TriangleFit fit = triangle_distance(p, q);
    EXPECT_NEAR(fit.rotation.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((fit.rotation.transpose() * fit.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    double sum = 0.0;
    for (int l = 0; l < 3; ++l)
      sum += (fit.rotation * p.row(fit.correspondence[l]).transpose() + fit.translation - q.row(l).transpose())
                 .squaredNorm();
    EXPECT_NEAR(sum, fit.squared_distance, kRelative * (1 + sum));
  }
}

TEST(TriangleDistance, planar_closed_form_equals_kabsch_svd_on_random_triangles) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Matrix3d p = random_triangle(rng), q = random_triangle(rng);
    const double planar = triangle_distance(p, q).squared_distance;
    const double kabsch = internal::triangle_distance_kabsch(p, q).squared_distance;
    EXPECT_NEAR(planar, kabsch, kRelative * (1 + kabsch));
    const TriangleFit planar_front = triangle_distance(p, q, false);
    const TriangleFit kabsch_front = internal::triangle_distance_kabsch(p, q, false);
    EXPECT_FALSE(planar_front.is_turned_over);
    EXPECT_NEAR(planar_front.squared_distance, kabsch_front.squared_distance, kRelative * (1 + planar_front.squared_distance));
  }
}

TEST(TriangleDistance, turned_over_copies_are_at_zero_distance_only_when_mirroring_is_allowed) {
  // In 3D a planar mirror image is reached by turning the panel over; what mirroring really
  // changes is which side faces out. A congruent copy with reversed winding (its outward normal
  // flipped) needs the panel turned over: allowed with mirroring, impossible without.
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d p = random_triangle(rng);
    const Eigen::Matrix3d q = rigidly_moved(p, random_rotation(trial + 7), {0.5, 0.5, 0.5}, {0, 2, 1});
    EXPECT_NEAR(triangle_distance(p, q, true).squared_distance, 0.0, 1e-18);
    EXPECT_NEAR(triangle_distance(p, rigidly_moved(mirrored(p), random_rotation(trial), {1, 0, 0}), true)
                    .squared_distance, 0.0, 1e-18);
    const Eigen::Vector3d l(
        (p.row(1) - p.row(0)).norm(), (p.row(2) - p.row(1)).norm(), (p.row(0) - p.row(2)).norm());
    const double min_length_gap = std::min({std::abs(l(0) - l(1)), std::abs(l(1) - l(2)), std::abs(l(2) - l(0))});
    if (min_length_gap > 0.05) { EXPECT_GT(triangle_distance(p, q, false).squared_distance, 1e-6); }
  }
}

TEST(TriangleDistance, front_face_turned_over_is_reported) {
  std::mt19937_64 rng(5);
  const Eigen::Matrix3d p = random_triangle(rng);
  // Reversing the corner order of a congruent copy turns its right-hand normal over.
  const Eigen::Matrix3d q = rigidly_moved(p, random_rotation(9), {1, 2, 3}, {0, 2, 1});
  const TriangleFit fit = triangle_distance(p, q, true);
  EXPECT_NEAR(fit.squared_distance, 0.0, 1e-18);
  EXPECT_TRUE(fit.is_turned_over);
  EXPECT_FALSE(triangle_distance(p, rigidly_moved(p, random_rotation(9), {1, 2, 3}, {1, 2, 0})).is_turned_over);
}

TEST(TriangleDistance, is_symmetric_in_its_arguments) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d p = random_triangle(rng), q = random_triangle(rng);
    for (bool mirror : {true, false}) {
      const double pq = triangle_distance(p, q, mirror).squared_distance;
      const double qp = triangle_distance(q, p, mirror).squared_distance;
      EXPECT_NEAR(pq, qp, kRelative * (1 + pq));
    }
  }
}

TEST(TriangleDistance, is_invariant_under_a_common_rigid_motion) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d p = random_triangle(rng), q = random_triangle(rng);
    const Eigen::Matrix3d R = random_rotation(trial + 1000);
    const Eigen::Vector3d T(-4.0, 0.25, 9.0);
    for (bool mirror : {true, false}) {
      const double before = triangle_distance(p, q, mirror).squared_distance;
      const double after = triangle_distance(rigidly_moved(p, R, T), rigidly_moved(q, R, T), mirror).squared_distance;
      EXPECT_NEAR(before, after, kRelative * (1 + before));
    }
  }
}

TEST(TriangleDistance, is_never_below_the_edge_length_bound) {
  // Σ_pairs |d_a − d_b|² ≤ 3 D bounds D from below by the sorted edge-length differences.
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d p = random_triangle(rng), q = random_triangle(rng);
    auto lengths = [](const Eigen::Matrix3d& t) {
      std::array<double, 3> l{(t.row(1) - t.row(0)).norm(), (t.row(2) - t.row(1)).norm(), (t.row(0) - t.row(2)).norm()};
      std::sort(l.begin(), l.end());
      return l;
    };
    const auto a = lengths(p), b = lengths(q);
    const double bound = ((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])) / 3;
    EXPECT_GE(triangle_distance(p, q).squared_distance + 1e-12, bound);
  }
}

}  // namespace
}  // namespace tessella
