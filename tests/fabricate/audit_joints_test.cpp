#include "fabricate/audit_joints.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/topology.h"
#include "fabricate/build_package.h"
#include "tests/support/fab_shapes.h"

namespace tessella {
namespace {

using testing::two_panel_across;
using testing::two_panel_square;

// Unit-size panels in metres: every figure below is a sum of a few products of O(1) numbers, so
// rounding stays far below 1e-12 m.
constexpr double kExact = 1e-12;

Package package_of(const Panelization& p, double tolerance_m) {
  return build_package(p, {.tolerance = {.value = tolerance_m, .is_relative = false}});
}

TEST(AuditJoints, two_panels_with_a_two_millimetre_opening_report_exactly_that) {
  Panelization p = two_panel_square();
  testing::shift_panel(p, 1, 0.002 * two_panel_across());
  const Package package = package_of(p, 0.001);
  ASSERT_EQ(package.joints.size(), 1u);
  const Joint& joint = package.joints[0];
  EXPECT_EQ(package.panels[joint.panel_a].face, 0);
  EXPECT_EQ(joint.node_u, 0);
  EXPECT_EQ(joint.node_v, 2);
  EXPECT_NEAR(joint.gap, 0.002, kExact);
  EXPECT_NEAR(joint.dev, 0.002, kExact);
  EXPECT_NEAR(joint.dev_u, 0.002, kExact);
  EXPECT_NEAR(joint.dev_v, 0.002, kExact);
  EXPECT_NEAR(joint.slip, 0.0, kExact);
  EXPECT_NEAR(joint.step, 0.0, kExact);
  EXPECT_NEAR(joint.length, std::sqrt(2.0), kExact);
  EXPECT_FALSE(joint.pass);
  EXPECT_NEAR(package.audit.max_opening, 0.002, kExact);
  EXPECT_NEAR(package.audit.max_overlap, 0.0, kExact);
  EXPECT_EQ(package.audit.violations, 1);
  EXPECT_FALSE(package.audit.pass);
  EXPECT_NEAR(package.panels[0].max_joint_dev, 0.002, kExact);
  EXPECT_NEAR(package.panels[1].max_joint_dev, 0.002, kExact);
  // Panel B moved off its face by exactly 2 mm at each of its three corners.
  EXPECT_NEAR(package.audit.corner_dev_max, 0.002, kExact);
  EXPECT_NEAR(package.audit.corner_dev_mean, 0.001, kExact);
  EXPECT_TRUE(package_of(p, 0.0025).audit.pass);
}

TEST(AuditJoints, a_one_millimetre_overlap_reports_a_negative_gap) {
  Panelization p = two_panel_square();
  testing::shift_panel(p, 1, -0.001 * two_panel_across());
  const Package package = package_of(p, 0.01);
  ASSERT_EQ(package.joints.size(), 1u);
  EXPECT_NEAR(package.joints[0].gap, -0.001, kExact);
  EXPECT_NEAR(package.joints[0].dev, 0.001, kExact);
  EXPECT_NEAR(package.joints[0].slip, 0.0, kExact);
  EXPECT_NEAR(package.joints[0].step, 0.0, kExact);
  EXPECT_NEAR(package.audit.max_overlap, 0.001, kExact);
  EXPECT_NEAR(package.audit.max_opening, 0.0, kExact);
  EXPECT_TRUE(package.audit.pass);
}

TEST(AuditJoints, slip_and_step_are_reported_with_their_signs) {
  Panelization p = two_panel_square();
  const Eigen::Vector3d along = Eigen::Vector3d(1, 1, 0).normalized();  // node 0 → node 2
  testing::shift_panel(p, 1, 0.003 * along + Eigen::Vector3d(0, 0, -0.0005));
  const Package package = package_of(p, 0.01);
  const Joint& joint = package.joints[0];
  EXPECT_NEAR(joint.slip, 0.003, kExact);  // a translation keeps B flat: the frame is exact
  EXPECT_NEAR(joint.step, -0.0005, kExact);
  EXPECT_NEAR(joint.dev, std::hypot(0.003, 0.0005), kExact);
}

TEST(AuditJoints, a_flat_congruent_grid_has_zero_deviation_everywhere) {
  const Panelization p = testing::flat_equilateral_grid(4, 5, 1.5);
  const Package package = package_of(p, 1e-9);
  EXPECT_EQ(package.audit.joints, 4 * 5 * 3 - 4 - 5);  // interior edges of the rhombic patch
  EXPECT_LT(package.audit.dev_max, kExact);
  EXPECT_LT(package.audit.corner_dev_max, kExact);
  EXPECT_TRUE(package.audit.pass);
}

TEST(AuditJoints, summary_statistics_match_their_definitions) {
  Panelization p = testing::flat_equilateral_grid(5, 6);
  testing::jiggle_panels(p, 0.002, 0.002, 7);
  const Mesh& surface = p.surface;
  const Package package = package_of(p, 0.004);
  const AuditSummary& s = package.audit;
  std::vector<double> devs;
  double sum = 0, sq = 0;
  int violations = 0;
  for (const Joint& joint : package.joints) {
    devs.push_back(joint.dev);
    sum += joint.dev;
    sq += joint.dev * joint.dev;
    violations += joint.dev > 0.004;
    EXPECT_EQ(joint.dev, std::max(joint.dev_u, joint.dev_v));
    EXPECT_LT(joint.node_u, joint.node_v);
    EXPECT_LT(package.panels[joint.panel_a].sequence, package.panels[joint.panel_b].sequence);
    EXPECT_EQ(joint.pass, joint.dev <= 0.004);
  }
  ASSERT_EQ(static_cast<int>(devs.size()), s.joints);
  std::sort(devs.begin(), devs.end());
  EXPECT_EQ(s.dev_max, devs.back());
  EXPECT_NEAR(s.dev_mean, sum / devs.size(), 1e-15);
  EXPECT_NEAR(s.dev_rms, std::sqrt(sq / devs.size()), 1e-15);
  // Nearest rank: the ⌈0.95 N⌉-th smallest.
  EXPECT_EQ(s.dev_p95, devs[static_cast<size_t>(std::ceil(0.95 * devs.size())) - 1]);
  EXPECT_EQ(s.violations, violations);
  EXPECT_GT(violations, 0);  // the jiggle was chosen so that some joints fail
  EXPECT_EQ(s.pass, violations == 0);
  ASSERT_EQ(s.worst.size(), 20u);
  for (size_t i = 1; i < s.worst.size(); ++i) {
    EXPECT_GE(s.worst[i - 1].dev, s.worst[i].dev);
    if (s.worst[i - 1].dev == s.worst[i].dev) { EXPECT_LT(s.worst[i - 1].joint_id, s.worst[i].joint_id); }
  }
  EXPECT_EQ(s.worst[0].dev, s.dev_max);
  double corner_max = 0;
  for (int f = 0; f < surface.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      corner_max = std::max(corner_max, (package.panels[f].corners.row(k) - surface.V.row(surface.F(f, k))).norm());
  EXPECT_EQ(s.corner_dev_max, corner_max);
  EXPECT_GT(s.max_opening, 0);
  EXPECT_GT(s.max_overlap, 0);
}

TEST(AuditJoints, relative_tolerance_uses_the_given_diagonal) {
  Panelization p = two_panel_square();
  testing::shift_panel(p, 1, 0.002 * two_panel_across());
  const Topology topology = build_topology(p.surface);
  const Package package = package_of(p, 1.0);
  const JointAudit audit = audit_joints(p.surface, topology, package.panels,
                                        {.tolerance = {.value = 0.001, .is_relative = true}, .diagonal = 3.0});
  EXPECT_NEAR(audit.summary.tolerance_absolute, 0.003, 1e-15);
  EXPECT_NEAR(audit.summary.tolerance_relative, 0.001, 1e-15);
  EXPECT_TRUE(audit.summary.pass);
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

// The physical joint checks: the glass-to-glass width of a joint end is the joint width plus the
// gap (each panel is cut inset by half the joint on every edge).
Package package_with_joint(const Panelization& p, double tolerance_m, double joint_mm) {
  JobInfo job;
  job.joint_width_mm = joint_mm;
  return build_package(p, {.tolerance = {.value = tolerance_m, .is_relative = false}, .job = job});
}

TEST(AuditJoints, an_overlap_wider_than_the_joint_is_a_clash_that_fails_the_audit_even_within_epsilon) {
  Panelization p = testing::two_panel_square();
  testing::shift_panel(p, 1, -0.005 * testing::two_panel_across());  // 5 mm overlap
  const Package wide = package_with_joint(p, 0.010, 12.0);           // ε 10 mm, 12 mm joint: 7 mm glass to glass
  EXPECT_EQ(wide.audit.violations, 0);
  EXPECT_EQ(wide.audit.clashes, 0);
  EXPECT_EQ(wide.audit.out_of_range, 0);
  EXPECT_TRUE(wide.audit.pass);
  const Package narrow = package_with_joint(p, 0.010, 4.0);  // 4 mm joint: the glass overlaps by 1 mm
  EXPECT_EQ(narrow.audit.violations, 0);                    // ε alone would pass
  EXPECT_EQ(narrow.audit.clashes, 1);
  EXPECT_FALSE(narrow.audit.pass);
  EXPECT_FALSE(narrow.joints[0].pass);
  EXPECT_NEAR(narrow.audit.joint_width - narrow.audit.max_overlap, -0.001, kExact);
}

TEST(AuditJoints, an_opening_beyond_the_allowed_glass_to_glass_width_fails_the_audit) {
  Panelization p = testing::two_panel_square();
  testing::shift_panel(p, 1, 0.007 * testing::two_panel_across());  // 7 mm opening: 19 mm glass to glass
  const Package package = package_with_joint(p, 0.010, 12.0);       // default range 6–18 mm
  EXPECT_NEAR(package.audit.joint_max, 0.018, kExact);
  EXPECT_EQ(package.audit.violations, 0);
  EXPECT_EQ(package.audit.clashes, 0);
  EXPECT_EQ(package.audit.out_of_range, 1);
  EXPECT_FALSE(package.audit.pass);
}

TEST(AuditJoints, a_surface_deviation_above_the_surface_tolerance_fails_the_audit) {
  const Panelization p = testing::two_panel_square();
  const auto audit_with = [&](double surface_dev) {
    return build_package(p, {.tolerance = {.value = 0.001, .is_relative = false},
                             .surface_dev_max = surface_dev,
                             .surface_tolerance = 0.050})
        .audit;
  };
  EXPECT_TRUE(audit_with(0.049).pass);
  const AuditSummary over = audit_with(0.051);
  EXPECT_FALSE(over.surface_pass);
  EXPECT_FALSE(over.pass);
  EXPECT_EQ(over.violations, 0);
}

}  // namespace
}  // namespace tessella
