#pragma once
#include <string>
#include <vector>

namespace tessella::internal {

/// The report's units: millimetres and square metres per model unit, and ε in millimetres.
struct ReportUnits {
  double mm = 1000.0, m2 = 1.0, eps_mm = 0.0;
};

/// Round-trip-enough digits ("%.12g") for data-value attributes that tests and tools read back;
/// "NaN" for a value that is not finite.
std::string exact(double value);

/// An SVG coordinate: two decimals.
std::string px(double value);

/// 1-2-5 steps covering [lo, hi] with about `target` intervals ({lo} when the range is empty).
std::vector<double> nice_ticks(double lo, double hi, int target);

/// A tick's label: "%g".
std::string tick_label(double value);

}  // namespace tessella::internal
