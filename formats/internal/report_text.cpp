#include "formats/internal/report_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "formats/internal/number_text.h"

namespace tessella::internal {

std::string exact(double value) {
  if (!std::isfinite(value)) return "NaN";
  char text[64];  // "%.12g"
  return std::string(
      text, std::to_chars(text, text + sizeof text, value, std::chars_format::general, 12).ptr);
}

std::string px(double value) { return fixed(value, 2); }

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

std::string tick_label(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace tessella::internal
