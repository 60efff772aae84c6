#include "formats/internal/print_layout.h"

#include <gtest/gtest.h>

namespace tessella::internal {
namespace {

// A4 between the margins, points at 100 %, as the layout's own pages and the schedule test count.
double room_across_pt(const PrintLayout& layout) {
  const double paper = layout.is_landscape ? 841.89 : 595.28;
  return (paper - 2.0 * 72.0 * kSideMarginIn) * 100.0 / layout.scale_pct;
}

// Pages across as the printed columns fall between the breaks, the first column repeated.
std::vector<double> page_widths(const std::vector<PrintColumn>& columns, const PrintLayout& layout) {
  std::vector<int> starts{0};
  starts.insert(starts.end(), layout.column_breaks.begin(), layout.column_breaks.end());
  starts.push_back(static_cast<int>(columns.size()));
  std::vector<double> widths;
  for (size_t page = 0; page + 1 < starts.size(); ++page) {
    double width = 0.0;
    bool printed = false;
    for (int c = starts[page]; c < starts[page + 1]; ++c)
      if (columns[c].is_printed) width += printed_width_pt(columns[c].width), printed = true;
    if (!printed) continue;  // a page of collapsed columns: nothing prints until they are shown
    if (starts[page] > 0) width += printed_width_pt(columns[0].width);
    widths.push_back(width);
  }
  return widths;
}

TEST(PrintLayout, a_narrow_short_table_prints_on_one_page_at_full_size) {
  const PrintLayout layout = print_layout({{12}, {30}, {9}}, {.data_rows = 20});
  EXPECT_EQ(layout.pages(), 1);
  EXPECT_EQ(layout.scale_pct, 100);
  EXPECT_TRUE(layout.column_breaks.empty());
}

// 40 columns of 11 units (77 pt each, 3,080 pt in all) cannot print on one page at ≥ 65 %: the
// layout splits them into pages across, each within the paper, and never goes below 65 %
// (11 pt × 0.65 = 7.15 pt).
TEST(PrintLayout, a_wide_table_splits_into_pages_across_that_each_fit_the_paper) {
  const std::vector<PrintColumn> columns(40, PrintColumn{.width = 11});
  const PrintLayout layout = print_layout(columns, {.data_rows = 500});
  EXPECT_GE(layout.scale_pct, kMinPrintScalePct);
  EXPECT_LE(layout.scale_pct, 100);
  EXPECT_GT(layout.pages_across, 1);
  const std::vector<double> widths = page_widths(columns, layout);
  EXPECT_EQ(static_cast<long>(widths.size()), layout.pages_across);
  for (const double w : widths) EXPECT_LE(w, room_across_pt(layout));
}

// A group start opens a page; collapsed (unprinted) columns after the printed ones get pages of
// their own, which print nothing while they are hidden.
TEST(PrintLayout, groups_start_pages_and_collapsed_columns_add_no_printed_page) {
  std::vector<PrintColumn> columns(6, PrintColumn{.width = 8});
  for (int c = 0; c < 12; ++c) columns.push_back({.width = 10, .is_printed = false, .starts_group = c % 6 == 0});
  const PrintLayout layout = print_layout(columns, {.data_rows = 1000});
  EXPECT_EQ(layout.pages_across, 1);  // the six printed columns fit one page
  ASSERT_GE(layout.column_breaks.size(), 2u);
  EXPECT_EQ(layout.column_breaks[0], 6);   // the first collapsed group starts a page
  EXPECT_EQ(layout.column_breaks[1], 12);  // and so does the second
  EXPECT_EQ(page_widths(columns, layout).size(), 1u);
}

// Many rows of few columns: portrait holds more rows, so it wins at the lowest scale, and the
// page count is the rows a page holds at that scale.
TEST(PrintLayout, a_long_narrow_table_prints_portrait_at_the_lowest_scale) {
  const PrintLayout layout = print_layout({{10}, {10}, {10}}, {.data_rows = 5000});
  EXPECT_FALSE(layout.is_landscape);
  EXPECT_EQ(layout.scale_pct, kMinPrintScalePct);
  const double page_pt = (841.89 - 2.0 * 72.0 * kTopBottomMarginIn) * 100.0 / kMinPrintScalePct;
  const long rows_per_page = static_cast<long>((page_pt - 15.0) / 15.0);
  EXPECT_EQ(layout.pages_down, (5000 + rows_per_page - 1) / rows_per_page);
}

}  // namespace
}  // namespace tessella::internal
