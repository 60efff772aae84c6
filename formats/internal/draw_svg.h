#pragma once
#include <array>
#include <string>

#include "formats/internal/draw_model.h"
#include "formats/write_drawings.h"

namespace tessella::internal {

/// `drawing` as an SVG 1.1 document valid against the SVG 1.1 DTD: width and height in mm with a
/// viewBox of the same numbers (1 user unit = 1 mm) covering `page` ({min_x, min_y, max_x, max_y}
/// in drawing mm); y is flipped in the coordinates themselves (no transform), one `<g id=…>` per
/// layer in draw_layers order, named as in the DXF. Numbers are printed with fixed decimals, so
/// the text is deterministic.
std::string svg_document(const Drawing& drawing, const std::array<double, 4>& page,
                         const SvgColours& colours, const std::string& title);

}  // namespace tessella::internal
