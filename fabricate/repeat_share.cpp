#include "fabricate/repeat_share.h"

#include <string>

#include "core/errors.h"

namespace tessella {

RepeatShare repeat_share(const std::vector<int>& type_of_face, int type_count) {
  if (type_count < 0)
    throw InvalidInput("repeat_share: type_count is " + std::to_string(type_count));
  std::vector<int> panels_of_type(type_count, 0);
  for (size_t f = 0; f < type_of_face.size(); ++f) {
    const int t = type_of_face[f];
    if (t < 0 || t >= type_count)
      throw InvalidInput("repeat_share: face " + std::to_string(f) + " has type index " +
                         std::to_string(t) + " out of range (" + std::to_string(type_count) +
                         " types)");
    ++panels_of_type[t];
  }
  RepeatShare share;
  for (int count : panels_of_type) {
    if (count >= 2) ++share.types_repeated;
    if (count == 1) ++share.unique_panels;
  }
  const int panels = static_cast<int>(type_of_face.size());
  // From the two integers: a reader recomputing it from panels.csv gets the same double.
  if (panels > 0) share.repeat_share = static_cast<double>(panels - share.unique_panels) / panels;
  return share;
}

}  // namespace tessella
