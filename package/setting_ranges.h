#pragma once
#include <climits>
#include <string>

namespace tessella {

/// The range a numeric setting must lie in. Every front end checks a setting against the same
/// range (the CLI's flag validators, Python's keywords: check_rationalize_settings), so that a
/// value is refused alike wherever it is given.
struct NumberRange {
  double min = -1e308, max = 1e308;
  bool min_open = false, max_open = false;  ///< the bound itself is excluded
};

/// A whole-number setting's range, both bounds included.
struct CountRange {
  long long min = 0, max = INT_MAX;
};

bool within(const NumberRange& range, double value);  ///< false for NaN and ±∞
bool within(const CountRange& range, long long value);

/// "at least 0 and at most 1", "above 0", "below 1", "finite".
std::string range_text(const NumberRange& range);
/// "at least 1" (no upper bound below INT_MAX) or "between 1 and 100000".
std::string range_text(const CountRange& range);

/// The ranges of rationalize's numeric settings (package/rationalize_settings.h).
namespace rationalize_range {
inline constexpr CountRange types{1, INT_MAX};
inline constexpr CountRange max_types{1, INT_MAX};  ///< or 0 in the settings: the default cap
inline constexpr CountRange max_iterations{1, INT_MAX};
inline constexpr CountRange stall_iterations{1, 100000};
inline constexpr NumberRange merge_budget{.min = 0.0};
inline constexpr NumberRange custom_share{.min = 0.0, .max = 1.0, .max_open = true};
inline constexpr NumberRange fairness{.min = 0.0, .max = 1.0};
inline constexpr NumberRange proximity_weight{.min = 0.0};  ///< alpha and beta
inline constexpr NumberRange crease_angle{.min = 1.0, .max = 180.0};  ///< degrees; 180: no creases
inline constexpr NumberRange remesh_direction{.min = -360.0, .max = 360.0};  ///< degrees
}  // namespace rationalize_range

}  // namespace tessella
