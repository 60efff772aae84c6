#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fabricate/package.h"

namespace tessella {

/// DXF flavour (`--dxf-version`): R2000 (AC1015) with closed LWPOLYLINEs, or R12 (AC1009) with
/// POLYLINE/VERTEX/SEQEND for old CNC and glass-table software.
enum class DxfVersion { r2000, r12 };

/// SVG colours per layer (CSS colour strings) and stroke widths in mm.
struct SvgColours {
  std::string cut = "#ff0000";      ///< red, as laser and water-jet software expect
  std::string outline = "#000000";  ///< DXF colour 7 (white on black screens, black on paper)
  std::string etch = "#0000ff";
  std::string label = "#008000";
  std::string dim = "#b08800";  ///< a yellow that stays readable on white
  double cut_stroke_mm = 0.1;   ///< hairline
  double stroke_mm = 0.25;
};

struct DrawingOptions {
  DxfVersion dxf_version = DxfVersion::r2000;
  SvgColours colours;
};

/// Writes one shop drawing per panel type (docs/architecture.md §5.12): `folder/T01.svg` and `folder/T01.dxf`,
/// 1:1 in mm in the type's drawing frame (c0 at the origin, c0→c1 along +x, counter-clockwise
/// seen from the front face). Layers: CUT (the cut outline, nominal inset by half the joint
/// width, as one closed 3-vertex polyline), OUTLINE (nominal), ETCH (single-stroke type ID and a
/// front-face arrow c0→c1), LABEL (corner names, quantities with the back-face panels listed
/// apart, area, title block: project, units, scale, tool version; no timestamps), DIM (edge
/// lengths and corner angles as LINE + TEXT); layer 0 stays empty. Every file is written
/// atomically; the same package gives the same bytes. Creates `folder` if missing. Returns the
/// files written. Throws IoError when a file cannot be written, InvalidInput for a type whose cut
/// outline vanishes (joint too wide).
std::vector<std::filesystem::path> write_drawings(const Package& package,
                                                  const std::filesystem::path& folder,
                                                  const DrawingOptions& options = {});

}  // namespace tessella
