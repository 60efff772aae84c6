#include "formats/write_schedule_xlsx.h"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <array>
#include <map>
#include <cmath>
#include <filesystem>
#include <functional>
#include <system_error>

#include <xlsxwriter.h>

#include "core/errors.h"
#include "core/units.h"
#include "io/atomic_output.h"
#include "io/iso_date.h"
#include "formats/internal/package_preconditions.h"
#include "formats/internal/print_layout.h"
#include "formats/internal/schedule_sheet_rows.h"

namespace tessella {
namespace {

// 2000-01-01T00:00:00Z: the document date (docProps/core.xml), fixed so reruns are identical.
// libxlsxwriter 1.1 stamps every zip entry 1980-01-01 whatever the date, so this is all it takes.
constexpr time_t kDocumentDate = 946684800;

// Cell and sheet names as formulas spell them, by libxlsxwriter's own helpers.
std::string column_name(int col) {
  char name[LXW_MAX_COL_NAME_LENGTH];
  lxw_col_to_name(name, static_cast<lxw_col_t>(col), 0);
  return name;
}

// Quoted unless plain letters, digits, underscores and dots; quotes inside doubled.
std::string sheet_reference(const std::string& name) {
  const std::unique_ptr<char, decltype(&std::free)> quoted(lxw_quote_sheetname(name.c_str()), &std::free);
  return quoted ? std::string(quoted.get()) : name;
}

// "=FUNCTION(range,range,…)" over every sheet of a table.
std::string over_all(const char* function, const std::vector<std::string>& ranges) {
  std::string formula = std::string("=") + function + "(";
  for (size_t i = 0; i < ranges.size(); ++i) formula += (i ? "," : "") + ranges[i];
  return formula + ")";
}

// "=COUNTIF(range,criterion)+COUNTIF(…)": COUNTIF takes one range, so one term per sheet of a table.
std::string count_if_over_all(const std::vector<std::string>& ranges, const std::string& criterion) {
  std::string formula;
  for (const std::string& range : ranges)
    formula += (formula.empty() ? "=" : "+") + ("COUNTIF(" + range + "," + criterion + ")");
  return formula;
}

std::string cell(int row, int col) {
  char name[LXW_MAX_CELL_NAME_LENGTH];
  lxw_rowcol_to_cell(name, static_cast<lxw_row_t>(row), static_cast<lxw_col_t>(col));
  return name;
}

struct Formats {
  lxw_format* header = nullptr;
  lxw_format* mm = nullptr;        // lengths in mm
  lxw_format* unitless = nullptr;  // normals, quaternions, ratios
  lxw_format* area = nullptr;      // m²
  lxw_format* weight = nullptr;    // kg
  lxw_format* angle = nullptr;     // degrees
  lxw_format* percent = nullptr;   // numbers already in %
  lxw_format* share = nullptr;     // shares already in %, one decimal
  lxw_format* integer = nullptr;
  lxw_format* fail = nullptr;
  lxw_format* wrap = nullptr;      // prose that wraps inside its column
  lxw_format* spaced = nullptr;    // text after a right-aligned number: indented off it
  std::map<const lxw_format*, lxw_format*> top;  // each format's top-aligned twin (nullptr: the default's)
  std::string print_header;  // page header of every sheet: project, sheet name, issue date
};

struct Column {
  std::string header;
  lxw_format* format = nullptr;
  double width = 0.0;         // 0: from the header's longest word and the format's numbers
  bool is_reference = false;  // for software (coordinates, quaternions): collapsed, printed once expanded
  bool starts_group = false;  // the first column of a group that prints on pages of its own
  bool wraps = false;         // prose: wraps, and its row grows to show all of it
};

// A column for software, collapsed (`starts_group`: the first of a group printed on pages of its own).
Column reference(const std::string& header, lxw_format* format, bool starts_group = false) {
  return {.header = header, .format = format, .is_reference = true, .starts_group = starts_group};
}

// A column of prose that wraps.
Column prose(const std::string& header, double width) { return {.header = header, .width = width, .wraps = true}; }

// Excel row height of one line of 11 pt Calibri, points.
constexpr double kLineHeightPt = 15.0;

// Column width, in characters, for the widest number a format shows: "-1234567.890" mm (survey
// coordinates), "-0.123456", "1234.5678"; counts, shares and text need no more than 7.
double number_width(const lxw_format* format, const Formats& f) {
  if (format == f.mm) return 12.0;
  if (format == f.unitless) return 10.0;
  if (format == f.area || format == f.weight || format == f.percent) return 9.0;
  if (format == f.angle) return 8.5;
  return 7.0;
}

// A header wraps at spaces: its column needs its longest word, and as many lines as it takes.
double longest_word(const std::string& text) {
  size_t longest = 0, run = 0;
  for (const char c : text) {
    run = c == ' ' ? 0 : run + ((static_cast<unsigned char>(c) & 0xC0) != 0x80);  // UTF-8 characters
    longest = std::max(longest, run);
  }
  return static_cast<double>(longest);
}

// Lines a text takes wrapped at spaces in a column of `width` units: Calibri's letters average
// about 0.85 of the digit width that sizes a column; a word longer than a line takes its own lines.
int wrapped_lines(const std::string& text, double width) {
  const double per_line = std::max(1.0, (width - 1.0) / 0.85);
  int lines = 1;
  double used = 0.0, word = 0.0;
  const auto end_word = [&] {
    if (word == 0.0) return;
    if (used > 0.0 && used + 1.0 + word > per_line) ++lines, used = 0.0;
    if (used > 0.0) used += 1.0;
    for (used += word; used > per_line; used -= per_line) ++lines;
    word = 0.0;
  };
  for (const char c : text) {
    if (c == ' ')
      end_word();
    else
      word += (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // UTF-8 characters
  }
  end_word();
  return lines;
}

// One table filled row by row: a worksheet, continued on "NAME (2)", "NAME (3)", … with the
// header repeated when it outgrows `max_rows` (Excel's limit: 1,048,576 rows, header included).
// Every libxlsxwriter error becomes an IoError naming the file.
class SheetWriter {
 public:
  // A reference sheet (`is_reference_sheet`: one row per joint, node or member, for software) is
  // hidden, so printing the workbook prints the schedule a site reads; unhidden it prints as legibly.
  SheetWriter(lxw_workbook* workbook, const std::string& name, std::vector<Column> columns,
              const Formats& formats, const std::string& path, long max_rows, bool is_reference_sheet = false)
      : workbook_(workbook), name_(name), columns_(std::move(columns)), formats_(formats), path_(path),
        max_rows_(max_rows), is_reference_sheet_(is_reference_sheet) {
    for (Column& column : columns_) {
      if (column.width <= 0.0)
        column.width = std::max(number_width(column.format, formats_), longest_word(column.header) + 2.0);
      has_prose_ = has_prose_ || column.wraps;
    }
    open_sheet();
  }

  const std::string& name() const { return name_; }
  int row() const { return row_; }  // the data row being written on the current sheet; 1 is the first

  // `format` null: the column's. The Summary's value column mixes formats, so it passes one.
  void number(int col, double value, lxw_format* format = nullptr) {
    if (!std::isfinite(value)) return text(col, "n/a");
    make_room();
    check(worksheet_write_number(sheet_, row_, col, value, aligned(format ? format : columns_[col].format)));
  }
  void integer(int col, long value) { number(col, static_cast<double>(value)); }
  void text(int col, const std::string& value, lxw_format* format = nullptr) {
    make_room();
    const Column& column = columns_[col];
    if (column.wraps) row_lines_ = std::max(row_lines_, wrapped_lines(value, column.width));
    lxw_format* own = column.wraps ? formats_.wrap : column.format;
    check(worksheet_write_string(sheet_, row_, col, value.c_str(), aligned(format ? format : own)));
  }
  // A formula stored with the value it evaluates to, so readers that do not recalculate
  // (openpyxl, viewers, diff tools) see the number. Within-row references use row(), so a row's
  // first cell must not be a formula (that cell is what moves a full table to its next sheet).
  void formula(int col, const std::string& formula, double value, lxw_format* format = nullptr) {
    make_room();
    check(worksheet_write_formula_num(sheet_, row_, col, formula.c_str(),
                                      aligned(format ? format : columns_[col].format), value));
  }
  // A table with prose gives every row its height, so LibreOffice does not fit it taller than the
  // print layout counted on.
  void next_row() {
    if (has_prose_) check(worksheet_set_row(sheet_, row_, kLineHeightPt * row_lines_, nullptr));
    data_height_pt_.back() += kLineHeightPt * row_lines_;
    row_lines_ = 1;
    ++row_;
    ++data_rows_.back();
  }

  // The last sheet: header row and ID column frozen; one autofilter over the header and the data.
  void finish() {
    if (finished_) return;
    finish_sheet();
    finished_ = true;
  }

  // "Joints!I2:I1048576,'Joints (2)'!I2:I4001": column `col` of the data rows on every sheet of
  // the table (row 2 alone for an empty table, so formulas stay well-formed).
  std::vector<std::string> ranges(int col) const {
    std::vector<std::string> parts;
    for (size_t part = 0; part < data_rows_.size(); ++part) {
      const long rows = data_rows_[part];
      if (rows == 0 && part > 0) continue;
      parts.push_back(sheet_reference(sheet_name(part)) + "!" + column_name(col) + "2:" + column_name(col) +
                      std::to_string(std::max(rows, 1L) + 1));
    }
    return parts;
  }

 private:
  // In a table with wrapped prose every cell is top-aligned, so a row's figures stand beside the
  // first line of its text.
  lxw_format* aligned(lxw_format* format) const {
    if (!has_prose_) return format;
    const auto twin = formats_.top.find(format);
    return twin == formats_.top.end() ? format : twin->second;
  }

  std::string sheet_name(size_t part) const { return part == 0 ? name_ : name_ + " (" + std::to_string(part + 1) + ")"; }

  void open_sheet() {
    const std::string title = sheet_name(data_rows_.size());
    sheet_ = workbook_add_worksheet(workbook_, title.c_str());
    if (sheet_ == nullptr) throw IoError(path_ + ": cannot add worksheet " + title);
    data_rows_.push_back(0);
    data_height_pt_.push_back(0.0);
    row_ = 1;
    header_lines_ = 1;
    for (size_t c = 0; c < columns_.size(); ++c) {
      const Column& column = columns_[c];
      // Reference columns sit in a collapsed outline group: a [+] above the sheet shows them.
      lxw_row_col_options outline{.hidden = column.is_reference, .level = column.is_reference, .collapsed = 0};
      check(worksheet_set_column_opt(sheet_, c, c, column.width, nullptr, &outline));
      header_lines_ = std::max(header_lines_, wrapped_lines(column.header, column.width));
    }
    for (size_t c = 0; c < columns_.size(); ++c) {
      const bool ends_group = columns_[c].is_reference && (c + 1 == columns_.size() || !columns_[c + 1].is_reference);
      if (!ends_group) continue;
      lxw_row_col_options collapsed{.hidden = 0, .level = 0, .collapsed = 1};
      const double width = c + 1 < columns_.size() ? columns_[c + 1].width : LXW_DEF_COL_WIDTH;
      check(worksheet_set_column_opt(sheet_, c + 1, c + 1, width, nullptr, &collapsed));
    }
    check(worksheet_set_row(sheet_, 0, kLineHeightPt * header_lines_, nullptr));
    for (size_t c = 0; c < columns_.size(); ++c)
      check(worksheet_write_string(sheet_, 0, c, columns_[c].header.c_str(), formats_.header));
  }

  // Prints on A4 at one scale of at least kMinPrintScalePct (no text below 7 pt), orientation
  // and scale chosen for fewest pages (internal/print_layout), a page break before each column
  // group, the header row and the ID column on every page, and says on each page what it is.
  void page_setup() {
    std::vector<internal::PrintColumn> columns;
    for (const Column& column : columns_) columns.push_back({column.width, !column.is_reference, column.starts_group});
    const long rows = data_rows_.back();
    const internal::PrintLayout layout = internal::print_layout(
        columns, {.data_rows = rows,
                  .header_height_pt = kLineHeightPt * header_lines_,
                  .row_height_pt = rows > 0 ? data_height_pt_.back() / static_cast<double>(rows) : kLineHeightPt});
    if (layout.is_landscape)
      worksheet_set_landscape(sheet_);
    else
      worksheet_set_portrait(sheet_);
    worksheet_set_paper(sheet_, 9);  // A4
    worksheet_set_print_scale(sheet_, static_cast<uint16_t>(layout.scale_pct));
    if (!layout.column_breaks.empty()) {
      std::vector<lxw_col_t> breaks(layout.column_breaks.begin(), layout.column_breaks.end());
      breaks.push_back(0);
      check(worksheet_set_v_pagebreaks(sheet_, breaks.data()));
    }
    check(worksheet_repeat_rows(sheet_, 0, 0));
    check(worksheet_repeat_columns(sheet_, 0, 0));
    worksheet_outline_settings(sheet_, LXW_TRUE, LXW_TRUE, LXW_TRUE, LXW_FALSE);
    worksheet_set_margins(sheet_, internal::kSideMarginIn, internal::kSideMarginIn, internal::kTopBottomMarginIn,
                          internal::kTopBottomMarginIn);
    check(worksheet_set_header(sheet_, formats_.print_header.c_str()));
    check(worksheet_set_footer(sheet_, "&CPage &P of &N"));
    if (is_reference_sheet_) worksheet_hide(sheet_);
  }

  void finish_sheet() {
    page_setup();
    worksheet_freeze_panes(sheet_, 1, 1);
    check(worksheet_autofilter(sheet_, 0, 0, std::max(row_ - 1, 0), columns_.size() - 1));
  }

  // A full sheet continues on the next one when the first cell of another row arrives, so a table
  // that exactly fills its sheets gets no empty continuation.
  void make_room() {
    if (row_ < max_rows_) return;
    finish_sheet();
    open_sheet();
  }

  void check(lxw_error error) const {
    if (error != LXW_NO_ERROR)
      throw IoError(path_ + ": sheet " + sheet_name(data_rows_.size() - 1) + ": " + lxw_strerror(error));
  }

  lxw_workbook* workbook_;
  lxw_worksheet* sheet_ = nullptr;
  std::string name_;
  std::vector<Column> columns_;
  const Formats& formats_;
  std::string path_;
  long max_rows_;
  bool is_reference_sheet_;
  bool has_prose_ = false;  // a column wraps
  std::vector<long> data_rows_;         // per sheet of the table
  std::vector<double> data_height_pt_;  // per sheet of the table: its data rows' heights
  int row_ = 1;
  int row_lines_ = 1;     // lines of the row being written (wrapped prose)
  int header_lines_ = 1;  // lines of the wrapped header row
  bool finished_ = false;
};

void check_package(const Package& package) {
  internal::check_package_references(package, "schedule");
  internal::check_tolerance_positive(package, "schedule");
}

std::string joined_ids(const std::vector<int>& indices, const std::vector<Panel>& panels) {
  std::string text;
  for (int i : indices) text += (text.empty() ? "" : " ") + panels[i].id;
  return text;
}

class ScheduleWriter {
 public:
  ScheduleWriter(lxw_workbook* workbook, const Package& package, const ScheduleOptions& options,
                 const CuttingPlan& plan, const std::string& path, long max_rows)
      : workbook_(workbook), package_(package), options_(options), plan_(plan), path_(path), max_rows_(max_rows) {
    mm_ = 1000.0 * metres_per_unit(package.job.units);
    m2_ = metres_per_unit(package.job.units) * metres_per_unit(package.job.units);
    kg_per_m2_ = package.job.glass_thickness_mm / 1000.0 * options.glass_density_kg_m3;
    make_formats();
    for (size_t p = 0; p < package.panels.size(); ++p) order_.push_back(static_cast<int>(p));
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
      return package.panels[a].sequence < package.panels[b].sequence;
    });
    worst_joint_.assign(package.panels.size(), -1);
    panel_fails_.assign(package.panels.size(), false);
    for (size_t j = 0; j < package.joints.size(); ++j) {
      const Joint& joint = package.joints[j];
      for (int p : {joint.panel_a, joint.panel_b}) {
        if (worst_joint_[p] < 0 || joint.dev > package.joints[worst_joint_[p]].dev) worst_joint_[p] = static_cast<int>(j);
        if (!joint.pass) panel_fails_[p] = true;
      }
    }
  }

  void write() {
    // Summary first in the workbook, but its formulas read the other sheets: fill it last.
    // A score of rows: the Summary always stays on one sheet.
    SheetWriter summary(workbook_, "Summary", {prose("Item", 36), prose("Value", 68)}, f_, path_,
                        internal::kExcelMaxRows);
    write_types();
    write_panels();
    write_joints();
    write_nodes();
    write_members();
    write_cutting();
    write_legend();
    write_summary(summary);
  }

 private:
  void make_formats() {
    std::string project;
    for (const char c : package_.job.project_name) project += c == '&' ? std::string("&&") : std::string(1, c);
    f_.print_header = ("&L" + project + "&C&A&RIssued " + package_.job.issue_date + ", revision " +
                       package_.job.revision).substr(0, 250);
    f_.header = workbook_add_format(workbook_);
    format_set_bold(f_.header);
    format_set_bg_color(f_.header, 0xDDE4EE);
    format_set_bottom(f_.header, LXW_BORDER_THIN);
    format_set_text_wrap(f_.header);  // headers wrap at spaces, so columns are as narrow as their numbers
    format_set_align(f_.header, LXW_ALIGN_VERTICAL_TOP);
    // Each format with a top-aligned twin, for the rows of tables with wrapped prose.
    const auto with_twin = [&](const auto& setup) {
      lxw_format* format = workbook_add_format(workbook_);
      setup(format);
      lxw_format* top = workbook_add_format(workbook_);
      setup(top);
      format_set_align(top, LXW_ALIGN_VERTICAL_TOP);
      f_.top[format] = top;
      return format;
    };
    f_.top[nullptr] = f_.top[with_twin([](lxw_format*) {})];  // the default format's twin
    f_.spaced = with_twin([](lxw_format* f) { format_set_indent(f, 1); });
    f_.wrap = workbook_add_format(workbook_);
    format_set_text_wrap(f_.wrap);
    format_set_indent(f_.wrap, 1);  // off a number right-aligned in the column before
    format_set_align(f_.wrap, LXW_ALIGN_VERTICAL_TOP);
    f_.top[f_.wrap] = f_.wrap;
    auto numeric = [&](const char* pattern) {
      return with_twin([pattern](lxw_format* f) { format_set_num_format(f, pattern); });
    };
    f_.mm = numeric("0.000");
    f_.unitless = numeric("0.000000");
    f_.area = numeric("0.0000");
    f_.weight = numeric("0.00");
    f_.angle = numeric("0.000");
    f_.percent = numeric("0.0000");
    f_.share = numeric("0.0");
    f_.integer = numeric("0");
    f_.fail = with_twin([](lxw_format* f) {
      format_set_bold(f);
      format_set_font_color(f, 0xC00000);
      format_set_indent(f, 1);
    });
  }

  std::string status(bool pass) const { return pass ? "PASS" : "FAIL"; }
  lxw_format* status_format(bool pass) const { return pass ? nullptr : f_.fail; }

  // The printable summary of types and quantities: widths from what the cells hold (panel edges
  // under 10 m, angles, counts), so the printed columns fit portrait A4 — 74 types a page — and
  // the drawing frame's coordinates x1, x2, y2 (for software) collapsed.
  void write_types() {
    SheetWriter s(workbook_, "Types",
                  {{"Type ID", nullptr, 6}, {"Count", f_.integer, 6}, {"Front", f_.integer, 6}, {"Back", f_.integer, 6},
                   {"Edge l0 [mm]", f_.mm, 8.5}, {"Edge l1 [mm]", f_.mm, 8.5}, {"Edge l2 [mm]", f_.mm, 8.5},
                   {"Angle a0 [°]", f_.angle, 7.5}, {"Angle a1 [°]", f_.angle, 7.5}, {"Angle a2 [°]", f_.angle, 7.5},
                   reference("x1 [mm]", f_.mm), reference("x2 [mm]", f_.mm), reference("y2 [mm]", f_.mm),
                   {"Panel area [m²]", f_.area, 8}, {"Panel weight [kg]", f_.weight, 7},
                   {"Total area [m²]", f_.area, 8}, {"Template deviation [mm]", f_.mm, 9}},
                  f_, path_, max_rows_);
    for (const PanelType& type : package_.types) {
      s.text(0, type.id);
      s.integer(1, type.count);
      s.integer(2, type.front_count);
      s.integer(3, type.back_count);
      for (int k = 0; k < 3; ++k) s.number(4 + k, type.edge_lengths[k] * mm_);
      for (int k = 0; k < 3; ++k) s.number(7 + k, type.angles_deg[k]);
      s.number(10, type.shape.x1 * mm_);
      s.number(11, type.shape.x2 * mm_);
      s.number(12, type.shape.y2 * mm_);
      const double area_m2 = type.area * m2_;
      s.number(13, area_m2);
      s.number(14, area_m2 * kg_per_m2_);
      s.formula(15, "=" + cell(s.row(), 1) + "*" + cell(s.row(), 13), type.count * area_m2);
      s.number(16, type.template_deviation * mm_);
      s.next_row();
    }
    type_ids_ = s.ranges(0);
    type_counts_ = s.ranges(1);
    s.finish();
  }

  // The site's columns first and printed; the geometry for software after them, in two collapsed
  // groups that print on pages of their own once expanded (set-out corners, placement).
  void write_panels() {
    const double id_width = package_.panels.empty() ? 9.0 : static_cast<double>(package_.panels[0].id.size());
    // Widths from what the cells hold (IDs of one width, deviations of a few mm), so the printed
    // columns fit a portrait A4 page at the lowest scale.
    std::vector<Column> columns = {{"Panel ID", nullptr, id_width + 1.0}, {"Type", nullptr, 6}, {"Face mark", nullptr, 6},
                                   {"Zone", f_.integer, 6},  {"Sequence", f_.integer, 9.5},
                                   {"Area [m²]", f_.area, 8}, {"Weight [kg]", f_.weight, 7.5},
                                   // Three IDs and their spaces: a panel has at most three neighbours.
                                   {"Neighbours", f_.spaced, 3.0 * id_width + 4.0},
                                   {"Worst joint", nullptr, 7}, {"Worst joint dev [mm]", f_.mm, 7}, {"Status", f_.spaced, 7},
                                   reference("Mesh triangle", f_.integer, true)};
    for (int k = 0; k < 3; ++k)
      for (const char* axis : {"X", "Y", "Z"})
        columns.push_back(reference("Corner " + std::to_string(k) + " " + axis + " [mm]", f_.mm));
    for (const char* axis : {"X", "Y", "Z"})
      columns.push_back(reference(std::string("Centroid ") + axis + " [mm]", f_.mm));
    for (const char* axis : {"X", "Y", "Z"})
      columns.push_back(reference(std::string("Normal ") + axis + " [-]", f_.unitless, axis[0] == 'X'));
    for (const char* axis : {"W", "X", "Y", "Z"})
      columns.push_back(reference(std::string("Quaternion ") + axis + " [-]", f_.unitless));
    for (const char* axis : {"X", "Y", "Z"})
      columns.push_back(reference(std::string("Translation ") + axis + " [mm]", f_.mm));
    SheetWriter s(workbook_, "Panels", std::move(columns), f_, path_, max_rows_);
    panel_area_col_ = 5;
    panel_weight_col_ = 6;
    for (int p : order_) {
      const Panel& panel = package_.panels[p];
      s.text(0, panel.id);
      s.text(1, package_.types[panel.type].id);
      s.text(2, face_mark(panel));
      s.integer(3, panel.zone);
      s.integer(4, panel.sequence);
      const double area_m2 = panel.area * m2_;
      s.number(panel_area_col_, area_m2);
      s.number(panel_weight_col_, area_m2 * kg_per_m2_);
      s.text(7, joined_ids(panel.neighbours, package_.panels));
      if (worst_joint_[p] >= 0) {
        const Joint& joint = package_.joints[worst_joint_[p]];
        s.text(8, joint.id);
        s.number(9, joint.dev * mm_);
      }
      const bool pass = !panel_fails_[p];
      s.text(10, status(pass), status_format(pass));
      s.integer(11, panel.face);
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) s.number(12 + 3 * k + c, panel.corners(k, c) * mm_);
      for (int c = 0; c < 3; ++c) s.number(21 + c, panel.centroid[c] * mm_);
      for (int c = 0; c < 3; ++c) s.number(24 + c, panel.normal[c]);
      for (int c = 0; c < 4; ++c) s.number(27 + c, panel.quaternion_wxyz[c]);
      for (int c = 0; c < 3; ++c) s.number(31 + c, panel.translation[c] * mm_);
      total_area_m2_ += area_m2;
      total_weight_kg_ += area_m2 * kg_per_m2_;
      s.next_row();
    }
    panel_areas_ = s.ranges(panel_area_col_);
    panel_weights_ = s.ranges(panel_weight_col_);
    s.finish();
  }

  void write_joints() {
    SheetWriter s(workbook_, "Joints",
                  {{"Joint ID", nullptr}, {"Panel A", nullptr, 12}, {"Panel B", nullptr, 12},
                   {"Node U", f_.integer}, {"Node V", f_.integer}, {"Length [mm]", f_.mm},
                   {"Dev U [mm]", f_.mm}, {"Dev V [mm]", f_.mm}, {"Dev [mm]", f_.mm},
                   {"Dev / tolerance [-]", f_.unitless}, {"Gap [mm]", f_.mm}, {"Slip [mm]", f_.mm},
                   {"Step [mm]", f_.mm}, {"Status", nullptr}},
                  f_, path_, max_rows_, true);
    const double epsilon = package_.audit.tolerance_absolute;
    for (const Joint& joint : package_.joints) {
      s.text(0, joint.id);
      s.text(1, package_.panels[joint.panel_a].id);
      s.text(2, package_.panels[joint.panel_b].id);
      s.integer(3, joint.node_u);
      s.integer(4, joint.node_v);
      s.number(5, joint.length * mm_);
      s.number(6, joint.dev_u * mm_);
      s.number(7, joint.dev_v * mm_);
      s.number(8, joint.dev * mm_);
      s.number(9, joint.dev / epsilon);
      s.number(10, joint.gap * mm_);
      s.number(11, joint.slip * mm_);
      s.number(12, joint.step * mm_);
      s.text(13, status(joint.pass), status_format(joint.pass));
      max_dev_mm_ = std::max(max_dev_mm_, joint.dev * mm_);
      violations_ += joint.pass ? 0 : 1;
      s.next_row();
    }
    joint_ids_ = s.ranges(0);
    joint_devs_ = s.ranges(8);
    joint_statuses_ = s.ranges(13);
    s.finish();
  }

  void write_nodes() {
    SheetWriter s(workbook_, "Nodes",
                  {{"Node", f_.integer}, {"X [mm]", f_.mm}, {"Y [mm]", f_.mm}, {"Z [mm]", f_.mm},
                   {"Valence", f_.integer}, {"Boundary", nullptr}, {"Panel count", f_.integer},
                   {"Panels", nullptr, 40}, {"Members", nullptr, 40}},
                  f_, path_, max_rows_, true);
    for (const Node& node : package_.nodes) {
      s.integer(0, node.index);
      for (int c = 0; c < 3; ++c) s.number(1 + c, node.position[c] * mm_);
      s.integer(4, node.valence);
      s.text(5, node.is_boundary ? "yes" : "no");
      s.integer(6, static_cast<long>(node.panels.size()));
      s.text(7, joined_ids(node.panels, package_.panels));
      std::string members;
      for (int m : node.members) members += (members.empty() ? "" : " ") + package_.members[m].id;
      s.text(8, members);
      s.next_row();
    }
    s.finish();
  }

  void write_members() {
    SheetWriter s(workbook_, "Members",
                  {{"Member ID", nullptr}, {"Node U", f_.integer}, {"Node V", f_.integer},
                   {"Length [mm]", f_.mm}, {"Dihedral [°]", f_.angle}, {"Boundary", nullptr},
                   {"Member type", nullptr}},
                  f_, path_, max_rows_, true);
    for (const Member& member : package_.members) {
      s.text(0, member.id);
      s.integer(1, member.node_u);
      s.integer(2, member.node_v);
      s.number(3, member.length * mm_);
      s.number(4, member.dihedral_deg);
      s.text(5, member.is_boundary ? "yes" : "no");
      s.text(6, member.member_type);
      s.next_row();
    }
    s.finish();
  }

  // One row per stock sheet and type. "Sheets" is 1 on a sheet's first row and 0 on its others, so
  // the Summary counts the sheets of each stock size with SUMIF over the stock column.
  void write_cutting() {
    SheetWriter s(workbook_, "Cutting",
                  {{"Sheet", nullptr}, {"Stock size", nullptr, 16}, {"Stock width [mm]", f_.mm},
                   {"Stock height [mm]", f_.mm}, {"Type ID", nullptr}, {"Parts", f_.integer}, {"Front", f_.integer},
                   {"Back", f_.integer}, {"Cut area per part [m²]", f_.area}, {"Cut area [m²]", f_.area},
                   {"Sheets", f_.integer}, {"Stock area [m²]", f_.area}, {"Sheet yield [%]", f_.percent},
                   prose("Layout", 60)},
                  f_, path_, max_rows_);
    for (const SheetLayout& sheet : plan_.sheets) {
      std::map<int, std::array<int, 2>> by_type;  // type → front, back parts
      for (const PlacedPart& part : sheet.parts) ++by_type[part.type][part.is_back ? 1 : 0];
      bool first = true;
      for (const auto& [type, hands] : by_type) {
        const double part_m2 = plan_.types.at(type).cut.cut_area_mm2 * 1e-6;
        const double stock_m2 = first ? sheet.width_mm * sheet.height_mm * 1e-6 : 0.0;
        s.text(0, sheet.id);
        s.text(1, stock_name(sheet.width_mm, sheet.height_mm));
        s.number(2, sheet.width_mm);
        s.number(3, sheet.height_mm);
        s.text(4, package_.types.at(type).id);
        s.integer(5, hands[0] + hands[1]);
        s.integer(6, hands[0]);
        s.integer(7, hands[1]);
        s.number(8, part_m2);
        s.formula(9, "=" + cell(s.row(), 5) + "*" + cell(s.row(), 8), (hands[0] + hands[1]) * part_m2);
        s.integer(10, first ? 1 : 0);
        s.number(11, stock_m2);
        s.number(12, sheet.yield_pct);
        if (first) s.text(13, sheet.layout);
        first = false;
        s.next_row();
      }
    }
    cutting_stock_ = s.ranges(1);
    cutting_areas_ = s.ranges(9);
    cutting_sheets_ = s.ranges(10);
    cutting_stock_areas_ = s.ranges(11);
    s.finish();
  }

  static std::string stock_name(double width_mm, double height_mm) {
    return number_text(width_mm) + " x " + number_text(height_mm) + " mm";
  }

  // The glass order: sheets of every stock size, glass and stock area and the yield, as formulas
  // over the Cutting sheet.
  void write_order_quantities(const std::function<int(const std::string&, const std::string&, double, lxw_format*)>& row) {
    std::string total;
    for (size_t k = 0; k < plan_.stock.size(); ++k) {
      const StockSize& size = plan_.stock[k];
      std::string formula;
      for (size_t r = 0; r < cutting_stock_.size(); ++r)
        formula += (formula.empty() ? "=" : "+") + ("SUMIF(" + cutting_stock_[r] + ",\"" +
                                                    stock_name(size.width_mm, size.height_mm) + "\"," +
                                                    cutting_sheets_[r] + ")");
      const int at = row("Stock sheets " + number_text(size.width_mm) + " × " + number_text(size.height_mm) + " mm",
                         formula, static_cast<double>(plan_.sheets_per_stock.at(k)), f_.integer);
      total += (total.empty() ? "=" : "+") + cell(at, 1);
    }
    if (plan_.stock.size() > 1)
      row("Stock sheets", total.empty() ? "=0" : total, static_cast<double>(plan_.sheets.size()), f_.integer);
    const int glass = row("Glass area (cut outlines) [m²]", over_all("SUM", cutting_areas_), plan_.glass_area_mm2 * 1e-6,
                          f_.area);
    const int stock = row("Stock area [m²]", over_all("SUM", cutting_stock_areas_), plan_.stock_area_mm2 * 1e-6,
                          f_.area);
    if (!plan_.sheets.empty())
      row("Glass yield [%]", "=" + cell(glass, 1) + "/" + cell(stock, 1) + "*100", plan_.yield_pct, f_.percent);
  }

  // Every column code a reader could not guess, once, with the unit policy.
  void write_legend() {
    SheetWriter s(workbook_, "Legend",
                  {prose("Column", 24), prose("Sheets", 22), prose("Meaning", 100)},
                  f_, path_, max_rows_);
    const std::vector<std::array<std::string, 3>> rows{
        {"Units", "all", "Lengths in mm, areas in m², weights in kg, angles in degrees; the unit is in every "
                         "header ([-] = no unit). The CSV files of the package state theirs the same way."},
        {"Panel ID", "Panels, Joints, Nodes", "Tnn-mmmm: type Tnn and number mmmm within the type, counted "
                                              "in installation order."},
        {"Type", "Panels, Types, Cutting", "Panel type T01, T02, …: panels of one type are congruent and cut "
                                           "alike; T01 has the most panels."},
        {"Face mark", "Panels", "F: installed with the type's front face out. B: the same part turned over, back "
                                "face out. The drawings, the key plans and every file of the package use the same mark."},
        {"Front / Back", "Types, Cutting", "How many panels of the type are installed front face out / turned "
                                           "over."},
        {"Mirror policy", "all", mirror_policy_text()},
        {"Zone", "Panels", "Installation zone, from 1: a compact patch of panels installed one after "
                               "another (the largest here holds " + std::to_string(zone_limit()) +
                               "); zone 1 starts at the supported edge, each zone's first panel is marked "
                               "START Zn on the key plans (drawings/set.pdf)."},
        {"Sequence", "Panels", "Installation order over all panels, from 1. Every panel after a zone's first is "
                               "set against a panel already placed."},
        {"Mesh triangle", "Panels", "Index of the panel's triangle in surface.obj (0-based), for software; not a "
                                    "face mark."},
        {"[+] above the columns", "Panels, Types", "Reference columns for software (corners, centroid, normal, "
                                                   "placement; the drawing frame x1, x2, y2) are grouped and "
                                                   "collapsed: [+] shows them, and they then print on pages of their "
                                                   "own with the ID column repeated."},
        {"Joints, Nodes, Members", "hidden sheets", "One row per joint, node or member, for software and checks: "
                                                    "hidden so that printing the workbook prints the schedule (unhide "
                                                    "them to view or print; joints.csv, nodes.csv and members.csv "
                                                    "hold the same)."},
        {"Corner k", "Panels", "Placed corner k (0, 1, 2) in model coordinates, mm."},
        {"Normal", "Panels", "Outward unit normal of the panel."},
        {"Quaternion / Translation", "Panels", "The rigid motion from the type's drawing frame to the model: "
                                               "model = R · drawing + T."},
        {"Status", "Panels, Joints", "PASS: every joint deviation within the tolerance ε; FAIL: above it."},
        {"Dev, Gap, Slip, Step", "Joints", "Joint deviation and its parts: gap across the joint (+ opening, − "
                                           "overlap), slip along it, step out of the surface."},
        {"Node U / V", "Joints, Members", "Surface vertex indices (0-based) of the edge's ends."},
        {"Dihedral", "Members", "Kink between the two panels' normals across the member; 0 on the boundary."},
        {"Member type", "Members", "L01, L02, …: member lengths grouped within the member tolerance."},
        {"Sheet", "Cutting", "Stock sheet S01, S02, … of the glass order (cutting/Snn.dxf): parts of every type "
                             "share the sheets; one row per sheet and type."},
        {"Sheets / Stock area", "Cutting", "1 and the sheet's area on a sheet's first row, 0 on its others: "
                                           "their sums are the order quantities on the Summary."},
        {"Yield", "Cutting, Summary", "Cut-outline area of the parts / stock-sheet area (the sheet's, or the "
                                      "whole order's)."},
    };
    for (const auto& row : rows) {
      for (int c = 0; c < 3; ++c) s.text(c, row[c]);
      s.next_row();
    }
    s.finish();
  }

  int zone_limit() const {
    std::map<int, int> size;
    int largest = 0;
    for (const Panel& panel : package_.panels) largest = std::max(largest, ++size[panel.zone]);
    return largest;
  }

  std::string mirror_policy_text() const {
    if (!package_.job.allow_mirror)
      return "No turned-over panels: the run used --no-mirror, every panel is installed front face out.";
    return "Turned-over (back) panels are acceptable only for uncoated monolithic glass; for coated, laminated "
           "or insulating glass re-run rationalize with --no-mirror.";
  }

  void write_summary(SheetWriter& s) {
    const JobInfo& job = package_.job;
    const AuditSummary& audit = package_.audit;
    auto text_row = [&](const std::string& item, const std::string& value, lxw_format* format = nullptr) {
      s.text(0, item);
      s.text(1, value, format);
      s.next_row();
    };
    auto value_row = [&](const std::string& item, double value, lxw_format* format) {
      s.text(0, item);
      s.number(1, value, format);
      s.next_row();
    };
    auto formula_row = [&](const std::string& item, const std::string& formula, double value,
                           lxw_format* format) {
      s.text(0, item);
      s.formula(1, formula, value, format);
      const int row = s.row();
      s.next_row();
      return row;
    };
    // A remeshed run says so first: its panels are not the architect's triangles.
    if (package_.run.layout) text_row("Layout", package_.run.layout->note);
    text_row("Project", job.project_name);
    text_row("Client", job.client);
    text_row("Revision", job.revision);
    text_row("Issue date", job.issue_date);
    text_row("Glass make-up", job.glass_makeup.empty() ? number_text(job.glass_thickness_mm) + " mm (make-up not specified)"
                                                       : job.glass_makeup);
    text_row("Mirror policy", mirror_policy_text());
    text_row("Input file", job.input_path);
    text_row("Input SHA-256", job.input_sha256);
    text_row("Tool version", "tessella " + job.tool_version);
    text_row("Model units", unit_name(job.units));
    value_row("Tolerance ε [mm]", audit.tolerance_absolute * mm_, f_.mm);
    value_row("Tolerance ε [% of diagonal]", audit.tolerance_relative * 100.0, f_.percent);
    value_row("Bounding-box diagonal [mm]", audit.diagonal * mm_, f_.mm);
    value_row("Joint width [mm]", job.joint_width_mm, f_.mm);
    value_row("Glass thickness [mm]", job.glass_thickness_mm, f_.mm);
    value_row("Glass density [kg/m³]", options_.glass_density_kg_m3, f_.integer);
    long panel_sum = 0;
    for (const PanelType& type : package_.types) panel_sum += type.count;
    const double types = static_cast<double>(package_.types.size());
    const int panels_row = formula_row("Panels", over_all("SUM", type_counts_), panel_sum, f_.integer);
    const int types_row = formula_row("Types", over_all("COUNTA", type_ids_), types, f_.integer);
    formula_row("Repetition ratio (panels / types) [-]",
                "=" + cell(panels_row, 1) + "/" + cell(types_row, 1),
                types > 0 ? static_cast<double>(panel_sum) / types : 0.0, f_.weight);
    // The package's repeat figures (AuditSummary::repeat), as formulas over the Types counts that give them.
    const RepeatShare& repeat = audit.repeat;
    formula_row("Types repeated (2 or more panels)", count_if_over_all(type_counts_, "\">=2\""),
                repeat.types_repeated, f_.integer);
    const int unique_row = formula_row("Unique panels (alone in their type)", count_if_over_all(type_counts_, "1"),
                                       repeat.unique_panels, f_.integer);
    const std::string panels_cell = cell(panels_row, 1);
    formula_row("Panels that repeat [%]", "=(" + panels_cell + "-" + cell(unique_row, 1) + ")/" + panels_cell + "*100",
                repeat.repeat_share * 100.0, f_.share);
    formula_row("Joints", over_all("COUNTA", joint_ids_), static_cast<double>(package_.joints.size()), f_.integer);
    formula_row("Joint violations", count_if_over_all(joint_statuses_, "\"FAIL\""), static_cast<double>(violations_),
                f_.integer);
    formula_row("Max joint deviation [mm]", over_all("MAX", joint_devs_), max_dev_mm_, f_.mm);
    formula_row("Total area [m²]", over_all("SUM", panel_areas_), total_area_m2_, f_.area);
    formula_row("Total weight [kg]", over_all("SUM", panel_weights_), total_weight_kg_, f_.weight);
    write_order_quantities(formula_row);
    // No plan uses fewer sheets: the glass area over the trimmed first stock size, rounded up.
    value_row("Sheets at the area bound", plan_.area_bound_sheets, f_.integer);
    text_row("Audit", audit.pass ? "PASS" : "FAIL", status_format(audit.pass));
    text_row("Cutting sheet", "cutting plan: every type nested on shared stock sheets, one row per sheet and type "
                              "(drawings/set.pdf, cutting/Snn), edge trim " + number_text(plan_.edge_margin_mm) +
                                  " mm, kerf " + number_text(job.kerf_mm) + " mm");
    // The first sheet anyone reads says where the hidden tables are: a user must not think them missing.
    text_row("Reference sheets", "Joints, Nodes and Members are hidden so that the schedule prints on few pages; "
                                 "unhide them (right-click a sheet tab, Unhide) or read joints.csv, nodes.csv and "
                                 "members.csv, which hold the same");
    s.finish();
  }

  static std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
  }

  lxw_workbook* workbook_;
  const Package& package_;
  const ScheduleOptions& options_;
  const CuttingPlan& plan_;
  std::string path_;
  Formats f_;
  double mm_ = 1000.0, m2_ = 1.0, kg_per_m2_ = 25.0;
  std::vector<int> order_;
  std::vector<int> worst_joint_;
  std::vector<bool> panel_fails_;
  long max_rows_;
  // The data ranges the Summary's formulas cover, one per sheet of the table.
  std::vector<std::string> type_ids_, type_counts_, panel_areas_, panel_weights_, joint_ids_, joint_devs_,
      joint_statuses_, cutting_stock_, cutting_areas_, cutting_sheets_, cutting_stock_areas_;
  int panel_area_col_ = 0, panel_weight_col_ = 0;
  double total_area_m2_ = 0.0, total_weight_kg_ = 0.0, max_dev_mm_ = 0.0;
  long violations_ = 0;
};

}  // namespace

namespace internal {

void write_schedule_xlsx_with_sheet_rows(const std::string& path, const Package& package, const CuttingPlan& plan,
                                         const ScheduleOptions& options, long max_rows_per_sheet, int zip64) {
  if (max_rows_per_sheet < 2 || max_rows_per_sheet > kExcelMaxRows)
    throw InvalidInput("schedule: rows per sheet must be 2.." + std::to_string(kExcelMaxRows));
  check_package(package);

  // libxlsxwriter writes to a file name: it gets the temporary one.
  write_file_atomically_by_name(path, [&](const std::filesystem::path& temporary) {
    // Constant-memory mode streams each row to disk as it is finished and writes strings inline
    // instead of through the shared-string table: a 100k-panel schedule holds 100k unique IDs.
    lxw_workbook_options workbook_options{};
    workbook_options.constant_memory = LXW_TRUE;
    const bool large = static_cast<long>(package.panels.size()) >= kZip64FromPanels;
    workbook_options.use_zip64 = (zip64 < 0 ? large : zip64 > 0) ? LXW_TRUE : LXW_FALSE;
    const std::string temporary_folder = temporary.parent_path().string();
    workbook_options.tmpdir = const_cast<char*>(temporary_folder.c_str());
    lxw_workbook* workbook = workbook_new_opt(temporary.c_str(), &workbook_options);
    if (workbook == nullptr) throw IoError(path + ": cannot create the workbook");
    lxw_doc_properties properties{};
    std::string title = package.job.project_name + " — fabrication schedule";
    std::string subject = "Panel placement schedule and tolerance audit";
    std::string generator = "tessella " + package.job.tool_version;
    properties.title = title.data();
    properties.subject = subject.data();
    properties.comments = generator.data();
    properties.created = package.job.issue_date.empty() ? kDocumentDate
                                                        : static_cast<time_t>(epoch_of_iso_date(package.job.issue_date));
    try {
      if (workbook_set_properties(workbook, &properties) != LXW_NO_ERROR)
        throw IoError(path + ": cannot set the document properties");
      ScheduleWriter(workbook, package, options, plan, path, max_rows_per_sheet).write();
    } catch (...) {
      workbook_close(workbook);
      throw;
    }
    const lxw_error closed = workbook_close(workbook);
    if (closed != LXW_NO_ERROR) throw IoError(path + ": " + lxw_strerror(closed));
  });
}

}  // namespace internal

void write_schedule_xlsx(const std::string& path, const Package& package, const CuttingPlan& plan,
                         const ScheduleOptions& options) {
  internal::write_schedule_xlsx_with_sheet_rows(path, package, plan, options, internal::kExcelMaxRows);
}

}  // namespace tessella
