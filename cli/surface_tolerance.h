#pragma once
#include <string>

#include "core/units.h"

namespace tessella {

/// One `--surface-tolerance` value, as `fair` and `rationalize` take it: "50mm", "0.1%" (of the
/// input's diagonal), a bare number (model units) or "none" (returned as {0, false}: no bound).
/// Throws InvalidInput naming the flag and the text.
Tolerance parse_surface_tolerance(const std::string& text, LengthUnit units);

}  // namespace tessella
