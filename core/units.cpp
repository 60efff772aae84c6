#include "core/units.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/errors.h"

namespace tessella {
namespace {

struct NumberAndSuffix {
  double number;
  std::string suffix;
};

NumberAndSuffix split_number(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double number = std::strtod(begin, &end);
  // strtod also reads hexadecimal ("0x1p3"), which no one means by a length.
  const bool is_hex = std::string(begin, static_cast<const char*>(end)).find_first_of("xX") != std::string::npos;
  if (end == begin || !std::isfinite(number) || is_hex)
    throw InvalidInput(what + " '" + text + "' is not a number with a unit");
  std::string suffix(end);
  while (!suffix.empty() && std::isspace(static_cast<unsigned char>(suffix.front()))) suffix.erase(0, 1);
  return {number, suffix};
}

// A bare number is refused: read as model units it was 1000× off whenever the user thought in
// millimetres and the model was in metres (issue 20). The message shows the fix.
[[noreturn]] void throw_needs_unit(const std::string& what, const std::string& text, bool allow_percent) {
  throw InvalidInput(what + " '" + text + "' needs a unit: " + text + "mm, " + text + "m" +
                     (allow_percent ? ", or a share of the bounding-box diagonal such as 0.05%" : " or " + text + "in"));
}

// The unit after a number, named with the option or field it was given for ("--joint '3MM':
// unknown length unit 'MM' …"), so that a message never leaves the user guessing which one.
LengthUnit unit_of(const std::string& what, const std::string& text, const std::string& suffix) {
  try {
    return parse_length_unit(suffix);
  } catch (const InvalidInput& error) {
    throw InvalidInput(what + " '" + text + "': " + error.what() + ", e.g. 3mm");
  }
}

// A length past what a double holds in millimetres (1e308 m) is no length.
double finite_or_refused(double value, const std::string& what, const std::string& text) {
  if (!std::isfinite(value)) throw InvalidInput(what + " '" + text + "' is too large to be a length");
  return value;
}

}  // namespace

double metres_per_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return 1.0;
    case LengthUnit::mm: return 0.001;
    case LengthUnit::cm: return 0.01;
    case LengthUnit::in: return 0.0254;
    case LengthUnit::ft: return 0.3048;
  }
  return 1.0;
}

LengthUnit parse_length_unit(const std::string& text) {
  if (text == "m") return LengthUnit::m;
  if (text == "mm") return LengthUnit::mm;
  if (text == "cm") return LengthUnit::cm;
  if (text == "in") return LengthUnit::in;
  if (text == "ft") return LengthUnit::ft;
  throw InvalidInput("unknown length unit '" + text + "' (expected m, mm, cm, in or ft)");
}

std::string unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return "m";
    case LengthUnit::mm: return "mm";
    case LengthUnit::cm: return "cm";
    case LengthUnit::in: return "in";
    case LengthUnit::ft: return "ft";
  }
  return "m";
}

Tolerance parse_tolerance(const std::string& text, LengthUnit model_unit, const std::string& name) {
  const auto [number, suffix] = split_number(text, name);
  if (!(number > 0)) throw InvalidInput(name + " '" + text + "' must be positive");
  if (suffix == "%") return {number / 100.0, true};
  if (suffix.empty()) throw_needs_unit(name, text, true);
  const LengthUnit unit = unit_of(name, text, suffix);
  return {finite_or_refused(number * metres_per_unit(unit) / metres_per_unit(model_unit), name, text), false};
}

double parse_length_mm(const std::string& text, const std::string& name) {
  const auto [number, suffix] = split_number(text, name);
  if (number < 0) throw InvalidInput(name + " '" + text + "' must not be negative");
  if (suffix.empty()) {
    if (number == 0) return 0.0;  // zero is zero in every unit
    throw_needs_unit(name, text, false);
  }
  return finite_or_refused(number * metres_per_unit(unit_of(name, text, suffix)) * 1000.0, name, text);
}

double parse_length_option(const std::string& flag, const std::string& text, bool allow_zero) {
  const double mm = parse_length_mm(text, flag);
  if (!(mm > 0) && !(allow_zero && mm == 0))
    throw InvalidInput(flag + " '" + text + "' must be " + (allow_zero ? "non-negative" : "positive"));
  return mm;
}

Tolerance parse_tolerance_option(const std::string& flag, const std::string& text, LengthUnit units) {
  return parse_tolerance(text, units, flag);
}

}  // namespace tessella
