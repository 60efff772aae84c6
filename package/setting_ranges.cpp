#include "package/setting_ranges.h"

#include <cmath>

#include "core/shown_number.h"

namespace tessella {
bool within(const NumberRange& r, double value) {
  if (!std::isfinite(value)) return false;
  const bool low = r.min_open ? !(value > r.min) : !(value >= r.min);
  const bool high = r.max_open ? !(value < r.max) : !(value <= r.max);
  return !low && !high;
}

bool within(const CountRange& r, long long value) { return value >= r.min && value <= r.max; }

std::string range_text(const NumberRange& r) {
  const auto bound = [](double x) { return std::abs(x) >= 1e308 ? std::string("") : shown_number(x, 3); };
  if (r.min > -1e308 && r.max < 1e308)
    return std::string(r.min_open ? "above " : "at least ") + bound(r.min) + " and " +
           (r.max_open ? "below " : "at most ") + bound(r.max);
  if (r.min > -1e308) return std::string(r.min_open ? "above " : "at least ") + bound(r.min);
  if (r.max < 1e308) return std::string(r.max_open ? "below " : "at most ") + bound(r.max);
  return "finite";
}

std::string range_text(const CountRange& r) {
  if (r.max >= INT_MAX) return "at least " + std::to_string(r.min);
  return "between " + std::to_string(r.min) + " and " + std::to_string(r.max);
}

}  // namespace tessella
