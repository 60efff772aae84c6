#include "fabricate/place_panel.h"

#include <random>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

constexpr double kExact = 1e-12;  // unit-size triangles, a 3 × 3 SVD: rounding ~1e-15

TEST(PlacePanel, recovers_the_motion_and_corner_map_of_a_moved_type) {
  const CanonicalTriangle type{1.3, 0.4, 0.9};  // scalene: the corner map is unique
  const Eigen::Matrix3d drawing = canonical_corners(type);
  const std::array<std::array<int, 3>, 6> maps{{{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
  for (unsigned seed = 0; seed < 60; ++seed) {
    const std::array<int, 3> map = maps[seed % 6];
    const bool is_back = seed % 6 >= 3;
    const Eigen::Matrix3d R = testing::random_rotation(seed);
    const Eigen::Vector3d T(seed * 0.1, -2.0, 5.0);
    Eigen::Matrix3d corners;
    for (int k = 0; k < 3; ++k) corners.row(k) = (R * drawing.row(map[k]).transpose() + T).transpose();
    const PanelPlacement placement = place_panel(corners, type, is_back);
    EXPECT_EQ(placement.drawing_corner, map);
    EXPECT_LT((placement.rotation - R).norm(), kExact);
    EXPECT_LT((placement.translation - T).norm(), kExact);
    EXPECT_NEAR(placement.rotation.determinant(), 1.0, kExact);
    EXPECT_LT(placement.fit_rms, kExact);
    const Eigen::Vector4d q = placement.quaternion_wxyz;
    EXPECT_NEAR(q.norm(), 1.0, kExact);
    EXPECT_GE(q[0], 0.0);
    const Eigen::Matrix3d from_q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    EXPECT_LT((from_q - R).norm(), kExact);
    // The face normal (corners in face order) is the drawing's +z for a front panel, −z for a back one.
    const double facing = placement.normal.dot(R * Eigen::Vector3d::UnitZ());
    EXPECT_NEAR(facing, is_back ? -1.0 : 1.0, kExact);
    EXPECT_LT((placement.centroid - corners.colwise().mean().transpose()).norm(), kExact);
  }
}

}  // namespace
}  // namespace tessella
