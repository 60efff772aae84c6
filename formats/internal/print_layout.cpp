#include "formats/internal/print_layout.h"

#include <algorithm>
#include <cmath>

namespace tessella::internal {
namespace {

// A4 in points, and what the margins leave of it.
constexpr double kA4ShortPt = 595.28, kA4LongPt = 841.89;
constexpr double kPointsPerInch = 72.0;
// LibreOffice's and Excel's column widths round to whole pixels and twips: a page is filled to
// 98 % of its width so a group measured to fit does not spill its last column onto a page of its own.
constexpr double kWidthSafety = 0.98;

struct Page {
  double width_pt = 0.0;   // at 100 %
  double height_pt = 0.0;  // at 100 %
};

Page usable_page(bool is_landscape, int scale_pct) {
  const double across = is_landscape ? kA4LongPt : kA4ShortPt;
  const double down = is_landscape ? kA4ShortPt : kA4LongPt;
  const double scale = scale_pct / 100.0;
  return {(across - 2.0 * kSideMarginIn * kPointsPerInch) * kWidthSafety / scale,
          (down - 2.0 * kTopBottomMarginIn * kPointsPerInch) / scale};
}

// Splits `indices` (ascending) into pages of at most `budget_pt`, the first column (index 0)
// repeated on every page but its own; a group start opens a new page. Returns each page's first
// column after the first page's.
std::vector<int> pack(const std::vector<PrintColumn>& columns, const std::vector<int>& indices, double budget_pt,
                      bool break_first) {
  const double repeated = columns.empty() ? 0.0 : printed_width_pt(columns[0].width);
  std::vector<int> breaks;
  double used = 0.0;
  bool page_empty = true;
  for (size_t i = 0; i < indices.size(); ++i) {
    const int c = indices[i];
    const double w = printed_width_pt(columns[c].width);
    const bool must_break = (i == 0 && break_first) || (!page_empty && columns[c].starts_group);
    if (must_break || (!page_empty && used + w > budget_pt)) {
      breaks.push_back(c);
      used = c == 0 ? 0.0 : repeated;
      page_empty = true;
    }
    used += w;
    page_empty = false;
  }
  return breaks;
}

PrintLayout layout_at(const std::vector<PrintColumn>& columns, const PrintRows& rows, bool is_landscape,
                      int scale_pct) {
  const Page page = usable_page(is_landscape, scale_pct);
  std::vector<int> printed, trailing;
  int last_printed = -1;
  for (int c = 0; c < static_cast<int>(columns.size()); ++c)
    if (columns[c].is_printed) printed.push_back(c), last_printed = c;
  for (int c = last_printed + 1; c < static_cast<int>(columns.size()); ++c) trailing.push_back(c);
  PrintLayout layout;
  layout.is_landscape = is_landscape;
  layout.scale_pct = scale_pct;
  layout.column_breaks = pack(columns, printed, page.width_pt, false);
  layout.pages_across = static_cast<long>(layout.column_breaks.size()) + 1;
  // Collapsed columns after the printed ones get pages of their own when expanded.
  for (int c : pack(columns, trailing, page.width_pt, !printed.empty())) layout.column_breaks.push_back(c);
  const long per_page =
      std::max(1L, static_cast<long>(std::floor((page.height_pt - rows.header_height_pt) / rows.row_height_pt)));
  layout.pages_down = std::max(1L, (rows.data_rows + per_page - 1) / per_page);
  return layout;
}

}  // namespace

// libxlsxwriter stores a width w as the whole pixels (7 per unit) plus Excel's 5 px of padding,
// in units again; LibreOffice prints 7 pt per stored unit.
double printed_width_pt(double width) { return 7.0 * std::trunc(7.0 * width + 5.0) / 7.0; }

PrintLayout print_layout(const std::vector<PrintColumn>& columns, const PrintRows& rows) {
  PrintLayout best;
  bool found = false;
  for (int scale = 100; scale >= kMinPrintScalePct; --scale)
    for (const bool is_landscape : {true, false}) {
      const PrintLayout candidate = layout_at(columns, rows, is_landscape, scale);
      if (!found || candidate.pages() < best.pages()) best = candidate, found = true;
    }
  return best;
}

}  // namespace tessella::internal
