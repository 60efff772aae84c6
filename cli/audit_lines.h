#pragma once
#include <string>
#include <vector>

#include "core/units.h"
#include "fabricate/package.h"

namespace tessella {

/// The audit's checks as the first lines of `fabricate`, `run` and `audit`, one line each, in
/// millimetres: the joint tolerance ε, the surface tolerance, the physical joint width (clashes and
/// the allowed glass-to-glass range); each says PASS or FAIL and the figure it was judged on.
std::vector<std::string> audit_check_lines(const AuditSummary& audit, LengthUnit units);

}  // namespace tessella
