#include "fabricate/cutting_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <Eigen/Geometry>

#include "core/errors.h"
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

void expect_valid_plan(const Package& package, const CuttingPlan& plan) {
  const JobInfo& job = package.job;
  ASSERT_EQ(plan.types.size(), package.types.size());
  std::map<int, int> seen;  // panel index → times placed
  for (const TypeCuttingPlan& tp : plan.types) {
    const PanelType& type = package.types[tp.type];
    SCOPED_TRACE(type.id + " (" + tp.layout + ")");
    ASSERT_GT(tp.parts_per_sheet, 0);
    EXPECT_EQ(tp.sheet_count, (type.count + tp.parts_per_sheet - 1) / tp.parts_per_sheet);
    ASSERT_EQ(static_cast<int>(tp.sheets.size()), tp.sheet_count);
    const double sheet_area = job.sheet_width_mm * job.sheet_height_mm;
    EXPECT_NEAR(tp.yield_pct,
                100.0 * type.count * tp.cut.cut_area_mm2 / (tp.sheet_count * sheet_area), 1e-9);
    for (const SheetLayout& sheet : tp.sheets) {
      EXPECT_LE(static_cast<int>(sheet.parts.size()), tp.parts_per_sheet);
      EXPECT_NEAR(sheet.yield_pct, 100.0 * sheet.parts.size() * tp.cut.cut_area_mm2 / sheet_area,
                  1e-9);
      bool back_seen = false;
      for (size_t i = 0; i < sheet.parts.size(); ++i) {
        const PlacedPart& part = sheet.parts[i];
        ++seen[part.panel];
        EXPECT_EQ(package.panels[part.panel].type, tp.type);
        EXPECT_EQ(part.panel_id, package.panels[part.panel].id);
        EXPECT_EQ(part.is_back, package.panels[part.panel].is_back);
        EXPECT_FALSE(back_seen && !part.is_back) << "front panels come before back panels";
        back_seen = back_seen || part.is_back;
        // A rotation (never a mirror) of the cut triangle, as the stated motion says.
        const double a = part.rotation_deg * std::numbers::pi / 180.0;
        Eigen::Matrix2d r;
        r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
        for (int k = 0; k < 3; ++k) {
          EXPECT_LT((r * tp.cut.cut_mm[k] + part.translation_mm - part.corners_mm[k]).norm(),
                    geometry_tol_mm);
          EXPECT_GE(part.corners_mm[k].x(), -geometry_tol_mm);
          EXPECT_GE(part.corners_mm[k].y(), -geometry_tol_mm);
          EXPECT_LE(part.corners_mm[k].x(), job.sheet_width_mm + geometry_tol_mm);
          EXPECT_LE(part.corners_mm[k].y(), job.sheet_height_mm + geometry_tol_mm);
        }
        for (size_t j = 0; j < i; ++j) {
          const double d = triangle_distance(part.corners_mm, sheet.parts[j].corners_mm);
          EXPECT_GE(d, job.kerf_mm - geometry_tol_mm)
              << part.panel_id << " vs " << sheet.parts[j].panel_id;
        }
      }
    }
  }
  for (size_t i = 0; i < package.panels.size(); ++i)
    EXPECT_EQ(seen[static_cast<int>(i)], 1) << package.panels[i].id;
}

TEST(CuttingPlan, every_panel_is_placed_once_inside_the_sheet_and_kerf_apart) {
  const Package package = draw_sample_package();
  expect_valid_plan(package, cutting_plan(package));
}

TEST(CuttingPlan, plain_strips_are_also_valid_and_never_beat_the_guillotine_fill) {
  const Package package = draw_sample_package();
  const CuttingPlan strips = cutting_plan(package, {.guillotine_depth = 0});
  const CuttingPlan best = cutting_plan(package);
  expect_valid_plan(package, strips);
  for (size_t t = 0; t < package.types.size(); ++t)
    EXPECT_GE(best.types[t].parts_per_sheet, strips.types[t].parts_per_sheet)
        << package.types[t].id;
}

TEST(CuttingPlan, equilateral_strips_match_the_hand_count) {
  // 1.2 m sides, joint 12 mm: cut side s = 1200 · (r − 6)/r with r = 1200/(2√3), height s·√3/2.
  // Along the 6000 mm side: rows = ⌊(3210 + 3)/(h + 3)⌋ = 3; neighbours step by
  // p/2 = (s + 2·3/sin 60°)/2, and U_k ends at k·p + s, D_k at k·p + p/2 + s: 9 parts per strip.
  const Package package = draw_package({{draw_equilateral(), 27, 0}});
  const CuttingPlan plan = cutting_plan(package, {.guillotine_depth = 0});
  const double r = 1200.0 / (2 * std::sqrt(3.0)), s = 1200.0 * (r - 6) / r,
               h = s * std::sqrt(3.0) / 2;
  const double p = s + 2 * 3.0 / std::sin(std::numbers::pi / 3);
  const int rows = static_cast<int>(std::floor((3210 + 3) / (h + 3)));
  int per_strip = 0;
  for (int k = 0;; ++k) {
    if (k * p + s > 6000) break;
    ++per_strip;
    if (k * p + p / 2 + s > 6000) break;
    ++per_strip;
  }
  EXPECT_EQ(plan.types[0].parts_per_sheet, rows * per_strip);
  EXPECT_EQ(plan.types[0].sheet_count, 1);
}

TEST(CuttingPlan, zero_kerf_and_an_edge_margin_keep_parts_apart_and_off_the_border) {
  Package package = draw_sample_package();
  package.job.kerf_mm = 0.0;
  const CuttingPlan plan = cutting_plan(package, {.edge_margin_mm = 20.0});
  expect_valid_plan(package, plan);
  for (const auto& tp : plan.types)
    for (const auto& sheet : tp.sheets)
      for (const auto& part : sheet.parts)
        for (const auto& c : part.corners_mm) {
          EXPECT_GE(std::min(c.x(), c.y()), 20.0 - geometry_tol_mm);
          EXPECT_LE(c.x(), package.job.sheet_width_mm - 20.0 + geometry_tol_mm);
          EXPECT_LE(c.y(), package.job.sheet_height_mm - 20.0 + geometry_tol_mm);
        }
}

TEST(CuttingPlan, is_deterministic) {
  const Package package = draw_sample_package();
  const CuttingPlan a = cutting_plan(package), b = cutting_plan(package);
  for (size_t t = 0; t < a.types.size(); ++t) {
    ASSERT_EQ(a.types[t].sheets.size(), b.types[t].sheets.size());
    EXPECT_EQ(a.types[t].layout, b.types[t].layout);
    for (size_t s = 0; s < a.types[t].sheets.size(); ++s)
      for (size_t i = 0; i < a.types[t].sheets[s].parts.size(); ++i)
        for (int k = 0; k < 3; ++k)
          EXPECT_EQ(a.types[t].sheets[s].parts[i].corners_mm[k],
                    b.types[t].sheets[s].parts[i].corners_mm[k]);
  }
}

TEST(CuttingPlan, a_triangle_larger_than_the_sheet_is_rejected_naming_type_and_sizes) {
  Package package = draw_package({{{7.0, 3.0, 4.0}, 1, 0}});
  try {
    cutting_plan(package);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("T01"), std::string::npos) << message;
    EXPECT_NE(message.find("3210.0 x 6000.0 mm"), std::string::npos) << message;
  }
}

TEST(CuttingPlan, bad_sheet_or_kerf_is_rejected) {
  Package package = draw_sample_package();
  package.job.kerf_mm = -1.0;
  EXPECT_THROW(cutting_plan(package), InvalidInput);
  package.job.kerf_mm = 3.0;
  package.job.sheet_width_mm = 0.0;
  EXPECT_THROW(cutting_plan(package), InvalidInput);
}

TEST(CuttingPlan, yields_on_representative_types) {
  // Not a threshold test: records the yields for the report (see the test log).
  for (const auto& [name, shape] : std::vector<std::pair<std::string, CanonicalTriangle>>{
           {"equilateral 1.2 m", draw_equilateral()},
           {"long thin 2.4 x 0.35 m", testing::draw_long_thin()},
           {"right 1.5 x 0.9 m", testing::draw_right()},
           {"obtuse", testing::draw_obtuse()}}) {
    const Package package = draw_package({{shape, 1, 0}});
    const auto strips = cutting_plan(package, {.guillotine_depth = 0}).types[0];
    const auto best = cutting_plan(package).types[0];
    std::printf("[yield] %-24s strips %3d parts %.1f %% | guillotine %3d parts %.1f %% (%s)\n",
                name.c_str(), strips.parts_per_sheet, strips.full_sheet_yield_pct,
                best.parts_per_sheet, best.full_sheet_yield_pct, best.layout.c_str());
    EXPECT_GT(best.full_sheet_yield_pct, 0.0);
    EXPECT_LT(best.full_sheet_yield_pct, 100.0);
  }
}

}  // namespace
}  // namespace tessella
