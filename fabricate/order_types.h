#pragma once
#include <vector>

#include "optimize/panelization.h"

namespace tessella {

/// The type order of docs/design.md §8.1: panel count descending, then area descending, then the
/// canonical coordinates x1, x2, y2 ascending, then the type's index — a total, deterministic
/// order. Returns order[rank] = index into panelization.types; rank 0 is named T01.
/// Preconditions: type_of_face indices in range.
std::vector<int> order_types(const Panelization& panelization);

}  // namespace tessella
