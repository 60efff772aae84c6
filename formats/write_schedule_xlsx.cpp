#include "formats/write_schedule_xlsx.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string_view>

#include "core/errors.h"
#include "core/units.h"
#include "formats/atomic_output.h"
#include "formats/internal/schedule_sheet_rows.h"
#include "formats/internal/zip_writer.h"

namespace tessella {
namespace {

// SpreadsheetML (ECMA-376 Part 1 §18) written directly into a streamed ZIP: a 1M-panel schedule
// has tens of millions of cells, and per-cell formatting through a general library dominated the
// whole fabrication export. Deflate level 1: several times faster than the default on this XML
// for a file about a third larger.
constexpr int kDeflateLevel = 1;
constexpr std::size_t kFlushBytes = 1 << 20;

// Cell styles: the cellXfs of styles.xml, in this order.
enum Style : int {
  kPlain = 0,
  kHeader = 1,    // bold on blue-grey, thin bottom border
  kInteger = 2,   // 0
  kMm = 3,        // 0.000: lengths in mm, angles in degrees
  kArea = 4,      // 0.0000: m², and numbers already in %
  kWeight = 5,    // 0.00: kg, ratios
  kUnitless = 6,  // 0.000000: normals, quaternions
  kFail = 7,      // bold dark red text
  kColumn = -1,   // the column's style
};
constexpr Style kAngle = kMm, kPercent = kArea;

constexpr std::string_view kXmlDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n";

std::string column_name(int col) {
  std::string name;
  for (int c = col + 1; c > 0; c = (c - 1) / 26) name.insert(name.begin(), char('A' + (c - 1) % 26));
  return name;
}

std::string cell(long row, int col) { return column_name(col) + std::to_string(row + 1); }

// A sheet name as a formula or defined name refers to it: quoted unless plain letters and digits.
std::string sheet_reference(const std::string& name) {
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (plain) return name;
  std::string quoted = "'";
  for (char c : name) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

// Text as XML character data. Control characters XML 1.0 cannot carry become Excel's _xHHHH_.
void append_escaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          char code[16];
          std::snprintf(code, sizeof code, "_x%04X_", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += code;
        } else {
          out += c;
        }
    }
  }
}

std::string escaped(std::string_view text) {
  std::string out;
  append_escaped(out, text);
  return out;
}

void append_number(std::string& out, double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);  // shortest round trip
  out.append(text, result.ptr);
}

void append_integer(std::string& out, long value) {
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

struct Column {
  std::string header;
  int style = kPlain;
  double width = 0.0;  // 0: from the header
};

// One table of the schedule: a sheet, or a sheet and its continuations when it has more rows
// than fit on one.
struct Table {
  Table() = default;
  Table(std::string name_, std::vector<Column> columns_, long rows_ = 0)
      : name(std::move(name_)), columns(std::move(columns_)), rows(rows_) {}
  std::string name;
  std::vector<Column> columns;
  long rows = 0;            // data rows, header not counted
  std::vector<int> sheets;  // indices into the workbook's sheet list
};

struct Sheet {
  std::string name;
  int table = 0;
  long rows = 0;  // data rows on this sheet
};

// Streams one worksheet part into the archive, row by row.
class SheetXml {
 public:
  SheetXml(internal::ZipWriter& zip, int number, const Sheet& sheet, const Table& table, bool selected)
      : zip_(zip), table_(table), letters_(table.columns.size()) {
    for (size_t c = 0; c < letters_.size(); ++c) letters_[c] = column_name(static_cast<int>(c));
    const long last_row = std::max(sheet.rows, 0L) + 1;  // 1-based, header included
    last_ = "A1:" + letters_.back() + std::to_string(last_row);
    zip_.begin_entry("xl/worksheets/sheet" + std::to_string(number) + ".xml");
    out_.reserve(kFlushBytes + 4096);
    out_ += kXmlDeclaration;
    out_ += "<worksheet xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\" "
            "xmlns:r=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships\">";
    out_ += "<dimension ref=\"" + last_ + "\"/>";
    out_ += std::string("<sheetViews><sheetView ") + (selected ? "tabSelected=\"1\" " : "") +
            "workbookViewId=\"0\"><pane xSplit=\"1\" ySplit=\"1\" topLeftCell=\"B2\" "
            "activePane=\"bottomRight\" state=\"frozen\"/><selection pane=\"topRight\" activeCell=\"B1\" "
            "sqref=\"B1\"/><selection pane=\"bottomLeft\" activeCell=\"A2\" sqref=\"A2\"/><selection "
            "pane=\"bottomRight\"/></sheetView></sheetViews><sheetFormatPr defaultRowHeight=\"15\"/><cols>";
    for (size_t c = 0; c < table.columns.size(); ++c) {
      const Column& column = table.columns[c];
      const double width = column.width > 0.0
                               ? column.width
                               : std::max(9.0, 1.1 * static_cast<double>(column.header.size()) + 2.0);
      out_ += "<col min=\"";
      append_integer(out_, static_cast<long>(c + 1));
      out_ += "\" max=\"";
      append_integer(out_, static_cast<long>(c + 1));
      out_ += "\" width=\"";
      append_number(out_, width);
      out_ += "\" customWidth=\"1\"/>";
    }
    out_ += "</cols><sheetData>";
    begin_row();
    for (size_t c = 0; c < table.columns.size(); ++c) text(static_cast<int>(c), table.columns[c].header, kHeader);
    end_row();
  }

  long row() const { return row_; }  // the 0-based sheet row being written (1: first data row)

  void begin_row() {
    row_text_.clear();
    append_integer(row_text_, row_ + 1);
    out_ += "<row r=\"";
    out_ += row_text_;
    out_ += "\">";
  }
  void end_row() {
    out_ += "</row>";
    ++row_;
    if (out_.size() >= kFlushBytes) flush();
  }

  void number(int col, double value, int style) {
    if (!std::isfinite(value)) return text(col, "n/a", kPlain);
    open_cell(col, style);
    out_ += "><v>";
    append_number(out_, value);
    out_ += "</v></c>";
  }
  void text(int col, std::string_view value, int style) {
    open_cell(col, style);
    const bool keep_spaces = !value.empty() && (std::isspace(static_cast<unsigned char>(value.front())) ||
                                                std::isspace(static_cast<unsigned char>(value.back())));
    out_ += keep_spaces ? " t=\"inlineStr\"><is><t xml:space=\"preserve\">" : " t=\"inlineStr\"><is><t>";
    append_escaped(out_, value);
    out_ += "</t></is></c>";
  }
  // A formula stored with the value it evaluates to, so readers that do not recalculate
  // (openpyxl, viewers, diff tools) see the number.
  void formula(int col, std::string_view formula, double value, int style) {
    open_cell(col, style);
    out_ += "><f>";
    append_escaped(out_, formula);
    out_ += "</f><v>";
    append_number(out_, value);
    out_ += "</v></c>";
  }

  // One autofilter over the header and the data; the entry ends here.
  void finish() {
    out_ += "</sheetData><autoFilter ref=\"" + last_ +
            "\"/><pageMargins left=\"0.7\" right=\"0.7\" top=\"0.75\" bottom=\"0.75\" header=\"0.3\" "
            "footer=\"0.3\"/></worksheet>";
    flush();
    zip_.end_entry();
  }

 private:
  void open_cell(int col, int style) {
    if (style == kColumn) style = table_.columns[col].style;
    out_ += "<c r=\"";
    out_ += letters_[col];
    out_ += row_text_;
    out_ += '"';
    if (style != kPlain) {
      out_ += " s=\"";
      append_integer(out_, style);
      out_ += '"';
    }
  }
  void flush() {
    zip_.write(out_);
    out_.clear();
  }

  internal::ZipWriter& zip_;
  const Table& table_;
  std::vector<std::string> letters_;
  std::string last_;
  std::string out_;
  std::string row_text_;
  long row_ = 0;
};

void check_package(const Package& package) {
  const int panels = static_cast<int>(package.panels.size());
  const int types = static_cast<int>(package.types.size());
  for (const Panel& panel : package.panels) {
    if (panel.type < 0 || panel.type >= types)
      throw InvalidInput("schedule: panel " + panel.id + " has a type index out of range");
    for (int n : panel.neighbours)
      if (n < 0 || n >= panels) throw InvalidInput("schedule: panel " + panel.id + " has a neighbour out of range");
  }
  for (const Joint& joint : package.joints)
    if (joint.panel_a < 0 || joint.panel_a >= panels || joint.panel_b < 0 || joint.panel_b >= panels)
      throw InvalidInput("schedule: joint " + joint.id + " has a panel out of range");
  for (const Node& node : package.nodes)
    for (int m : node.members)
      if (m < 0 || m >= static_cast<int>(package.members.size()))
        throw InvalidInput("schedule: node " + std::to_string(node.index) + " has a member out of range");
  if (!(package.audit.tolerance_absolute > 0.0)) throw InvalidInput("schedule: package tolerance is not positive");
}

enum TableId { kSummary, kTypes, kPanels, kJoints, kNodes, kMembers, kCutting, kTableCount };

// The Summary's rows; values are computed before any sheet is written so that the Summary can be
// the first sheet of the archive as of the workbook.
struct SummaryRow {
  std::string item;
  enum Kind { text, number, formula } kind = text;
  std::string value;  // text, or the formula
  double number_value = 0.0;
  int style = kPlain;
};

class ScheduleWriter {
 public:
  ScheduleWriter(const Package& package, const ScheduleOptions& options, const CuttingPlan& plan,
                 const std::string& path, long max_rows_per_sheet, std::uint64_t zip64_offsets_above)
      : package_(package), options_(options), plan_(plan), path_(path), zip64_above_(zip64_offsets_above) {
    mm_ = 1000.0 * metres_per_unit(package.job.units);
    m2_ = metres_per_unit(package.job.units) * metres_per_unit(package.job.units);
    kg_per_m2_ = package.job.glass_thickness_mm / 1000.0 * options.glass_density_kg_m3;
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
      max_dev_mm_ = std::max(max_dev_mm_, joint.dev * mm_);
      violations_ += joint.pass ? 0 : 1;
    }
    for (int p : order_) {
      const double area_m2 = package.panels[p].area * m2_;
      total_area_m2_ += area_m2;
      total_weight_kg_ += area_m2 * kg_per_m2_;
    }
    for (const TypeCuttingPlan& type_plan : plan.types) sheets_total_ += type_plan.sheet_count;
    define_tables();
    // The Summary's formulas name the sheets, whose layout needs the Summary's row count.
    tables_[kSummary].rows = static_cast<long>(summary_rows().size());
    lay_out_sheets(max_rows_per_sheet - 1);
    summary_ = summary_rows();
  }

  void write(std::ostream& out) {
    internal::ZipWriter zip(out, path_, kDeflateLevel, zip64_above_);
    write_package_parts(zip);
    write_summary(zip);
    write_types(zip);
    write_panels(zip);
    write_joints(zip);
    write_nodes(zip);
    write_members(zip);
    write_cutting(zip);
    zip.finish();
  }

 private:
  // Rows of one table, moving on to its next sheet when one is full.
  class TableRows {
   public:
    TableRows(ScheduleWriter& writer, internal::ZipWriter& zip, int table)
        : writer_(writer), zip_(zip), table_(writer.tables_[table]) {}
    ~TableRows() = default;

    SheetXml& begin_row() {
      while (!sheet_ || sheet_->row() > writer_.sheets_[table_.sheets[part_]].rows) next_sheet();
      sheet_->begin_row();
      return *sheet_;
    }
    void end_row() { sheet_->end_row(); }
    void finish() {
      if (!sheet_) next_sheet();
      sheet_->finish();
    }

   private:
    void next_sheet() {
      if (sheet_) {
        sheet_->finish();
        ++part_;
      }
      if (part_ >= static_cast<int>(table_.sheets.size())) throw InvalidInput("schedule: more rows than laid out");
      const int index = table_.sheets[part_];
      sheet_.emplace(zip_, index + 1, writer_.sheets_[index], table_, index == 0);
    }
    ScheduleWriter& writer_;
    internal::ZipWriter& zip_;
    const Table& table_;
    std::optional<SheetXml> sheet_;
    int part_ = 0;
  };

  void define_tables() {
    tables_.resize(kTableCount);
    tables_[kSummary] = {"Summary", {{"Item", kPlain, 36}, {"Value", kPlain, 68}}};
    tables_[kTypes] = {"Types",
                       {{"Type ID", kPlain}, {"Count", kInteger}, {"Front", kInteger}, {"Back", kInteger},
                        {"Edge l0 [mm]", kMm}, {"Edge l1 [mm]", kMm}, {"Edge l2 [mm]", kMm},
                        {"Angle a0 [°]", kAngle}, {"Angle a1 [°]", kAngle}, {"Angle a2 [°]", kAngle},
                        {"x1 [mm]", kMm}, {"x2 [mm]", kMm}, {"y2 [mm]", kMm},
                        {"Panel area [m²]", kArea}, {"Panel weight [kg]", kWeight},
                        {"Total area [m²]", kArea}, {"Template deviation [mm]", kMm}},
                       static_cast<long>(package_.types.size())};
    std::vector<Column> panels = {{"Panel ID", kPlain, 12}, {"Type", kPlain}, {"Hand", kPlain},
                                  {"Zone", kInteger}, {"Sequence", kInteger}, {"Face", kInteger}};
    for (int k = 0; k < 3; ++k)
      for (const char* axis : {"X", "Y", "Z"})
        panels.push_back({"Corner " + std::to_string(k) + " " + axis + " [mm]", kMm});
    for (const char* axis : {"X", "Y", "Z"}) panels.push_back({std::string("Centroid ") + axis + " [mm]", kMm});
    for (const char* axis : {"X", "Y", "Z"}) panels.push_back({std::string("Normal ") + axis + " [-]", kUnitless});
    for (const char* axis : {"W", "X", "Y", "Z"})
      panels.push_back({std::string("Quaternion ") + axis + " [-]", kUnitless});
    for (const char* axis : {"X", "Y", "Z"}) panels.push_back({std::string("Translation ") + axis + " [mm]", kMm});
    panels.push_back({"Area [m²]", kArea});
    panels.push_back({"Weight [kg]", kWeight});
    panels.push_back({"Neighbours", kPlain, 30});
    panels.push_back({"Worst joint", kPlain});
    panels.push_back({"Worst joint dev [mm]", kMm});
    panels.push_back({"Status", kPlain});
    tables_[kPanels] = {"Panels", std::move(panels), static_cast<long>(package_.panels.size())};
    tables_[kJoints] = {"Joints",
                        {{"Joint ID", kPlain}, {"Panel A", kPlain, 12}, {"Panel B", kPlain, 12},
                         {"Node U", kInteger}, {"Node V", kInteger}, {"Length [mm]", kMm},
                         {"Dev U [mm]", kMm}, {"Dev V [mm]", kMm}, {"Dev [mm]", kMm},
                         {"Dev / tolerance [-]", kUnitless}, {"Gap [mm]", kMm}, {"Slip [mm]", kMm},
                         {"Step [mm]", kMm}, {"Status", kPlain}},
                        static_cast<long>(package_.joints.size())};
    tables_[kNodes] = {"Nodes",
                       {{"Node", kInteger}, {"X [mm]", kMm}, {"Y [mm]", kMm}, {"Z [mm]", kMm},
                        {"Valence", kInteger}, {"Boundary", kPlain}, {"Panel count", kInteger},
                        {"Panels", kPlain, 40}, {"Members", kPlain, 40}},
                       static_cast<long>(package_.nodes.size())};
    tables_[kMembers] = {"Members",
                         {{"Member ID", kPlain}, {"Node U", kInteger}, {"Node V", kInteger},
                          {"Length [mm]", kMm}, {"Dihedral [°]", kAngle}, {"Boundary", kPlain},
                          {"Member type", kPlain}},
                         static_cast<long>(package_.members.size())};
    tables_[kCutting] = {"Cutting",
                         {{"Type ID", kPlain}, {"Quantity", kInteger}, {"Front", kInteger},
                          {"Back", kInteger}, {"Panel area [m²]", kArea}, {"Cut area [m²]", kArea},
                          {"Total cut area [m²]", kArea}, {"Inset [mm]", kMm},
                          {"Sheet width [mm]", kMm}, {"Sheet height [mm]", kMm}, {"Kerf [mm]", kMm},
                          {"Parts per sheet", kInteger}, {"Sheets", kInteger}, {"Yield [%]", kPercent},
                          {"Full-sheet yield [%]", kPercent}, {"Layout", kPlain, 60}},
                         static_cast<long>(plan_.types.size())};
  }

  // A table longer than a sheet continues on "NAME (2)", "NAME (3)", …, each with the header row.
  // The Summary (a score of rows) always stays on one sheet.
  void lay_out_sheets(long data_rows_per_sheet) {
    for (int t = 0; t < kTableCount; ++t) {
      Table& table = tables_[t];
      if (t == kSummary) {
        table.sheets.push_back(static_cast<int>(sheets_.size()));
        sheets_.push_back({table.name, t, table.rows});
        continue;
      }
      const long parts = std::max(1L, (table.rows + data_rows_per_sheet - 1) / data_rows_per_sheet);
      for (long part = 0; part < parts; ++part) {
        table.sheets.push_back(static_cast<int>(sheets_.size()));
        sheets_.push_back({part == 0 ? table.name : table.name + " (" + std::to_string(part + 1) + ")", t,
                           std::min(data_rows_per_sheet, table.rows - part * data_rows_per_sheet)});
      }
    }
  }

  // The data of column `col` of a table over all its sheets, as formula ranges.
  std::vector<std::string> ranges(int table, int col) const {
    std::vector<std::string> out;
    const std::string letters = column_name(col);
    for (int s : tables_[table].sheets)
      out.push_back(sheet_reference(sheets_[s].name) + "!" + letters + "2:" + letters +
                    std::to_string(std::max(sheets_[s].rows, 1L) + 1));
    return out;
  }
  std::string over_all(const char* function, int table, int col) const {
    std::string formula = std::string(function) + "(";
    const std::vector<std::string> parts = ranges(table, col);
    for (size_t i = 0; i < parts.size(); ++i) formula += (i ? "," : "") + parts[i];
    return formula + ")";
  }

  std::vector<SummaryRow> summary_rows() const {
    const JobInfo& job = package_.job;
    const AuditSummary& audit = package_.audit;
    std::vector<SummaryRow> rows;
    auto text_row = [&](const std::string& item, const std::string& value, int style = kPlain) {
      rows.push_back({item, SummaryRow::text, value, 0.0, style});
    };
    auto value_row = [&](const std::string& item, double value, int style) {
      rows.push_back({item, SummaryRow::number, "", value, style});
    };
    auto formula_row = [&](const std::string& item, const std::string& formula, double value, int style) {
      rows.push_back({item, SummaryRow::formula, formula, value, style});
      return static_cast<long>(rows.size());  // its 0-based sheet row: the header is row 0
    };
    text_row("Project", job.project_name);
    text_row("Input file", job.input_path);
    text_row("Input SHA-256", job.input_sha256);
    text_row("Tool version", "tessella " + job.tool_version);
    text_row("Model units", unit_name(job.units));
    value_row("Tolerance ε [mm]", audit.tolerance_absolute * mm_, kMm);
    value_row("Tolerance ε [% of diagonal]", audit.tolerance_relative * 100.0, kPercent);
    value_row("Bounding-box diagonal [mm]", audit.diagonal * mm_, kMm);
    value_row("Joint width [mm]", job.joint_width_mm, kMm);
    value_row("Glass thickness [mm]", job.glass_thickness_mm, kMm);
    value_row("Glass density [kg/m³]", options_.glass_density_kg_m3, kInteger);
    long panel_sum = 0;
    for (const PanelType& type : package_.types) panel_sum += type.count;
    const long types = static_cast<long>(package_.types.size());
    const long panels_row = formula_row("Panels", over_all("SUM", kTypes, 1), panel_sum, kInteger);
    const long types_row = formula_row("Types", over_all("COUNTA", kTypes, 0), static_cast<double>(types), kInteger);
    formula_row("Repetition ratio (panels / types) [-]", cell(panels_row, 1) + "/" + cell(types_row, 1),
                types > 0 ? static_cast<double>(panel_sum) / types : 0.0, kWeight);
    formula_row("Joints", over_all("COUNTA", kJoints, 0), static_cast<double>(package_.joints.size()), kInteger);
    std::string violations;
    for (const std::string& range : ranges(kJoints, 13))
      violations += (violations.empty() ? "" : "+") + ("COUNTIF(" + range + ",\"FAIL\")");
    formula_row("Joint violations", violations, static_cast<double>(violations_), kInteger);
    formula_row("Max joint deviation [mm]", over_all("MAX", kJoints, 8), max_dev_mm_, kMm);
    formula_row("Total area [m²]", over_all("SUM", kPanels, kPanelAreaCol), total_area_m2_, kArea);
    formula_row("Total weight [kg]", over_all("SUM", kPanels, kPanelWeightCol), total_weight_kg_, kWeight);
    formula_row("Stock sheets", over_all("SUM", kCutting, 12), static_cast<double>(sheets_total_), kInteger);
    text_row("Audit", audit.pass ? "PASS" : "FAIL", status_style(audit.pass));
    text_row("Cutting sheet", "cutting plan: sheets per type (fabricate/cutting_plan), stock " +
                                  number_text(job.sheet_width_mm) + " × " + number_text(job.sheet_height_mm) +
                                  " mm, kerf " + number_text(job.kerf_mm) + " mm");
    return rows;
  }

  void write_summary(internal::ZipWriter& zip) {
    TableRows rows(*this, zip, kSummary);
    for (const SummaryRow& row : summary_) {
      SheetXml& s = rows.begin_row();
      s.text(0, row.item, kPlain);
      if (row.kind == SummaryRow::text) s.text(1, row.value, row.style);
      if (row.kind == SummaryRow::number) s.number(1, row.number_value, row.style);
      if (row.kind == SummaryRow::formula) s.formula(1, row.value, row.number_value, row.style);
      rows.end_row();
    }
    rows.finish();
  }

  int status_style(bool pass) const { return pass ? kPlain : kFail; }
  static std::string_view status(bool pass) { return pass ? "PASS" : "FAIL"; }

  void write_types(internal::ZipWriter& zip) {
    TableRows rows(*this, zip, kTypes);
    for (const PanelType& type : package_.types) {
      SheetXml& s = rows.begin_row();
      s.text(0, type.id, kPlain);
      s.number(1, type.count, kColumn);
      s.number(2, type.front_count, kColumn);
      s.number(3, type.back_count, kColumn);
      for (int k = 0; k < 3; ++k) s.number(4 + k, type.edge_lengths[k] * mm_, kColumn);
      for (int k = 0; k < 3; ++k) s.number(7 + k, type.angles_deg[k], kColumn);
      s.number(10, type.shape.x1 * mm_, kColumn);
      s.number(11, type.shape.x2 * mm_, kColumn);
      s.number(12, type.shape.y2 * mm_, kColumn);
      const double area_m2 = type.area * m2_;
      s.number(13, area_m2, kColumn);
      s.number(14, area_m2 * kg_per_m2_, kColumn);
      s.formula(15, cell(s.row(), 1) + "*" + cell(s.row(), 13), type.count * area_m2, kColumn);
      s.number(16, type.template_deviation * mm_, kColumn);
      rows.end_row();
    }
    rows.finish();
  }

  void append_ids(std::string& text, const std::vector<int>& panels) const {
    text.clear();
    for (int i : panels) {
      if (!text.empty()) text += ' ';
      text += package_.panels[i].id;
    }
  }

  void write_panels(internal::ZipWriter& zip) {
    TableRows rows(*this, zip, kPanels);
    std::string ids;
    for (int p : order_) {
      const Panel& panel = package_.panels[p];
      SheetXml& s = rows.begin_row();
      s.text(0, panel.id, kPlain);
      s.text(1, package_.types[panel.type].id, kPlain);
      s.text(2, panel.is_back ? "back" : "front", kPlain);
      s.number(3, panel.zone, kColumn);
      s.number(4, panel.sequence, kColumn);
      s.number(5, panel.face, kColumn);
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) s.number(6 + 3 * k + c, panel.corners(k, c) * mm_, kColumn);
      for (int c = 0; c < 3; ++c) s.number(15 + c, panel.centroid[c] * mm_, kColumn);
      for (int c = 0; c < 3; ++c) s.number(18 + c, panel.normal[c], kColumn);
      for (int c = 0; c < 4; ++c) s.number(21 + c, panel.quaternion_wxyz[c], kColumn);
      for (int c = 0; c < 3; ++c) s.number(25 + c, panel.translation[c] * mm_, kColumn);
      const double area_m2 = panel.area * m2_;
      s.number(kPanelAreaCol, area_m2, kColumn);
      s.number(kPanelWeightCol, area_m2 * kg_per_m2_, kColumn);
      append_ids(ids, panel.neighbours);
      s.text(30, ids, kPlain);
      if (worst_joint_[p] >= 0) {
        const Joint& joint = package_.joints[worst_joint_[p]];
        s.text(31, joint.id, kPlain);
        s.number(32, joint.dev * mm_, kColumn);
      }
      const bool pass = !panel_fails_[p];
      s.text(33, status(pass), status_style(pass));
      rows.end_row();
    }
    rows.finish();
  }

  void write_joints(internal::ZipWriter& zip) {
    TableRows rows(*this, zip, kJoints);
    const double epsilon = package_.audit.tolerance_absolute;
    for (const Joint& joint : package_.joints) {
      SheetXml& s = rows.begin_row();
      s.text(0, joint.id, kPlain);
      s.text(1, package_.panels[joint.panel_a].id, kPlain);
      s.text(2, package_.panels[joint.panel_b].id, kPlain);
      s.number(3, joint.node_u, kColumn);
      s.number(4, joint.node_v, kColumn);
      s.number(5, joint.length * mm_, kColumn);
      s.number(6, joint.dev_u * mm_, kColumn);
      s.number(7, joint.dev_v * mm_, kColumn);
      s.number(8, joint.dev * mm_, kColumn);
      s.number(9, joint.dev / epsilon, kColumn);
      s.number(10, joint.gap * mm_, kColumn);
      s.number(11, joint.slip * mm_, kColumn);
      s.number(12, joint.step * mm_, kColumn);
      s.text(13, status(joint.pass), status_style(joint.pass));
      rows.end_row();
    }
    rows.finish();
  }

  void write_nodes(internal::ZipWriter& zip) {
    TableRows rows(*this, zip, kNodes);
    std::string ids;
    for (const Node& node : package_.nodes) {
      SheetXml& s = rows.begin_row();
      s.number(0, node.index, kColumn);
      for (int c = 0; c < 3; ++c) s.number(1 + c, node.position[c] * mm_, kColumn);
      s.number(4, node.valence, kColumn);
      s.text(5, node.is_boundary ? "yes" : "no", kPlain);
      s.number(6, static_cast<double>(node.panels.size()), kColumn);
      append_ids(ids, node.panels);
      s.text(7, ids, kPlain);
      ids.clear();
      for (int m : node.members) {
        if (!ids.empty()) ids += ' ';
        ids += package_.members[m].id;
      }
      s.text(8, ids, kPlain);
      rows.end_row();
    }
    rows.finish();
  }

  void write_members(internal::ZipWriter& zip) {
    TableRows rows(*this, zip, kMembers);
    for (const Member& member : package_.members) {
      SheetXml& s = rows.begin_row();
      s.text(0, member.id, kPlain);
      s.number(1, member.node_u, kColumn);
      s.number(2, member.node_v, kColumn);
      s.number(3, member.length * mm_, kColumn);
      s.number(4, member.dihedral_deg, kColumn);
      s.text(5, member.is_boundary ? "yes" : "no", kPlain);
      s.text(6, member.member_type, kPlain);
      rows.end_row();
    }
    rows.finish();
  }

  void write_cutting(internal::ZipWriter& zip) {
    TableRows rows(*this, zip, kCutting);
    for (const TypeCuttingPlan& type_plan : plan_.types) {
      const PanelType& type = package_.types.at(type_plan.type);
      SheetXml& s = rows.begin_row();
      s.text(0, type.id, kPlain);
      s.number(1, type.count, kColumn);
      s.number(2, type.front_count, kColumn);
      s.number(3, type.back_count, kColumn);
      s.number(4, type.area * m2_, kColumn);
      const double cut_m2 = type_plan.cut.cut_area_mm2 * 1e-6;
      s.number(5, cut_m2, kColumn);
      s.formula(6, cell(s.row(), 1) + "*" + cell(s.row(), 5), type.count * cut_m2, kColumn);
      s.number(7, type_plan.cut.inset_mm, kColumn);
      s.number(8, type_plan.sheet_width_mm, kColumn);
      s.number(9, type_plan.sheet_height_mm, kColumn);
      s.number(10, type_plan.kerf_mm, kColumn);
      s.number(11, type_plan.parts_per_sheet, kColumn);
      s.number(12, type_plan.sheet_count, kColumn);
      s.number(13, type_plan.yield_pct, kColumn);
      s.number(14, type_plan.full_sheet_yield_pct, kColumn);
      s.text(15, type_plan.layout, kPlain);
      rows.end_row();
    }
    rows.finish();
  }

  static void entry(internal::ZipWriter& zip, const std::string& name, const std::string& xml) {
    zip.begin_entry(name);
    zip.write(kXmlDeclaration);
    zip.write(xml);
    zip.end_entry();
  }

  // Everything but the worksheets: content types, relationships, document properties (the date
  // fixed, so reruns are identical), the workbook with its sheets and filter ranges, the styles.
  void write_package_parts(internal::ZipWriter& zip) const {
    const std::string sheet_type = "application/vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml";
    std::string types =
        "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\"><Default Extension=\"rels\" "
        "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/><Default Extension=\"xml\" "
        "ContentType=\"application/xml\"/><Override PartName=\"/docProps/app.xml\" "
        "ContentType=\"application/vnd.openxmlformats-officedocument.extended-properties+xml\"/><Override "
        "PartName=\"/docProps/core.xml\" ContentType=\"application/vnd.openxmlformats-package.core-properties+xml\"/>"
        "<Override PartName=\"/xl/styles.xml\" "
        "ContentType=\"application/vnd.openxmlformats-officedocument.spreadsheetml.styles+xml\"/><Override "
        "PartName=\"/xl/workbook.xml\" "
        "ContentType=\"application/vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml\"/>";
    for (size_t s = 0; s < sheets_.size(); ++s)
      types += "<Override PartName=\"/xl/worksheets/sheet" + std::to_string(s + 1) + ".xml\" ContentType=\"" +
               sheet_type + "\"/>";
    types += "</Types>";
    entry(zip, "[Content_Types].xml", types);
    entry(zip, "_rels/.rels",
          "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\"><Relationship "
          "Id=\"rId1\" Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/officeDocument\" "
          "Target=\"xl/workbook.xml\"/><Relationship Id=\"rId2\" "
          "Type=\"http://schemas.openxmlformats.org/package/2006/relationships/metadata/core-properties\" "
          "Target=\"docProps/core.xml\"/><Relationship Id=\"rId3\" "
          "Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/extended-properties\" "
          "Target=\"docProps/app.xml\"/></Relationships>");

    std::string app =
        "<Properties xmlns=\"http://schemas.openxmlformats.org/officeDocument/2006/extended-properties\" "
        "xmlns:vt=\"http://schemas.openxmlformats.org/officeDocument/2006/docPropsVTypes\"><Application>tessella"
        "</Application><DocSecurity>0</DocSecurity><ScaleCrop>false</ScaleCrop><HeadingPairs><vt:vector size=\"2\" "
        "baseType=\"variant\"><vt:variant><vt:lpstr>Worksheets</vt:lpstr></vt:variant><vt:variant><vt:i4>" +
        std::to_string(sheets_.size()) + "</vt:i4></vt:variant></vt:vector></HeadingPairs><TitlesOfParts><vt:vector size=\"" +
        std::to_string(sheets_.size()) + "\" baseType=\"lpstr\">";
    for (const Sheet& sheet : sheets_) app += "<vt:lpstr>" + escaped(sheet.name) + "</vt:lpstr>";
    app += "</vt:vector></TitlesOfParts><LinksUpToDate>false</LinksUpToDate><SharedDoc>false</SharedDoc>"
           "<HyperlinksChanged>false</HyperlinksChanged><AppVersion>12.0000</AppVersion></Properties>";
    entry(zip, "docProps/app.xml", app);
    entry(zip, "docProps/core.xml",
          "<cp:coreProperties xmlns:cp=\"http://schemas.openxmlformats.org/package/2006/metadata/core-properties\" "
          "xmlns:dc=\"http://purl.org/dc/elements/1.1/\" xmlns:dcterms=\"http://purl.org/dc/terms/\" "
          "xmlns:dcmitype=\"http://purl.org/dc/dcmitype/\" xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">"
          "<dc:title>" + escaped(package_.job.project_name + " — fabrication schedule") +
          "</dc:title><dc:subject>Panel placement schedule and tolerance audit</dc:subject><dc:creator></dc:creator>"
          "<dc:description>" + escaped("tessella " + package_.job.tool_version) +
          "</dc:description><cp:lastModifiedBy></cp:lastModifiedBy><dcterms:created xsi:type=\"dcterms:W3CDTF\">"
          "2000-01-01T00:00:00Z</dcterms:created><dcterms:modified xsi:type=\"dcterms:W3CDTF\">2000-01-01T00:00:00Z"
          "</dcterms:modified></cp:coreProperties>");

    std::string workbook =
        "<workbook xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\" "
        "xmlns:r=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships\"><workbookPr/><bookViews>"
        "<workbookView xWindow=\"240\" yWindow=\"15\" windowWidth=\"16095\" windowHeight=\"9660\"/></bookViews><sheets>";
    std::string relationships =
        "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">";
    std::string filters;
    for (size_t s = 0; s < sheets_.size(); ++s) {
      const std::string id = std::to_string(s + 1);
      workbook += "<sheet name=\"" + escaped(sheets_[s].name) + "\" sheetId=\"" + id + "\" r:id=\"rId" + id + "\"/>";
      relationships += "<Relationship Id=\"rId" + id +
                       "\" Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/worksheet\" "
                       "Target=\"worksheets/sheet" + id + ".xml\"/>";
      const Table& table = tables_[sheets_[s].table];
      filters += "<definedName name=\"_xlnm._FilterDatabase\" localSheetId=\"" + std::to_string(s) +
                 "\" hidden=\"1\">" + escaped(sheet_reference(sheets_[s].name)) + "!$A$1:$" +
                 column_name(static_cast<int>(table.columns.size()) - 1) + "$" +
                 std::to_string(std::max(sheets_[s].rows, 0L) + 1) + "</definedName>";
    }
    workbook += "</sheets><definedNames>" + filters + "</definedNames><calcPr calcId=\"124519\" fullCalcOnLoad=\"1\"/></workbook>";
    relationships += "<Relationship Id=\"rId" + std::to_string(sheets_.size() + 1) +
                     "\" Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/styles\" "
                     "Target=\"styles.xml\"/></Relationships>";
    entry(zip, "xl/workbook.xml", workbook);
    entry(zip, "xl/_rels/workbook.xml.rels", relationships);
    entry(zip, "xl/styles.xml",
          "<styleSheet xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\"><numFmts count=\"5\">"
          "<numFmt numFmtId=\"164\" formatCode=\"0\"/><numFmt numFmtId=\"165\" formatCode=\"0.000\"/>"
          "<numFmt numFmtId=\"166\" formatCode=\"0.0000\"/><numFmt numFmtId=\"167\" formatCode=\"0.00\"/>"
          "<numFmt numFmtId=\"168\" formatCode=\"0.000000\"/></numFmts><fonts count=\"3\"><font><sz val=\"11\"/>"
          "<color rgb=\"FF000000\"/><name val=\"Calibri\"/><family val=\"2\"/></font><font><b/><sz val=\"11\"/>"
          "<color rgb=\"FF000000\"/><name val=\"Calibri\"/><family val=\"2\"/></font><font><b/><sz val=\"11\"/>"
          "<color rgb=\"FFC00000\"/><name val=\"Calibri\"/><family val=\"2\"/></font></fonts><fills count=\"3\">"
          "<fill><patternFill patternType=\"none\"/></fill><fill><patternFill patternType=\"gray125\"/></fill>"
          "<fill><patternFill patternType=\"solid\"><fgColor rgb=\"FFDDE4EE\"/><bgColor indexed=\"64\"/>"
          "</patternFill></fill></fills><borders count=\"2\"><border><left/><right/><top/><bottom/><diagonal/>"
          "</border><border><left/><right/><top/><bottom style=\"thin\"><color auto=\"1\"/></bottom><diagonal/>"
          "</border></borders><cellStyleXfs count=\"1\"><xf numFmtId=\"0\" fontId=\"0\" fillId=\"0\" borderId=\"0\"/>"
          "</cellStyleXfs><cellXfs count=\"8\"><xf numFmtId=\"0\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\"/>"
          "<xf numFmtId=\"0\" fontId=\"1\" fillId=\"2\" borderId=\"1\" xfId=\"0\" applyFont=\"1\" applyFill=\"1\" "
          "applyBorder=\"1\"/><xf numFmtId=\"164\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\" "
          "applyNumberFormat=\"1\"/><xf numFmtId=\"165\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\" "
          "applyNumberFormat=\"1\"/><xf numFmtId=\"166\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\" "
          "applyNumberFormat=\"1\"/><xf numFmtId=\"167\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\" "
          "applyNumberFormat=\"1\"/><xf numFmtId=\"168\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\" "
          "applyNumberFormat=\"1\"/><xf numFmtId=\"0\" fontId=\"2\" fillId=\"0\" borderId=\"0\" xfId=\"0\" "
          "applyFont=\"1\"/></cellXfs><cellStyles count=\"1\"><cellStyle name=\"Normal\" xfId=\"0\" builtinId=\"0\"/>"
          "</cellStyles><dxfs count=\"0\"/><tableStyles count=\"0\" defaultTableStyle=\"TableStyleMedium9\" "
          "defaultPivotStyle=\"PivotStyleLight16\"/></styleSheet>");
  }

  static std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
  }

  static constexpr int kPanelAreaCol = 28, kPanelWeightCol = 29;

  const Package& package_;
  const ScheduleOptions& options_;
  const CuttingPlan& plan_;
  std::string path_;
  std::uint64_t zip64_above_;
  double mm_ = 1000.0, m2_ = 1.0, kg_per_m2_ = 25.0;
  std::vector<int> order_;
  std::vector<int> worst_joint_;
  std::vector<bool> panel_fails_;
  std::vector<Table> tables_;
  std::vector<Sheet> sheets_;
  std::vector<SummaryRow> summary_;
  double total_area_m2_ = 0.0, total_weight_kg_ = 0.0, max_dev_mm_ = 0.0;
  long violations_ = 0, sheets_total_ = 0;
};

}  // namespace

namespace internal {

void write_schedule_xlsx_with_sheet_rows(const std::string& path, const Package& package,
                                         const ScheduleOptions& options, long max_rows_per_sheet,
                                         std::uint64_t zip64_offsets_above) {
  if (max_rows_per_sheet < 2 || max_rows_per_sheet > kExcelMaxRows)
    throw InvalidInput("schedule: rows per sheet must be 2.." + std::to_string(kExcelMaxRows));
  check_package(package);
  CuttingPlan computed;
  if (options.cutting_plan == nullptr) computed = cutting_plan(package);
  const CuttingPlan& plan = options.cutting_plan != nullptr ? *options.cutting_plan : computed;
  ScheduleWriter writer(package, options, plan, path, max_rows_per_sheet, zip64_offsets_above);
  write_file_atomically(path, [&](std::ostream& out) { writer.write(out); }, true);
}

}  // namespace internal

void write_schedule_xlsx(const std::string& path, const Package& package, const ScheduleOptions& options) {
  internal::write_schedule_xlsx_with_sheet_rows(path, package, options, internal::kExcelMaxRows);
}

}  // namespace tessella
