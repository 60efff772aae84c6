#include "tests/support/draw_shapes.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace tessella::testing {

Package draw_package(const std::vector<DrawTypeSpec>& specs, LengthUnit units) {
  Package package;
  package.job.units = units;
  package.job.project_name = "draw-test";
  package.job.tool_version = "test";
  std::vector<int> next(specs.size(), 0);
  for (size_t t = 0; t < specs.size(); ++t) {
    PanelType type;
    char id[16];
    std::snprintf(id, sizeof id, "T%02d", static_cast<int>(t) + 1);
    type.id = id;
    type.shape = specs[t].shape;
    type.front_count = specs[t].front;
    type.back_count = specs[t].back;
    type.count = specs[t].front + specs[t].back;
    const Eigen::Matrix3d c = canonical_corners(type.shape);
    type.area = canonical_area(type.shape);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = c.row(k), b = c.row((k + 1) % 3), prev = c.row((k + 2) % 3);
      type.edge_lengths[k] = (b - a).norm();
      type.angles_deg[k] =
          std::acos((b - a).normalized().dot((prev - a).normalized())) * 180.0 / std::numbers::pi;
    }
    package.types.push_back(type);
  }
  // Round-robin over the types so their panels interleave in Package::panels.
  bool any = true;
  while (any) {
    any = false;
    for (size_t t = 0; t < specs.size(); ++t) {
      PanelType& type = package.types[t];
      const int k = next[t];
      if (k >= type.count) continue;
      any = true;
      Panel panel;
      char id[32];
      std::snprintf(id, sizeof id, "%s-%04d", type.id.c_str(), k + 1);
      panel.id = id;
      panel.type = static_cast<int>(t);
      panel.face = static_cast<int>(package.panels.size());
      panel.sequence = panel.face + 1;
      // Spread the back panels: panel k is back when it is among the evenly spaced back slots.
      const int backs = specs[t].back;
      panel.is_back = backs > 0 && (k * backs) / type.count != ((k + 1) * backs) / type.count;
      type.panels.push_back(static_cast<int>(package.panels.size()));
      package.panels.push_back(panel);
      ++next[t];
    }
  }
  return package;
}

CanonicalTriangle draw_equilateral() { return {1.2, 0.6, 1.2 * std::sqrt(3.0) / 2.0}; }
CanonicalTriangle draw_long_thin() { return {2.4, 1.55, 0.35}; }
CanonicalTriangle draw_right() { return {1.5, 0.0, 0.9}; }
CanonicalTriangle draw_obtuse() { return {1.0, 1.45, 0.42}; }

Package draw_sample_package() {
  return draw_package({{draw_equilateral(), 40, 0},
                       {draw_long_thin(), 30, 6},
                       {draw_right(), 10, 5},
                       {draw_obtuse(), 3, 2}});
}

}  // namespace tessella::testing
