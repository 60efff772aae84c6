#include "fabricate/decompose_joint.h"

#include <random>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace tessella {
namespace {

// Panels of about unit size: rounding in the projections is ~1e-16, so 1e-12 is a loose bound.
constexpr double kExact = 1e-12;

Eigen::Vector3d random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

TEST(DecomposeJoint, gap_slip_and_step_reproduce_the_separation_of_random_panels) {
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 1000; ++trial) {
    // Two triangles on a common edge (u, v), folded by a random angle, then each corner of the
    // edge moved apart by up to 5 cm: a badly fitting joint with all three components.
    const Eigen::Vector3d u = random_vector(rng, 1.0), v = u + random_vector(rng, 1.0) + Eigen::Vector3d(1, 0, 0);
    const Eigen::Vector3d apex_a = random_vector(rng, 1.0), apex_b = random_vector(rng, 1.0);
    const Eigen::Vector3d a_u = u, a_v = v;
    const Eigen::Vector3d b_u = u + random_vector(rng, 0.05), b_v = v + random_vector(rng, 0.05);
    const Eigen::Vector3d n_a = (a_v - a_u).cross(apex_a - a_u).normalized();
    const Eigen::Vector3d n_b = (apex_b - b_u).cross(b_v - b_u).normalized();
    const JointDecomposition parts = decompose_joint({.a_u = a_u,
                                                      .a_v = a_v,
                                                      .b_u = b_u,
                                                      .b_v = b_v,
                                                      .normal_a = n_a,
                                                      .normal_b = n_b,
                                                      .centroid_a = (a_u + a_v + apex_a) / 3,
                                                      .centroid_b = (b_u + b_v + apex_b) / 3});
    EXPECT_NEAR(parts.across.norm(), 1.0, kExact);
    EXPECT_NEAR(parts.along.norm(), 1.0, kExact);
    EXPECT_NEAR(parts.normal.norm(), 1.0, kExact);
    EXPECT_NEAR(parts.across.dot(parts.along), 0.0, kExact);
    EXPECT_NEAR(parts.across.dot(parts.normal), 0.0, kExact);
    EXPECT_NEAR(parts.along.dot(parts.normal), 0.0, kExact);
    const std::array<Eigen::Vector3d, 2> d = {b_u - a_u, b_v - a_v};
    for (int end = 0; end < 2; ++end) {
      const Eigen::Vector3d rebuilt =
          parts.gap[end] * parts.across + parts.slip[end] * parts.along + parts.step[end] * parts.normal;
      EXPECT_LT((rebuilt - d[end]).norm(), kExact) << "trial " << trial << " end " << end;
      EXPECT_LT((parts.separation[end] - d[end]).norm(), kExact);
    }
  }
}

TEST(DecomposeJoint, signs_follow_opening_slip_along_u_to_v_and_step_outward) {
  // A on y < 0, B on y > 0, joint along +x from u = origin, both facing +z.
  const Eigen::Vector3d u(0, 0, 0), v(1, 0, 0);
  const auto decompose = [&](const Eigen::Vector3d& b_shift) {
    return decompose_joint({.a_u = u,
                            .a_v = v,
                            .b_u = u + b_shift,
                            .b_v = v + b_shift,
                            .normal_a = Eigen::Vector3d::UnitZ(),
                            .normal_b = Eigen::Vector3d::UnitZ(),
                            .centroid_a = Eigen::Vector3d(0.5, -0.3, 0),
                            .centroid_b = Eigen::Vector3d(0.5, 0.3, 0) + b_shift});
  };
  const JointDecomposition opening = decompose({0, 0.002, 0});
  EXPECT_NEAR(opening.gap[0], 0.002, kExact);
  EXPECT_NEAR(opening.gap[1], 0.002, kExact);
  const JointDecomposition overlap = decompose({0, -0.001, 0});
  EXPECT_NEAR(overlap.gap[0], -0.001, kExact);
  const JointDecomposition slip = decompose({0.003, 0, 0});
  EXPECT_NEAR(slip.slip[0], 0.003, kExact);
  EXPECT_NEAR(slip.gap[0], 0.0, kExact);
  const JointDecomposition step = decompose({0, 0, 0.004});
  EXPECT_NEAR(step.step[1], 0.004, kExact);
  EXPECT_NEAR(step.gap[1], 0.0, kExact);
}

}  // namespace
}  // namespace tessella
