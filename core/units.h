#pragma once
#include <string>

namespace tessella {

/// Length units a model may be given in (`--units`). Drawings and schedules are in millimetres,
/// the glTF in metres.
enum class LengthUnit { m, mm, cm, in, ft };

/// Metres per one unit.
double metres_per_unit(LengthUnit unit);

/// "m" → LengthUnit::m …; throws InvalidInput for anything else.
LengthUnit parse_length_unit(const std::string& text);

std::string unit_name(LengthUnit unit);

/// A tolerance: absolute in model units, or relative to the input's bounding-box diagonal
/// (docs/design.md §2). Every report states both forms.
struct Tolerance {
  double value = 0.0005;     ///< model units when absolute; a fraction (0.0005 = 0.05 %) when relative
  bool is_relative = true;

  /// The absolute value in model units for a model whose bounding-box diagonal is `diagonal`.
  double absolute(double diagonal) const { return is_relative ? value * diagonal : value; }
  /// The value as a fraction of `diagonal`.
  double relative(double diagonal) const { return is_relative ? value : value / diagonal; }
};

/// Parses "0.05%" (relative), "3mm", "0.003m", "0.25in" (absolute, converted to model units `unit`).
/// A bare number ("3") is refused, with a message showing "3mm, 3m or 3%": it is ambiguous, and
/// read as model units it is 1000× off for a user thinking in millimetres. Throws InvalidInput
/// when unparsable, not positive or without a unit.
/// `name` ("--tolerance") starts every message.
Tolerance parse_tolerance(const std::string& text, LengthUnit model_unit, const std::string& name = "tolerance");

/// Parses a length such as "12mm" or "0.5in" into millimetres. A bare number is refused except 0
/// (zero in every unit). Throws InvalidInput when unparsable, negative or without a unit.
double parse_length_mm(const std::string& text, const std::string& name = "length");

/// Length and tolerance settings given as text with a unit ("12mm", "0.05%"), as the CLI's flags
/// and the Python binding's keywords take them: the parsers above with the flag named in the
/// message. parse_length_option also refuses 0 unless allow_zero ("FLAG 'TEXT' must be positive").
double parse_length_option(const std::string& flag, const std::string& text, bool allow_zero);
Tolerance parse_tolerance_option(const std::string& flag, const std::string& text, LengthUnit units);

}  // namespace tessella
