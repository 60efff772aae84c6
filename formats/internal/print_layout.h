#pragma once
#include <vector>

namespace tessella::internal {

/// One column of a table as it prints: its width in Excel's character units and whether it prints
/// by default (reference columns — coordinates, quaternions — are collapsed in an outline and do not).
struct PrintColumn {
  double width = 9.0;
  bool is_printed = true;
  bool starts_group = false;  ///< the first column of a logical group: a new page across when it prints
};

/// What the table holds down the page.
struct PrintRows {
  long data_rows = 0;
  double header_height_pt = 15.0;  ///< the header row, repeated on every page
  double row_height_pt = 15.0;
};

/// How a table prints on A4: orientation, the one scale of every page, the column breaks.
struct PrintLayout {
  bool is_landscape = true;
  int scale_pct = 100;
  std::vector<int> column_breaks;  ///< zero-based first column of each page across after the first
  long pages_across = 1;           ///< of the printed columns
  long pages_down = 1;
  long pages() const { return pages_across * pages_down; }
};

/// Lowest print scale: libxlsxwriter's 11 pt Calibri prints at 11 × 0.65 = 7.15 pt, so no text of
/// the schedule prints below 7 pt, with room for LibreOffice's rounding to twips (64 % gave 7.003 pt).
inline constexpr int kMinPrintScalePct = 65;

/// Page margins of every sheet, inches: left/right, top/bottom (the page header and footer sit in them).
inline constexpr double kSideMarginIn = 0.4;
inline constexpr double kTopBottomMarginIn = 0.6;

/// Printed width at 100 %, in points, of a column libxlsxwriter is given `width` (Excel's
/// character units; it stores the width with 5 px of padding, 7.71 for 7): 7 pt per stored unit,
/// what LibreOffice prints (measured: stored 11.71 → 82.0 pt, 7.71 → 54.0 pt). Excel prints the same
/// column narrower (7 px a unit: 5.25 pt), so a page's columns fit in both.
double printed_width_pt(double width);

/// The print layout of a table on A4 at a scale of kMinPrintScalePct…100 %: the one with fewest
/// pages (the printed columns split into pages across, the first column repeated on each, a new
/// page at every `starts_group` column, rows down with the header repeated), of those the largest
/// scale, then landscape. Breaks are placed over every column, printed or not, at the group starts
/// and wherever a group is wider than a page, so a collapsed column group prints on pages of its
/// own once expanded. Deterministic; throws nothing.
PrintLayout print_layout(const std::vector<PrintColumn>& columns, const PrintRows& rows);

}  // namespace tessella::internal
