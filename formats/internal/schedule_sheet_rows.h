#pragma once
#include <string>

#include "formats/write_schedule_xlsx.h"

namespace tessella::internal {

/// Excel's row limit per worksheet (header row included): 2^20.
inline constexpr long kExcelMaxRows = 1048576;

/// Panel count from which the workbook is written with ZIP64 records (libxlsxwriter's use_zip64):
/// a schedule of a few million panels passes the 4 GiB of a plain ZIP.
inline constexpr long kZip64FromPanels = 1000000;

/// write_schedule_xlsx with `max_rows_per_sheet` (≥ 2, header included) in place of Excel's limit,
/// so tests reach the continuation sheets ("Joints (2)", …) with small packages, and with ZIP64
/// forced on or off (default: from kZip64FromPanels), so tests reach the ZIP64 records too.
void write_schedule_xlsx_with_sheet_rows(const std::string& path, const Package& package, const CuttingPlan& plan,
                                         const ScheduleOptions& options, long max_rows_per_sheet,
                                         int zip64 = -1);

}  // namespace tessella::internal
