#include "fabricate/check_cut_rule.h"

#include <algorithm>

#include "fabricate/internal/plane_geometry.h"

namespace tessella {

namespace {

using internal::Vec2;

bool on_outline(const Vec2& p, double W, double H, double tol) {
  const bool inside = p.x() >= -tol && p.x() <= W + tol && p.y() >= -tol && p.y() <= H + tol;
  const double to_edge = std::min({std::abs(p.x()), std::abs(p.x() - W), std::abs(p.y()), std::abs(p.y() - H)});
  return inside && to_edge <= tol;
}

std::string cut_name(const SheetLayout& sheet, size_t i) { return sheet.id + " cut " + std::to_string(i + 1); }

}  // namespace

std::vector<std::string> check_cut_rule(const SheetLayout& sheet, double tolerance_mm) {
  std::vector<std::string> problems;
  const double tol = tolerance_mm;
  for (size_t i = 0; i < sheet.cuts.size(); ++i) {
    const Cut& cut = sheet.cuts[i];
    for (const Vec2& end : {cut.from_mm, cut.to_mm}) {
      bool held = on_outline(end, sheet.width_mm, sheet.height_mm, tol);
      for (size_t j = 0; j < i && !held; ++j)
        held = internal::distance_to_segment(end, sheet.cuts[j].from_mm, sheet.cuts[j].to_mm) <= tol;
      if (!held)
        problems.push_back(cut_name(sheet, i) + " ends at " + std::to_string(end.x()) + ", " + std::to_string(end.y()) +
                           " mm, neither on the sheet edge nor on an earlier cut");
    }
    for (const PlacedPart& part : sheet.parts) {
      const auto [lo, hi] = internal::segment_inside_triangle(cut.from_mm, cut.to_mm, part.corners_mm, tol);
      if (hi > lo) problems.push_back(cut_name(sheet, i) + " enters part " + part.panel_id);
    }
  }
  for (const PlacedPart& part : sheet.parts)
    for (int k = 0; k < 3; ++k) {
      const Vec2 &a = part.corners_mm[k], &b = part.corners_mm[(k + 1) % 3];
      const bool on_a_cut = std::any_of(sheet.cuts.begin(), sheet.cuts.end(), [&](const Cut& c) {
        return internal::distance_to_segment(a, c.from_mm, c.to_mm) <= tol &&
               internal::distance_to_segment(b, c.from_mm, c.to_mm) <= tol;
      });
      if (!on_a_cut) problems.push_back(sheet.id + " part " + part.panel_id + ": edge " + std::to_string(k) + " lies on no cut");
    }
  return problems;
}

}  // namespace tessella
