#pragma once
#include <string>
#include <vector>

#include "fabricate/cutting_plan.h"

namespace tessella {

/// Checks the glass rule of docs/design.md §8.5 on one sheet of a cutting plan, to `tolerance_mm`:
/// every cut (SheetLayout::cuts, in order) starts and ends on the sheet's outline or on an earlier
/// cut, no cut enters a part's interior, and every edge of every part lies on a cut. Returns the
/// problems found, one line each naming the cut or part (empty: the sheet can be scored and broken
/// as drawn).
std::vector<std::string> check_cut_rule(const SheetLayout& sheet, double tolerance_mm = 0.01);

}  // namespace tessella
