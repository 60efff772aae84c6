#pragma once
#include <string>

#include "optimize/fair_skew.h"

namespace tessella {

/// `--mapping` (Python's mapping=): min, reflection, rotation or parallelogram. Throws
/// InvalidInput "--mapping 'x' must be min, reflection, rotation or parallelogram".
SkewMapping parse_skew_mapping(const std::string& text);

/// `--pin-angle` (Python's pin_angle_deg): a boundary turning angle strictly between 0 and 180
/// degrees makes a corner. Throws InvalidInput naming the flag otherwise.
void check_pin_angle(double degrees);

}  // namespace tessella
