#pragma once
#include <string>

namespace tessella {

/// `value` with `digits` significant digits (printf %.*g): how messages show a number.
std::string shown_number(double value, int digits = 6);

}  // namespace tessella
