#pragma once
#include <climits>
#include <string>

#include "optimize/rationalize_options.h"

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

/// The ranges of rationalize's numeric settings (package/rationalize_settings.h): the library's
/// bounds (RationalizeLimits) where a user may go as far, narrower where a value past them means
/// nothing to a user (a crease angle below 1°, a stall of more than 100000 iterations).
namespace rationalize_range {
using Limits = RationalizeLimits;
inline constexpr CountRange types{Limits::min_types, INT_MAX};
inline constexpr CountRange max_types{Limits::min_types, INT_MAX};  ///< or 0 in the settings: the default cap
inline constexpr CountRange max_iterations{1, INT_MAX};
inline constexpr CountRange stall_iterations{1, 100000};
inline constexpr NumberRange merge_budget{.min = Limits::min_merge_budget};
inline constexpr NumberRange custom_share{.min = Limits::min_custom_share, .max = Limits::max_custom_share, .max_open = true};
inline constexpr NumberRange fairness{.min = Limits::min_fairness, .max = Limits::max_fairness};
inline constexpr NumberRange proximity_weight{.min = Limits::min_weight};  ///< alpha and beta
inline constexpr NumberRange crease_angle{.min = 1.0, .max = 180.0};  ///< degrees; 180: no creases
inline constexpr NumberRange remesh_direction{.min = -360.0, .max = 360.0};  ///< degrees
}  // namespace rationalize_range

}  // namespace tessella
