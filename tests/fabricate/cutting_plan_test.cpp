#include "fabricate/cutting_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <Eigen/Geometry>

#include "core/errors.h"
#include "fabricate/check_cut_rule.h"
#include "tests/support/draw_shapes.h"

namespace tessella {
namespace {

using testing::draw_equilateral;
using testing::draw_package;
using testing::draw_sample_package;
using Tri = std::array<Eigen::Vector2d, 3>;

// Placed corners come from a rotation and a translation of a few thousand mm: rounding stays
// below 1e-9 mm; 1e-6 mm is far below anything a cutting table resolves.
constexpr double geometry_tol_mm = 1e-6;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + t * e - p).norm();
}

// Separating-axis test on the six edge normals: > 0 when the interiors are apart.
bool interiors_overlap(const Tri& a, const Tri& b) {
  for (const Tri* t : {&a, &b})
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e = (*t)[(k + 1) % 3] - (*t)[k];
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : a) amin = std::min(amin, n.dot(p)), amax = std::max(amax, n.dot(p));
      for (const auto& p : b) bmin = std::min(bmin, n.dot(p)), bmax = std::max(bmax, n.dot(p));
      if (amax <= bmin + 1e-9 * n.norm() || bmax <= amin + 1e-9 * n.norm()) return false;
    }
  return true;
}

// Distance between two triangles (0 when they overlap).
double triangle_distance(const Tri& a, const Tri& b) {
  if (interiors_overlap(a, b)) return 0.0;
  double d = 1e300;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      d = std::min(d, point_segment_distance(a[i], b[k], b[(k + 1) % 3]));
      d = std::min(d, point_segment_distance(b[i], a[k], a[(k + 1) % 3]));
    }
  return d;
}

// Inset corner computed independently of the library: along the corner's angle bisector, at
// (w/2) / sin(θ/2) from the corner.
Tri bisector_inset(const Tri& t, double inset) {
  Tri out;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d u = (t[(k + 1) % 3] - t[k]).normalized(),
                          v = (t[(k + 2) % 3] - t[k]).normalized();
    const double theta = std::acos(std::clamp(u.dot(v), -1.0, 1.0));
    out[k] = t[k] + (u + v).normalized() * (inset / std::sin(theta / 2));
  }
  return out;
}

TEST(CutTriangle, corners_equal_the_bisector_inset_of_the_nominal_triangle_in_mm) {
  const Package package = draw_sample_package();
  for (const PanelType& type : package.types) {
    const CutTriangle cut = cut_triangle(type, package.job);
    const Tri nominal{Eigen::Vector2d(0, 0), Eigen::Vector2d(type.shape.x1 * 1000, 0),
                      Eigen::Vector2d(type.shape.x2 * 1000, type.shape.y2 * 1000)};
    const Tri expected = bisector_inset(nominal, package.job.joint_width_mm / 2);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((cut.nominal_mm[k] - nominal[k]).norm(), 1e-9) << type.id;
      EXPECT_LT((cut.cut_mm[k] - expected[k]).norm(), 1e-9) << type.id << " corner " << k;
    }
    // Each cut edge lies on its nominal edge's offset line, w/2 inside.
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e = (nominal[(k + 1) % 3] - nominal[k]).normalized();
      for (const int end : {k, (k + 1) % 3})
        EXPECT_NEAR(cross(e, cut.cut_mm[end] - nominal[k]), package.job.joint_width_mm / 2, 1e-9);
    }
    EXPECT_NEAR(cut.nominal_area_mm2, type.area * 1e6, 1e-6 * type.area * 1e6);
  }
}

TEST(CutTriangle, model_units_are_converted_to_millimetres) {
  Package package = draw_package({{draw_equilateral(), 1, 0}}, LengthUnit::ft);
  const CutTriangle cut = cut_triangle(package.types[0], package.job);
  EXPECT_NEAR(cut.nominal_mm[1].x(), 1.2 * 304.8, 1e-9);
}

TEST(CutTriangle, a_joint_as_wide_as_the_incircle_is_rejected_naming_the_type) {
  Package package = draw_package({{{0.05, 0.025, 0.0433}, 1, 0}});  // inradius ≈ 14.4 mm
  package.job.joint_width_mm = 30.0;
  try {
    cut_triangle(package.types[0], package.job);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("T01"), std::string::npos) << e.what();
  }
}

// The glass rule's tolerance (docs/design.md §8.5): a cutting table works to about 0.1 mm.
constexpr double rule_tol_mm = 0.01;

// Similar roof-like triangles of about 0.7 m, as a rationalized membrane has them: `types` types
// of `per_type` panels (a few turned over), bases 0.70–0.82 m, apexes and heights spread apart.
Package roof_like_package(int types, int per_type) {
  std::vector<testing::DrawTypeSpec> specs;
  for (int k = 0; k < types; ++k) {
    const double x1 = 0.70 + 0.004 * k, x2 = 0.30 + 0.004 * ((k * 7) % types), y2 = 0.58 + 0.003 * ((k * 5) % types);
    specs.push_back({{x1, x2, y2}, per_type - k % 3, k % 3});
  }
  return draw_package(specs);
}

double sheet_area(const SheetLayout& sheet) { return sheet.width_mm * sheet.height_mm; }

void expect_valid_plan(const Package& package, const CuttingPlan& plan, double margin) {
  const JobInfo& job = package.job;
  std::map<int, int> placed;
  double glass = 0.0, stock = 0.0;
  std::vector<int> per_stock(job.stock_sizes.size(), 0);
  for (size_t s = 0; s < plan.sheets.size(); ++s) {
    const SheetLayout& sheet = plan.sheets[s];
    EXPECT_EQ(sheet.number, static_cast<int>(s) + 1);
    ASSERT_GE(sheet.stock, 0);
    ASSERT_LT(sheet.stock, static_cast<int>(job.stock_sizes.size()));
    EXPECT_EQ(sheet.width_mm, job.stock_sizes[sheet.stock].width_mm);
    EXPECT_EQ(sheet.height_mm, job.stock_sizes[sheet.stock].height_mm);
    ++per_stock[sheet.stock];
    double used = 0.0;
    for (size_t i = 0; i < sheet.parts.size(); ++i) {
      const PlacedPart& part = sheet.parts[i];
      ++placed[part.panel];
      const Panel& panel = package.panels.at(part.panel);
      EXPECT_EQ(part.panel_id, panel.id);
      EXPECT_EQ(part.type, panel.type);
      EXPECT_EQ(part.is_back, panel.is_back);
      // A rotation, never a mirror: the corners are R(θ) · cut + t, counter-clockwise like the cut.
      const CutTriangle& cut = plan.types.at(part.type).cut;
      const double a = part.rotation_deg * std::numbers::pi / 180.0;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d expected = Eigen::Rotation2Dd(a) * cut.cut_mm[k] + part.translation_mm;
        EXPECT_LT((part.corners_mm[k] - expected).norm(), geometry_tol_mm) << part.panel_id;
        EXPECT_GE(part.corners_mm[k].x(), margin - geometry_tol_mm) << part.panel_id;
        EXPECT_GE(part.corners_mm[k].y(), margin - geometry_tol_mm) << part.panel_id;
        EXPECT_LE(part.corners_mm[k].x(), sheet.width_mm - margin + geometry_tol_mm) << part.panel_id;
        EXPECT_LE(part.corners_mm[k].y(), sheet.height_mm - margin + geometry_tol_mm) << part.panel_id;
      }
      EXPECT_GT(cross(part.corners_mm[1] - part.corners_mm[0], part.corners_mm[2] - part.corners_mm[0]), 0.0);
      used += cut.cut_area_mm2;
      for (size_t j = 0; j < i; ++j)
        EXPECT_GE(triangle_distance(part.corners_mm, sheet.parts[j].corners_mm), job.kerf_mm - rule_tol_mm)
            << sheet.id << ": " << part.panel_id << " and " << sheet.parts[j].panel_id;
    }
    EXPECT_NEAR(sheet.used_area_mm2, used, 1e-6 * used);
    EXPECT_NEAR(sheet.yield_pct, 100.0 * used / sheet_area(sheet), 1e-9);
    const std::vector<std::string> problems = check_cut_rule(sheet, rule_tol_mm);
    EXPECT_TRUE(problems.empty()) << sheet.id << ": " << (problems.empty() ? "" : problems.front()) << " (and "
                                  << problems.size() << " problems in all)";
    glass += used;
    stock += sheet_area(sheet);
  }
  EXPECT_EQ(placed.size(), package.panels.size());
  for (const auto& [panel, times] : placed) EXPECT_EQ(times, 1) << package.panels[panel].id;
  EXPECT_EQ(plan.sheets_per_stock, per_stock);
  EXPECT_NEAR(plan.glass_area_mm2, glass, 1e-9 * glass);
  EXPECT_NEAR(plan.stock_area_mm2, stock, 1e-9 * stock);
  EXPECT_NEAR(plan.yield_pct, 100.0 * glass / stock, 1e-9);
  const StockSize& jumbo = job.stock_sizes.front();
  EXPECT_EQ(plan.area_bound_sheets,
            static_cast<int>(std::ceil(glass / ((jumbo.width_mm - 2 * margin) * (jumbo.height_mm - 2 * margin)))));
  EXPECT_GE(static_cast<int>(plan.sheets.size()), plan.area_bound_sheets);
  // Every type lists the sheets its parts are on.
  for (const TypeCutting& type : plan.types) {
    std::set<int> on;
    for (size_t s = 0; s < plan.sheets.size(); ++s)
      for (const PlacedPart& part : plan.sheets[s].parts)
        if (part.type == type.type) on.insert(static_cast<int>(s));
    EXPECT_EQ(std::vector<int>(on.begin(), on.end()), type.sheets) << type.type_id;
  }
}

TEST(CuttingPlan, every_panel_is_placed_once_inside_its_trimmed_sheet_kerf_apart_and_cuttable) {
  const Package package = draw_sample_package();
  expect_valid_plan(package, cutting_plan(package), CuttingPlanOptions{}.edge_margin_mm);
}

TEST(CuttingPlan, zero_kerf_and_no_trim_are_valid_too) {
  Package package = draw_sample_package();
  package.job.kerf_mm = 0.0;
  expect_valid_plan(package, cutting_plan(package, {.edge_margin_mm = 0.0}), 0.0);
}

TEST(CuttingPlan, a_few_hundred_similar_panels_share_sheets_at_80_percent_yield) {
  const Package package = roof_like_package(30, 12);
  const CuttingPlan plan = cutting_plan(package);
  expect_valid_plan(package, plan, CuttingPlanOptions{}.edge_margin_mm);
  std::printf("[yield] %zu panels of %zu types: %zu sheets (area bound %d), yield %.1f %%\n", package.panels.size(),
              package.types.size(), plan.sheets.size(), plan.area_bound_sheets, plan.yield_pct);
  EXPECT_GE(plan.yield_pct, 80.0) << plan.sheets.size() << " sheets, bound " << plan.area_bound_sheets;
  // Within 10 % of the area bound (the target of issue 28), and types really share sheets.
  EXPECT_LE(plan.sheets.size(), std::ceil(1.1 * plan.area_bound_sheets));
  std::set<int> first_sheet_types;
  for (const PlacedPart& part : plan.sheets.front().parts) first_sheet_types.insert(part.type);
  EXPECT_GT(first_sheet_types.size(), 1u);
}

TEST(CuttingPlan, the_last_parts_go_on_the_smallest_stock_size_that_holds_them) {
  Package package = roof_like_package(6, 20);
  package.job.stock_sizes = {{3210.0, 6000.0}, {3210.0, 2250.0}};
  const CuttingPlan plan = cutting_plan(package);
  expect_valid_plan(package, plan, CuttingPlanOptions{}.edge_margin_mm);
  // 120 parts of ≈ 0.2 m² fill a jumbo sheet and a third: the rest fits a split sheet.
  ASSERT_GE(plan.sheets.size(), 2u);
  EXPECT_EQ(plan.sheets.front().stock, 0);
  EXPECT_EQ(plan.sheets.back().stock, 1);
  const Package one_size = roof_like_package(6, 20);
  EXPECT_LT(plan.stock_area_mm2, cutting_plan(one_size).stock_area_mm2);
}

TEST(CuttingPlan, is_deterministic) {
  const Package package = roof_like_package(12, 6);
  const CuttingPlan a = cutting_plan(package), b = cutting_plan(package);
  ASSERT_EQ(a.sheets.size(), b.sheets.size());
  for (size_t s = 0; s < a.sheets.size(); ++s) {
    ASSERT_EQ(a.sheets[s].parts.size(), b.sheets[s].parts.size());
    ASSERT_EQ(a.sheets[s].cuts.size(), b.sheets[s].cuts.size());
    for (size_t i = 0; i < a.sheets[s].parts.size(); ++i) {
      EXPECT_EQ(a.sheets[s].parts[i].panel, b.sheets[s].parts[i].panel);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(a.sheets[s].parts[i].corners_mm[k], b.sheets[s].parts[i].corners_mm[k]);
    }
    for (size_t i = 0; i < a.sheets[s].cuts.size(); ++i) {
      EXPECT_EQ(a.sheets[s].cuts[i].from_mm, b.sheets[s].cuts[i].from_mm);
      EXPECT_EQ(a.sheets[s].cuts[i].to_mm, b.sheets[s].cuts[i].to_mm);
    }
    EXPECT_EQ(a.sheets[s].layout, b.sheets[s].layout);
  }
}

// A sheet built by hand: one part, the four cuts that free it (two trims and its two slanted edges).
SheetLayout hand_sheet() {
  SheetLayout sheet;
  sheet.id = "S01";
  sheet.width_mm = 1000, sheet.height_mm = 1000;
  PlacedPart part;
  part.panel_id = "T01-0001";
  part.corners_mm = {Eigen::Vector2d(100, 100), Eigen::Vector2d(500, 100), Eigen::Vector2d(300, 400)};
  sheet.parts = {part};
  sheet.cuts = {{Eigen::Vector2d(0, 100), Eigen::Vector2d(1000, 100)},
                {Eigen::Vector2d(100, 100), Eigen::Vector2d(300 + 200.0 / 300.0 * 600.0, 1000)},
                {Eigen::Vector2d(500, 100), Eigen::Vector2d(300, 400)}};
  return sheet;
}

TEST(CheckCutRule, accepts_a_hand_made_sheet_and_rejects_each_way_of_breaking_the_rule) {
  EXPECT_TRUE(check_cut_rule(hand_sheet()).empty()) << check_cut_rule(hand_sheet()).front();
  SheetLayout open_end = hand_sheet();  // the last cut stops short, in the open
  open_end.cuts[2].to_mm = Eigen::Vector2d(300, 400) + 0.05 * Eigen::Vector2d(-200, 300).normalized();
  ASSERT_FALSE(check_cut_rule(open_end).empty());
  EXPECT_NE(check_cut_rule(open_end).front().find("cut 3 ends at"), std::string::npos);
  SheetLayout through = hand_sheet();  // a cut across the part
  through.cuts.push_back({Eigen::Vector2d(0, 200), Eigen::Vector2d(1000, 200)});
  ASSERT_EQ(check_cut_rule(through).size(), 1u);
  EXPECT_NE(check_cut_rule(through).front().find("enters part T01-0001"), std::string::npos);
  SheetLayout missing = hand_sheet();  // an edge never cut
  missing.cuts.pop_back();
  ASSERT_FALSE(check_cut_rule(missing).empty());
  EXPECT_NE(check_cut_rule(missing).front().find("lies on no cut"), std::string::npos);
  SheetLayout order = hand_sheet();  // a cut ending on a later one
  std::swap(order.cuts[0], order.cuts[1]);
  EXPECT_FALSE(check_cut_rule(order).empty());
}

TEST(CuttingPlan, a_triangle_larger_than_every_sheet_is_rejected_naming_type_and_sizes) {
  Package package = draw_package({{{8.0, 4.0, 7.0}, 1, 0}});
  package.job.stock_sizes = {{3210.0, 6000.0}, {3210.0, 2250.0}};
  try {
    cutting_plan(package);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("T01"), std::string::npos) << what;
    EXPECT_NE(what.find("3210.0 x 2250.0"), std::string::npos) << what;
  }
}

TEST(CuttingPlan, bad_sheet_kerf_or_trim_is_rejected) {
  Package package = draw_sample_package();
  package.job.kerf_mm = -1.0;
  EXPECT_THROW(cutting_plan(package), InvalidInput);
  package = draw_sample_package();
  package.job.stock_sizes = {{0.0, 6000.0}};
  EXPECT_THROW(cutting_plan(package), InvalidInput);
  package.job.stock_sizes = {};
  EXPECT_THROW(cutting_plan(package), InvalidInput);
  EXPECT_THROW(cutting_plan(draw_sample_package(), {.edge_margin_mm = 1700.0}), InvalidInput);
}

TEST(CutTriangleFitsSheet, a_face_fits_when_it_fits_some_stock_size) {
  JobInfo job;
  job.stock_sizes = {{1000.0, 1000.0}};
  Eigen::Matrix3d corners;
  corners << 0, 0, 0, 1.8, 0, 0, 0.9, 0.6, 0;  // 1.8 m base: too long for 1 m
  EXPECT_FALSE(cut_triangle_fits_sheet(corners, job, 20.0));
  job.stock_sizes.push_back({3210.0, 2250.0});
  EXPECT_TRUE(cut_triangle_fits_sheet(corners, job, 20.0));
}

}  // namespace
}  // namespace tessella
