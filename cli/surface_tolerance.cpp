#include "cli/surface_tolerance.h"

#include "core/errors.h"

namespace tessella {

Tolerance parse_surface_tolerance(const std::string& text, LengthUnit units) {
  if (text == "none") return {0.0, false};
  try {
    return parse_tolerance(text, units);
  } catch (const InvalidInput& error) {
    throw InvalidInput("--surface-tolerance '" + text + "': " + error.what() + " (or give none)");
  }
}

}  // namespace tessella
