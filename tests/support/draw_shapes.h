#pragma once
#include <vector>

#include "core/units.h"
#include "fabricate/package.h"

namespace tessella::testing {

/// One panel type for a hand-built package: its canonical triangle (model units) and how many of
/// its panels face front and back.
struct DrawTypeSpec {
  CanonicalTriangle shape;
  int front = 1;
  int back = 0;
};

/// A package holding only what drawings and cutting plans read: types T01… in the given order
/// (with count, hands, area, edge lengths and angles computed here), and panels "T01-0001"…
/// interleaved across types in Package::panels (so code must follow PanelType::panels), back
/// panels spread among the front ones. JobInfo keeps its defaults except units and project.
Package draw_package(const std::vector<DrawTypeSpec>& types, LengthUnit units = LengthUnit::m);

/// Representative shapes, metres: equilateral with 1.2 m sides; a long thin scalene triangle
/// (2.4 m base, 0.35 m high); a right triangle (1.5 m × 0.9 m legs, right angle at c0); an obtuse
/// one (apex beyond c1).
CanonicalTriangle draw_equilateral();
CanonicalTriangle draw_long_thin();
CanonicalTriangle draw_right();
CanonicalTriangle draw_obtuse();

/// The four shapes above with 40/0, 30/6, 10/5 and 3/2 front/back panels.
Package draw_sample_package();

}  // namespace tessella::testing
