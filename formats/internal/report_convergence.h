#pragma once
#include <ostream>

#include "fabricate/package.h"
#include "formats/internal/report_text.h"

namespace tessella::internal {

/// The report's "Convergence of the rationalization" section: the maximum and mean joint
/// deviation of every iteration of package.run.history on a logarithmic scale with ε, the iteration
/// whose panels the package holds marked when later ones were tried, and a caption of how the run
/// started, grew or merged and, when ε was missed, which cap ended it.
void write_convergence_section(std::ostream& s, const Package& package, const ReportUnits& units);

}  // namespace tessella::internal
