#pragma once
#include <string>

#include "formats/write_schedule_xlsx.h"

namespace tessella::internal {

/// Excel's row limit per worksheet (header row included): 2^20.
inline constexpr long kExcelMaxRows = 1048576;

/// write_schedule_xlsx with `max_rows_per_sheet` (≥ 2, header included) in place of Excel's limit,
/// so tests reach the continuation sheets ("Joints (2)", …) with small packages.
void write_schedule_xlsx_with_sheet_rows(const std::string& path, const Package& package,
                                         const ScheduleOptions& options, long max_rows_per_sheet);

}  // namespace tessella::internal
