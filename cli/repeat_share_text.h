#pragma once
#include <string>

#include "fabricate/repeat_share.h"

namespace tessella {

/// The repeat figures as the summary lines of `rationalize`, `run`, `fabricate` and `audit` state
/// them beside the type count: "11 types repeated, 4 unique panels, 96.4 % of panels repeat"
/// (the share as a percentage with one decimal).
std::string repeat_share_text(const RepeatShare& repeat);

}  // namespace tessella
