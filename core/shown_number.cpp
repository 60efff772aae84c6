#include "core/shown_number.h"

#include <cstdio>

namespace tessella {

std::string shown_number(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace tessella
