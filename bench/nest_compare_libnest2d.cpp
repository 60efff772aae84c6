// libnest2d's half of bench/nest_compare.cpp, compiled as C++17: Debian's libnest2d 5.0 has
// comparison operators that C++20's rewritten candidates make ambiguous. Only std types cross.
#include <array>
#include <cmath>
#include <vector>

#include <libnest2d/libnest2d.hpp>

/// Nests the triangles (x0 y0 x1 y1 x2 y2, mm, counter-clockwise) on width × height bins at least
/// `distance_mm` apart with libnest2d's defaults (NFP placer, first-fit selection); returns the bins.
std::size_t libnest2d_bins(const std::vector<std::array<double, 6>>& triangles, double width_mm, double height_mm,
                           double distance_mm) {
  constexpr double unit = 100.0;  // 0.01 mm integer coordinates
  const auto at = [&](double v) { return static_cast<ClipperLib::cInt>(std::llround(v * unit)); };
  std::vector<libnest2d::Item> items;
  for (const auto& t : triangles) {
    // Clockwise and closed, as the clipper backend wants.
    std::vector<ClipperLib::IntPoint> ring{{at(t[0]), at(t[1])}, {at(t[4]), at(t[5])}, {at(t[2]), at(t[3])},
                                           {at(t[0]), at(t[1])}};
    items.emplace_back(ring);
  }
  const libnest2d::Box bin(static_cast<libnest2d::Coord>(width_mm * unit),
                           static_cast<libnest2d::Coord>(height_mm * unit));
  return libnest2d::nest(items, bin, static_cast<libnest2d::Coord>(distance_mm * unit));
}
