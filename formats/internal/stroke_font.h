#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace tessella::internal {

/// Single-stroke vector text for etching and engraving (machines ignore TEXT entities): the
/// characters A–Z, 0–9, '-' and space (lower case is drawn as upper case) on a 4 × 6 grid, with
/// one grid unit of 1/6 of the cap height and an advance of 6 units. Returns the polylines of
/// `text` with its baseline from `origin` along +x, scaled to `cap_height_mm`; `centred` puts
/// the text's middle (horizontally and vertically) at `origin` instead. Throws InvalidInput for
/// other characters. A closed polyline repeats its first point at the end.
std::vector<std::vector<Eigen::Vector2d>> stroke_text(const std::string& text,
                                                      const Eigen::Vector2d& origin,
                                                      double cap_height_mm, bool centred = false);

/// Width of `text` in stroke_text at `cap_height_mm` (without the trailing spacing).
double stroke_text_width_mm(const std::string& text, double cap_height_mm);

}  // namespace tessella::internal
