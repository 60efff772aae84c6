#include "cli/repeat_share_text.h"

#include <cstdio>

namespace tessella {

std::string repeat_share_text(const RepeatShare& repeat) {
  char text[160];
  std::snprintf(text, sizeof text, "%d %s repeated, %d unique %s, %.1f %% of panels repeat",
                repeat.types_repeated, repeat.types_repeated == 1 ? "type" : "types",
                repeat.unique_panels, repeat.unique_panels == 1 ? "panel" : "panels",
                repeat.repeat_share * 100.0);
  return text;
}

}  // namespace tessella
