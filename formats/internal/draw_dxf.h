#pragma once
#include <filesystem>

#include "formats/internal/draw_model.h"
#include "formats/write_drawings.h"

namespace tessella::internal {

/// Writes `drawing` as DXF through dxflib's DL_Dxf, rendered in memory by a DL_WriterA that keeps
/// dxflib's ASCII format and written with write_file_atomically: header with $INSUNITS = 4 (mm), $MEASUREMENT = 1 (metric)
/// and the extents; tables VPORT, LTYPE, LAYER (0 and the five drawing layers with their colours),
/// STYLE, VIEW, UCS, APPID, DIMSTYLE, BLOCK_RECORD; the model and paper space blocks; entities
/// (LINE for two-point paths, LWPOLYLINE in R2000 or POLYLINE/VERTEX/SEQEND in R12, TEXT, and one
/// aligned DIMENSION per DrawDimension with its geometry in an anonymous block *Dn), all BYLAYER;
/// the OBJECTS section (R2000: dxflib's fixed one, with the owner handles it leaves out written in).
/// ezdxf recovers and audits both versions with no error and no fix. R12 leaves out what R12 does not know (block records,
/// objects, *Model_Space blocks, $MEASUREMENT). Throws IoError naming `path` on failure.
void write_dxf_drawing(const Drawing& drawing, const std::filesystem::path& path,
                       DxfVersion version);

}  // namespace tessella::internal
