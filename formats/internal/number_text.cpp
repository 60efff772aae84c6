#include "formats/internal/number_text.h"

#include <charconv>
#include <cmath>

namespace tessella::internal {

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char text[400];  // std::to_chars is printf's "%.*f", without its locale and format parsing
  std::string s(text, std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals).ptr);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace tessella::internal
