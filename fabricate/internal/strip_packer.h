#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "fabricate/internal/plane_geometry.h"

namespace tessella::internal {

/// A part in a strip, in the strip frame (x along the strip, y across it, the strip 0 ≤ y ≤ height):
/// type `type` standing on its cut edge `edge` (c_e → c_e+1) on the bottom line (up) or, turned
/// by 180°, hanging from the top line (down), its drawing frame moved by `x` along the strip.
struct StripSlot {
  int type = 0, edge = 0;
  bool is_down = false;
  double x = 0.0;
};

/// One strip across a sheet: its bottom line at `v0` (sheet-direction frame) and its height.
struct PackedStrip {
  double v0 = 0.0, height = 0.0;
  std::vector<StripSlot> slots;  ///< left to right
};

/// One sheet filled with strips. The sheet-direction frame has u along the strips (length
/// `length`) and v across them (`band`); along_y: u runs along the sheet's y side.
struct PackedSheet {
  bool along_y = false;
  double length = 0.0, band = 0.0;
  std::vector<PackedStrip> strips;
  double area_mm2 = 0.0;  ///< cut area of the parts placed
  int parts = 0;
};

/// The guillotine strip packer of cutting_plan (docs/design.md §8.5). In a strip, triangles stand on
/// one of their edges, alternately up and down; each part is slid along the strip against the parts
/// before it to exactly the kerf (last_contact) and kept right of the cut along the previous
/// parts' right edges, so that those cuts run from strip line to strip line, or to an earlier cut,
/// without entering a part. The contact of two orientations in a strip of a given height is
/// computed once (memo). Not for concurrent use: fill_sheet runs the two directions in parallel itself.
class StripPacker {
 public:
  /// `cut` holds every type's cut triangle (drawing frame, counter-clockwise), mm.
  StripPacker(std::vector<Tri> cut, double kerf_mm);

  /// Fills one sheet of width × height less `margin` on every side from `remaining` (parts left per
  /// type), in both sheet directions, and keeps the fuller one; takes the parts placed out of
  /// `remaining`. An empty result when no remaining part fits.
  PackedSheet fill_sheet(std::vector<int>& remaining, double width_mm, double height_mm, double margin_mm);

  /// Drawing frame → strip frame of a slot in a strip of `height` (bottom line at y = 0).
  Rigid slot_motion(const StripSlot& slot, double height) const;
  /// Whether type t fits a sheet of width × height less the margin on some edge, in some direction.
  bool fits(int type, double width_mm, double height_mm, double margin_mm) const;
  double cut_area(int type) const { return area_[type]; }
  const Tri& cut_triangle(int type) const { return cut_[type]; }
  int type_count() const { return static_cast<int>(cut_.size()); }

 private:
  struct Orientation;
  struct StripState;
  struct Candidate {
    int type, edge;
  };
  PackedSheet fill_direction(const std::vector<int>& remaining, double length, double band, double margin,
                             bool along_y);
  PackedStrip fill_strip(std::vector<int>& left, const std::vector<Candidate>& by_height, int height_key,
                         double u0, double u1, bool along_y, double& area);
  bool place(StripState& strip, int type, int edge, bool is_down, double& x);  ///< false: past the strip's end
  double contact(int a, int b, int height_key, bool along_y);
  Tri shape(int type, int edge, bool is_down, double height) const;

  std::vector<Tri> cut_;
  double kerf_;
  std::vector<double> area_;
  std::vector<std::array<Rigid, 3>> level_;     ///< per type and edge: edge on the x axis from 0, triangle above
  std::vector<std::array<Tri, 3>> up_;          ///< the cut triangle so moved
  std::vector<std::array<double, 3>> height_;   ///< per type and edge
  std::vector<std::array<double, 3>> extent_;   ///< width along the edge
  std::array<std::unordered_map<std::uint64_t, double>, 2> contacts_;  ///< per sheet direction
};

}  // namespace tessella::internal
