#include "fabricate/numbered_id.h"

#include <algorithm>

namespace tessella {

std::string numbered_id(const std::string& prefix, int number, int min_digits, int largest) {
  const int width = std::max<int>(min_digits, static_cast<int>(std::to_string(std::max(largest, 0)).size()));
  std::string digits = std::to_string(number);
  if (static_cast<int>(digits.size()) < width) digits.insert(0, width - digits.size(), '0');
  return prefix + digits;
}

}  // namespace tessella
