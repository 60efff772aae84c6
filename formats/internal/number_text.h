#pragma once
#include <string>

namespace tessella::internal {

/// "12.5" style numbers for people (drawings, report, PDF): fixed decimals, trailing zeros kept,
/// "-0.0" printed as "0.0", "n/a" for a value that is not finite. Locale-independent.
std::string fixed(double value, int decimals);

}  // namespace tessella::internal
