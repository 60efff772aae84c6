#include "package/fair_settings.h"

#include "core/errors.h"

namespace tessella {

SkewMapping parse_skew_mapping(const std::string& text) {
  if (text == "min") return SkewMapping::min;
  if (text == "reflection") return SkewMapping::reflection;
  if (text == "rotation") return SkewMapping::rotation;
  if (text == "parallelogram") return SkewMapping::parallelogram;
  throw InvalidInput("--mapping '" + text + "' must be min, reflection, rotation or parallelogram");
}

void check_pin_angle(double degrees) {
  if (!(degrees > 0.0 && degrees < 180.0))
    throw InvalidInput("--pin-angle must lie strictly between 0 and 180 degrees");
}

}  // namespace tessella
