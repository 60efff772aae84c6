#pragma once
#include <ostream>

#include "fabricate/package.h"
#include "formats/internal/report_text.h"

namespace tessella::internal {

/// The report's "Layouts side by side" section of a remeshed run (nothing for any other): the
/// architect's layout and the remeshed one, rationalized at the same tolerances, row by row from
/// rationalization.json's layout record; the architect's column says "not compared" when the run
/// skipped it. Every figure carries data-key (prefixed architect_ or remeshed_) and data-value.
void write_layouts_section(std::ostream& s, const Package& package, const ReportUnits& units);

}  // namespace tessella::internal
