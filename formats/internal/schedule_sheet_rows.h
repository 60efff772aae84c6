#pragma once
#include <cstdint>
#include <string>

#include "formats/write_schedule_xlsx.h"

namespace tessella::internal {

/// Excel's row limit per worksheet (header row included): 2^20.
inline constexpr long kExcelMaxRows = 1048576;

/// write_schedule_xlsx with `max_rows_per_sheet` (≥ 2, header included) in place of Excel's limit,
/// so tests reach the continuation sheets ("Joints (2)", …) with small packages; and with ZIP64
/// offsets for entries that start past `zip64_offsets_above` bytes instead of 4 GiB (a 5M-panel
/// schedule passes 4 GiB), so tests reach the ZIP64 records too.
void write_schedule_xlsx_with_sheet_rows(const std::string& path, const Package& package,
                                         const ScheduleOptions& options, long max_rows_per_sheet,
                                         std::uint64_t zip64_offsets_above = 0xFFFFFFFFu);

}  // namespace tessella::internal
