#pragma once
#include <vector>

#include "fabricate/internal/plane_geometry.h"
#include "fabricate/internal/strip_packer.h"

namespace tessella::internal {

struct Segment {
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();
};

/// The cut sequence of a packed sheet in its sheet-direction frame (u along the strips, v across,
/// the sheet [0, length] × [0, band]), docs/design.md §8.5: the four trims (none when the margin is
/// 0), the strip lines bottom to top, then strip by strip and part by part left to right each
/// part's right edge (the cut that frees it from the rest of the strip) and its left edge. Every
/// cut is its line extended both ways to the nearest sheet edge or earlier cut; an edge that
/// already lies on a cut (a base on its strip line) adds none.
std::vector<Segment> sheet_cuts(const PackedSheet& sheet, const StripPacker& packer, double margin_mm);

}  // namespace tessella::internal
