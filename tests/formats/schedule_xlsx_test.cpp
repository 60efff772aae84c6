#include "formats/write_schedule_xlsx.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "fabricate/build_package.h"
#include "formats/write_assembly_glb.h"
#include "formats/internal/schedule_sheet_rows.h"
#include "tests/support/export_readers.h"
#include "tests/support/export_shapes.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using nlohmann::json;
using testing::vault_package;

const json* sheet(const json& book, const std::string& name) {
  for (const json& s : book["sheets"])
    if (s["name"] == name) return &s;
  return nullptr;
}

int column(const json& s, const std::string& header) {
  for (size_t c = 0; c < s["headers"].size(); ++c)
    if (s["headers"][c] == header) return static_cast<int>(c);
  ADD_FAILURE() << "no column " << header << " in " << s["name"];
  return 0;
}

std::string column_letters(int count) {
  std::string name;
  for (int c = count; c > 0; c = (c - 1) / 26) name.insert(name.begin(), char('A' + (c - 1) % 26));
  return name;
}

json summary_value(const json& book, const std::string& item) {
  const json& s = *sheet(book, "Summary");
  for (const json& row : s["rows"])
    if (row[0] == item) return row[1];
  ADD_FAILURE() << "no Summary item " << item;
  return nullptr;
}

// Each test writes and reads its own workbook in its own folder, so ctest may run them in parallel.
class ScheduleXlsx : public ::testing::Test {
 protected:
  void SetUp() override {
    package_ = std::make_unique<Package>(vault_package());
    package_->job.issue_date = "2026-03-14";
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = testing::fresh_temp_dir("schedule_xlsx_" + name);
    write_schedule_xlsx((dir_ / "schedule.xlsx").string(), *package_, cutting_plan(*package_));
    book_ = std::make_unique<json>(testing::read_xlsx(dir_ / "schedule.xlsx"));
  }
  std::unique_ptr<Package> package_;
  std::filesystem::path dir_;
  std::unique_ptr<json> book_;
};

TEST_F(ScheduleXlsx, openpyxl_finds_every_sheet_with_frozen_header_and_id_column_and_one_autofilter) {
  ASSERT_FALSE(book_->is_null());
  std::vector<std::string> names;
  for (const json& s : (*book_)["sheets"]) names.push_back(s["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"Summary", "Types", "Panels", "Joints", "Nodes", "Members",
                                             "Cutting", "Legend"}));
  const Package& p = *package_;
  const std::map<std::string, size_t> rows = {{"Types", p.types.size()},   {"Panels", p.panels.size()},
                                              {"Joints", p.joints.size()}, {"Nodes", p.nodes.size()},
                                              {"Members", p.members.size()}};
  for (const json& s : (*book_)["sheets"]) {
    const std::string name = s["name"];
    EXPECT_EQ(s["freeze_panes"], "B2") << name;
    EXPECT_EQ(s["tables"].get<int>(), 0) << name;  // an autofilter, not a table
    const int last_row = s["max_row"].get<int>();
    EXPECT_EQ(s["auto_filter"], "A1:" + column_letters(s["max_column"].get<int>()) + std::to_string(last_row))
        << name;
    if (rows.count(name)) { EXPECT_EQ(s["rows"].size(), rows.at(name)) << name; }
  }
  const json& panels = *sheet(*book_, "Panels");
  EXPECT_EQ(panels["headers"][0], "Panel ID");
  for (const char* header : {"Type", "Face mark", "Zone", "Sequence", "Mesh triangle", "Corner 0 X [mm]",
                             "Corner 2 Z [mm]", "Centroid X [mm]", "Normal Z [-]", "Quaternion W [-]", "Area [m²]",
                             "Weight [kg]", "Neighbours", "Worst joint", "Status"})
    column(panels, header);
  // One name for the installation face (issue 28): F/B under "Face mark", the OBJ index apart.
  for (const json& header : panels["headers"]) EXPECT_TRUE(header != "Hand" && header != "Face") << header;
  for (const json& row : panels["rows"]) {
    const std::string mark = row[column(panels, "Face mark")];
    EXPECT_TRUE(mark == "F" || mark == "B") << mark;
  }
}

// The paper schedule is Summary, Types, Panels, Cutting and Legend; the tables of one row per
// joint, node or member are hidden (printing the workbook leaves them out; unhidden they print
// as legibly). Panels' geometry and Types' drawing-frame coordinates are collapsed columns.
TEST_F(ScheduleXlsx, reference_sheets_are_hidden_and_software_columns_collapsed) {
  ASSERT_FALSE(book_->is_null());
  for (const json& s : (*book_)["sheets"]) {
    const std::string name = s["name"];
    const bool reference = name == "Joints" || name == "Nodes" || name == "Members";
    EXPECT_EQ(s["state"], reference ? "hidden" : "visible") << name;
  }
  const json& panels = *sheet(*book_, "Panels");
  const int first_reference = column(panels, "Mesh triangle");
  EXPECT_EQ(first_reference, column(panels, "Status") + 1);  // the site's columns come first
  for (int c = 0; c < panels["max_column"].get<int>(); ++c)
    EXPECT_EQ(panels["columns"][c]["hidden"].get<bool>(), c >= first_reference) << panels["headers"][c];
  const json& types = *sheet(*book_, "Types");
  for (int c = 0; c < types["max_column"].get<int>(); ++c) {
    const std::string header = types["headers"][c];
    EXPECT_EQ(types["columns"][c]["hidden"].get<bool>(), header == "x1 [mm]" || header == "x2 [mm]" || header == "y2 [mm]")
        << header;
  }
}

// Every sheet prints on A4 at one scale of at least 65 %: the 11 pt text at 7.15 pt or more. Its
// columns are split into pages across at the stored breaks, each page's printed (not hidden)
// columns — and the repeated ID column — fit the paper between the margins at that scale, taking
// a column's printed width as LibreOffice's, 7 pt per stored width unit (measured; Excel's is
// narrower). Header row and ID column repeat on every page.
TEST_F(ScheduleXlsx, every_sheet_prints_on_a4_at_7_pt_or_more_with_each_page_of_columns_fitting_the_paper) {
  ASSERT_FALSE(book_->is_null());
  for (const json& s : (*book_)["sheets"]) {
    SCOPED_TRACE(s["name"].get<std::string>());
    EXPECT_EQ(s["paper_size"], 9);  // A4
    EXPECT_FALSE(s["fit_to_page"].get<bool>());  // an explicit scale: fit-to would drop the breaks
    const int scale = s["scale"].is_null() ? 100 : s["scale"].get<int>();
    EXPECT_GE(11.0 * scale / 100.0, 7.0) << scale;
    EXPECT_LE(scale, 100);
    EXPECT_EQ(s["print_title_rows"], "$1:$1");
    EXPECT_EQ(s["print_title_cols"], "$A:$A");
    EXPECT_EQ(s["header_left"], package_->job.project_name);
    const double paper_across_pt = s["orientation"] == "landscape" ? 841.89 : 595.28;
    const json& margins = s["margins"];
    const double room_pt = (paper_across_pt - 72.0 * (margins[0].get<double>() + margins[1].get<double>())) * 100.0 / scale;
    std::vector<int> starts{0};
    for (const json& b : s["column_breaks"]) starts.push_back(b.get<int>());
    starts.push_back(s["max_column"].get<int>());
    const json& columns = s["columns"];
    const auto printed_pt = [&](int c) {
      return columns[c]["hidden"].get<bool>() ? 0.0 : 7.0 * columns[c]["width"].get<double>();
    };
    for (size_t page = 0; page + 1 < starts.size(); ++page) {
      double width_pt = starts[page] > 0 ? printed_pt(0) : 0.0;
      for (int c = starts[page]; c < starts[page + 1]; ++c) width_pt += printed_pt(c);
      EXPECT_LE(width_pt, room_pt) << "page across " << page + 1;
    }
  }
}

// LibreOffice prints the workbook as a contractor would: a 400-panel vault on at most
// 1 (Summary) + 1 (Types) + ⌈400 / 70⌉ (Panels: a portrait page at 65–100 % holds 70 rows or more)
// + 2 (Cutting) + 1 (Legend) = 11 A4 pages, no page blank, no text below 7 pt — and none of the
// ~1,100 joint, node and member rows, which are hidden.
TEST(ScheduleXlsxFile, libreoffice_prints_it_on_few_pages_with_no_text_below_7_pt) {
  const Package package = vault_package({.columns = 40, .rows = 5});
  ASSERT_EQ(package.panels.size(), 400u);
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_print");
  write_schedule_xlsx((dir / "schedule.xlsx").string(), package, cutting_plan(package));
  const auto r = testing::run_command("soffice --headless --norestore -env:UserInstallation=file://" +
                                      (dir / "lo-profile").string() + " --convert-to pdf --outdir " +
                                      testing::quoted(dir) + " " + testing::quoted(dir / "schedule.xlsx"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json pdf = testing::read_pdf_text_sizes(dir / "schedule.pdf");
  ASSERT_FALSE(pdf.is_null());
  EXPECT_FALSE(pdf["scaled_text"].get<bool>());  // so the Tf sizes are the printed sizes
  EXPECT_GT(pdf["text_runs"].get<int>(), 400);
  EXPECT_GE(pdf["min_font_pt"].get<double>(), 7.0);
  EXPECT_GE(pdf["pages"].get<int>(), 1 + 1 + 6 + 1 + 1);
  EXPECT_LE(pdf["pages"].get<int>(), 11);
  EXPECT_EQ(pdf["blank_pages"], json::array());
}

TEST_F(ScheduleXlsx, the_document_date_is_the_issue_date) {
  ASSERT_FALSE(book_->is_null());
  EXPECT_EQ((*book_)["created"], "2026-03-14");
  EXPECT_EQ(summary_value(*book_, "Issue date"), "2026-03-14");
}

TEST_F(ScheduleXlsx, the_legend_explains_every_column_code_and_the_mirror_policy) {
  ASSERT_FALSE(book_->is_null());
  const json* legend = sheet(*book_, "Legend");
  ASSERT_NE(legend, nullptr);
  std::string text;
  for (const json& row : (*legend)["rows"])
    for (const json& cell : row) text += cell.is_string() ? cell.get<std::string>() + "\n" : "";
  for (const char* code : {"Zone", "Sequence", "Face mark", "Mesh triangle", "Status", "Units", "Mirror policy",
                           "--no-mirror", "Joints, Nodes, Members"})
    EXPECT_NE(text.find(code), std::string::npos) << code;
  for (const json& s : (*book_)["sheets"])
    for (const json& row : s["rows"])
      for (const json& cell : row)
        if (cell.is_string()) { EXPECT_EQ(cell.get<std::string>().find("fabricate/"), std::string::npos) << cell; }
}

// LibreOffice, headless, recomputes and saves the first sheet as CSV: the Summary opens without
// repair and states the issue date and the counts.
TEST_F(ScheduleXlsx, libreoffice_opens_it_and_reads_the_summary) {
  const auto out = dir_ / "libreoffice";
  const auto r = testing::run_command("soffice --headless --norestore -env:UserInstallation=file://" +
                                      (dir_ / "lo-profile").string() + " --convert-to csv --outdir " +
                                      testing::quoted(out) + " " + testing::quoted(dir_ / "schedule.xlsx"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = testing::read_file(out / "schedule.csv");
  EXPECT_NE(csv.find("Issue date," + package_->job.issue_date), std::string::npos) << csv;
  EXPECT_NE(csv.find("Panels," + std::to_string(package_->panels.size())), std::string::npos) << csv;
  EXPECT_NE(csv.find("--no-mirror"), std::string::npos);
}

TEST_F(ScheduleXlsx, numbers_are_numbers_and_every_fractional_column_names_its_unit) {
  ASSERT_FALSE(book_->is_null());
  for (const json& s : (*book_)["sheets"]) {
    if (s["name"] == "Summary") continue;  // item / value pairs: the unit is in the item
    for (size_t c = 0; c < s["headers"].size(); ++c) {
      const std::string header = s["headers"][c];
      bool any_fraction = false;
      for (const json& row : s["rows"]) {
        if (header.find("[mm]") != std::string::npos || header.find("[m²]") != std::string::npos) {
          EXPECT_TRUE(row[c].is_number()) << s["name"] << " " << header << " " << row[c];
        }
        if (row[c].is_number_float() && row[c].get<double>() != std::floor(row[c].get<double>()))
          any_fraction = true;
      }
      if (any_fraction) { EXPECT_NE(header.find('['), std::string::npos) << s["name"] << ": " << header; }
    }
  }
}

TEST_F(ScheduleXlsx, formula_cells_cache_the_values_their_formulas_compute) {
  ASSERT_FALSE(book_->is_null());
  const json& formulas = (*book_)["formulas"];
  // Summary totals, per-type totals on Types and Cutting.
  EXPECT_GE(formulas.size(), 8u + 2 * package_->types.size());
  for (const json& f : formulas) {
    ASSERT_FALSE(f["evaluated"].is_null()) << f["formula"];
    ASSERT_TRUE(f["cached"].is_number()) << f["formula"];
    const double cached = f["cached"], evaluated = f["evaluated"];
    EXPECT_NEAR(cached, evaluated, 1e-9 * std::max(1.0, std::fabs(evaluated)))
        << f["sheet"] << "!" << f["cell"] << " " << f["formula"];
  }
  const Package& p = *package_;
  double area_m2 = 0.0;
  for (const Panel& panel : p.panels) area_m2 += panel.area;
  EXPECT_EQ(summary_value(*book_, "Panels").get<double>(), static_cast<double>(p.panels.size()));
  EXPECT_EQ(summary_value(*book_, "Types").get<double>(), static_cast<double>(p.types.size()));
  EXPECT_NEAR(summary_value(*book_, "Repetition ratio (panels / types) [-]").get<double>(),
              double(p.panels.size()) / p.types.size(), 1e-12);
  EXPECT_NEAR(summary_value(*book_, "Total area [m²]").get<double>(), area_m2, 1e-9);
  // 10 mm float glass at 2500 kg/m³ is 25 kg/m².
  EXPECT_NEAR(summary_value(*book_, "Total weight [kg]").get<double>(), 25.0 * area_m2, 1e-9);
  EXPECT_NEAR(summary_value(*book_, "Max joint deviation [mm]").get<double>(), p.audit.dev_max * 1000.0, 1e-9);
  EXPECT_NEAR(summary_value(*book_, "Tolerance ε [mm]").get<double>(), p.audit.tolerance_absolute * 1000.0, 1e-9);
  EXPECT_NEAR(summary_value(*book_, "Tolerance ε [% of diagonal]").get<double>(),
              p.audit.tolerance_relative * 100.0, 1e-12);
  EXPECT_EQ(summary_value(*book_, "Input SHA-256"), p.job.input_sha256);
  EXPECT_EQ(summary_value(*book_, "Audit"), p.audit.pass ? "PASS" : "FAIL");
  // The vault's strips are types of 10 panels each: every type and every panel repeats.
  EXPECT_EQ(summary_value(*book_, "Types repeated (2 or more panels)").get<double>(), double(p.types.size()));
  EXPECT_EQ(summary_value(*book_, "Unique panels (alone in their type)").get<double>(), 0.0);
  EXPECT_EQ(summary_value(*book_, "Panels that repeat [%]").get<double>(), 100.0);
}

// Two custom panels among 18 (types of 5, 9, 2, 1 and 1 panels): the Summary's rows state the
// package's figures, and their formulas over the Types counts compute the same.
TEST(ScheduleXlsxFile, summary_states_the_repeat_figures_of_the_package) {
  Panelization p = testing::flat_staircase({3, 5, 1}, {1.0, 0.5, 0.8});
  testing::make_custom_panel(p, 0);
  testing::make_custom_panel(p, 9);
  const Package package = build_package(p, {.tolerance = {.value = 0.004, .is_relative = false}});
  ASSERT_EQ(package.audit.repeat.unique_panels, 2);
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_repeat_share");
  write_schedule_xlsx((dir / "schedule.xlsx").string(), package, cutting_plan(package));
  const json book = testing::read_xlsx(dir / "schedule.xlsx");
  ASSERT_FALSE(book.is_null());
  EXPECT_EQ(summary_value(book, "Types").get<double>(), 5.0);
  EXPECT_EQ(summary_value(book, "Types repeated (2 or more panels)").get<double>(), 3.0);
  EXPECT_EQ(summary_value(book, "Unique panels (alone in their type)").get<double>(), 2.0);
  EXPECT_NEAR(summary_value(book, "Panels that repeat [%]").get<double>(), 100.0 * 16.0 / 18.0, 1e-12);
  int repeat_formulas = 0;
  for (const json& f : book["formulas"]) {
    if (f["sheet"] != "Summary") continue;
    ASSERT_FALSE(f["evaluated"].is_null()) << f["formula"];
    EXPECT_NEAR(f["cached"].get<double>(), f["evaluated"].get<double>(), 1e-9) << f["cell"] << " " << f["formula"];
    const std::string formula = f["formula"];
    repeat_formulas += formula.find("COUNTIF(Types!") != std::string::npos;
  }
  EXPECT_EQ(repeat_formulas, 2);  // types repeated and unique panels
}

// A remeshed run (issue 27): the layout note is the Summary's first row, the rows of an ordinary
// package follow it in their order, and the formulas that count the other sheets still compute
// what they cache (their references moved down with the rows).
TEST(ScheduleXlsxFile, a_remeshed_package_s_summary_states_its_layout_on_the_first_row) {
  Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_layout");
  write_schedule_xlsx((dir / "plain.xlsx").string(), package, cutting_plan(package));
  package.run.layout = testing::remeshed_layout_record(static_cast<int>(package.panels.size()));
  write_schedule_xlsx((dir / "remeshed.xlsx").string(), package, cutting_plan(package));
  const json plain = testing::read_xlsx(dir / "plain.xlsx"), remeshed = testing::read_xlsx(dir / "remeshed.xlsx");
  ASSERT_FALSE(plain.is_null());
  ASSERT_FALSE(remeshed.is_null());
  const json& plain_rows = (*sheet(plain, "Summary"))["rows"];
  const json& rows = (*sheet(remeshed, "Summary"))["rows"];
  EXPECT_EQ(plain_rows[0][0], "Project");  // an ordinary package: no layout row
  for (const json& row : plain_rows) EXPECT_NE(row[0], "Layout");
  ASSERT_EQ(rows.size(), plain_rows.size() + 1);
  EXPECT_EQ(rows[0][0], "Layout");
  EXPECT_EQ(rows[0][1], package.run.layout->note);
  for (size_t r = 0; r < plain_rows.size(); ++r) EXPECT_EQ(rows[r + 1], plain_rows[r]) << r;
  for (const json& f : remeshed["formulas"]) {
    if (f["sheet"] != "Summary") continue;
    ASSERT_FALSE(f["evaluated"].is_null()) << f["formula"];
    EXPECT_NEAR(f["cached"].get<double>(), f["evaluated"].get<double>(), 1e-9) << f["cell"] << " " << f["formula"];
  }
}

TEST_F(ScheduleXlsx, placement_schedule_is_in_installation_order_with_corners_in_mm) {
  ASSERT_FALSE(book_->is_null());
  const json& panels = *sheet(*book_, "Panels");
  std::map<std::string, const Panel*> panel_of;
  for (const Panel& panel : package_->panels) panel_of[panel.id] = &panel;
  int previous = 0;
  const int x0 = column(panels, "Corner 0 X [mm]");
  const int sequence = column(panels, "Sequence");
  for (const json& row : panels["rows"]) {
    const Panel& panel = *panel_of.at(row[0].get<std::string>());
    EXPECT_GT(row[sequence].get<int>(), previous);
    previous = row[sequence].get<int>();
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(row[x0 + 3 * k + c].get<double>(), panel.corners(k, c) * 1000.0);
  }
}

TEST_F(ScheduleXlsx, panel_ids_equal_the_assembly_model_and_the_package_ids) {
  ASSERT_FALSE(book_->is_null());
  write_assembly_glb((dir_ / "assembly.glb").string(), *package_);
  const json glb = testing::validate_gltf(dir_ / "assembly.glb");
  ASSERT_FALSE(glb.is_null());
  std::vector<std::string> glb_ids, xlsx_ids;
  for (const json& node : glb["gltf"]["nodes"])
    if (node.contains("extras") && node["extras"].contains("panel_id")) glb_ids.push_back(node["extras"]["panel_id"]);
  for (const json& row : (*sheet(*book_, "Panels"))["rows"]) xlsx_ids.push_back(row[0]);
  EXPECT_EQ(glb_ids, xlsx_ids);  // both in installation order
  EXPECT_EQ(std::set<std::string>(xlsx_ids.begin(), xlsx_ids.end()).size(), xlsx_ids.size());
  // The package lists its panels in face order (panels.csv writes them so: PackageTables tests):
  // the same IDs as a set.
  std::set<std::string> package_ids;
  for (const Panel& panel : package_->panels) package_ids.insert(panel.id);
  EXPECT_EQ(package_ids, std::set<std::string>(xlsx_ids.begin(), xlsx_ids.end()));
}

TEST_F(ScheduleXlsx, cutting_sheet_lists_every_sheet_and_type_and_the_summary_the_order) {
  ASSERT_FALSE(book_->is_null());
  const json& cutting = *sheet(*book_, "Cutting");
  const CuttingPlan plan = cutting_plan(*package_);
  size_t rows = 0;
  std::map<std::string, int> parts_of_type;
  for (const SheetLayout& s : plan.sheets) {
    std::set<int> types;
    for (const PlacedPart& part : s.parts) types.insert(part.type);
    bool first = true;
    for (const int t : types) {
      ASSERT_LT(rows, cutting["rows"].size());
      const json& row = cutting["rows"][rows++];
      EXPECT_EQ(row[0], s.id);
      EXPECT_EQ(row[column(cutting, "Type ID")], package_->types[t].id);
      EXPECT_EQ(row[column(cutting, "Sheets")].get<int>(), first ? 1 : 0);
      parts_of_type[package_->types[t].id] += row[column(cutting, "Parts")].get<int>();
      first = false;
    }
  }
  EXPECT_EQ(rows, cutting["rows"].size());
  for (const PanelType& type : package_->types) EXPECT_EQ(parts_of_type[type.id], type.count) << type.id;
}

TEST(ScheduleXlsxFile, rerun_gives_identical_bytes) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_rerun");
  write_schedule_xlsx((dir / "a.xlsx").string(), package, cutting_plan(package));
  std::this_thread::sleep_for(std::chrono::milliseconds(2100));  // past the zip's 2 s time resolution
  write_schedule_xlsx((dir / "b.xlsx").string(), package, cutting_plan(package));
  const std::string a = testing::file_bytes(dir / "a.xlsx");
  EXPECT_GT(a.size(), 5000u);
  EXPECT_EQ(a, testing::file_bytes(dir / "b.xlsx"));
}

TEST(ScheduleXlsxFile, millimetre_model_gives_the_same_schedule_in_mm) {
  const Package metres = vault_package();
  const Package millimetres = vault_package(
      {.cell_length = 1200.0, .noise = 2.0, .tolerance_absolute = 4.0, .units = LengthUnit::mm});
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_units");
  write_schedule_xlsx((dir / "m.xlsx").string(), metres, cutting_plan(metres));
  write_schedule_xlsx((dir / "mm.xlsx").string(), millimetres, cutting_plan(millimetres));
  const json a = testing::read_xlsx(dir / "m.xlsx");
  const json b = testing::read_xlsx(dir / "mm.xlsx");
  ASSERT_FALSE(a.is_null());
  ASSERT_FALSE(b.is_null());
  for (const char* name : {"Types", "Panels", "Joints"}) {
    const json& ra = (*sheet(a, name))["rows"];
    const json& rb = (*sheet(b, name))["rows"];
    ASSERT_EQ(ra.size(), rb.size());
    for (size_t r = 0; r < ra.size(); ++r)
      for (size_t c = 0; c < ra[r].size(); ++c) {
        if (ra[r][c].is_number())
          EXPECT_NEAR(ra[r][c].get<double>(), rb[r][c].get<double>(), 1e-6 * std::max(1.0, std::fabs(ra[r][c].get<double>())))
              << name << " row " << r << " col " << c;
        else
          EXPECT_EQ(ra[r][c], rb[r][c]);
      }
  }
}

TEST(ScheduleXlsxFile, missing_folder_throws_io_error_and_leaves_no_temporary_file) {
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_errors");
  const Package vault = vault_package();
  const CuttingPlan plan = cutting_plan(vault);
  EXPECT_THROW(write_schedule_xlsx((dir / "missing" / "s.xlsx").string(), vault, plan), IoError);
  Package bad = vault;
  bad.joints[0].panel_b = 10000;
  EXPECT_THROW(write_schedule_xlsx((dir / "s.xlsx").string(), bad, plan), InvalidInput);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

std::vector<std::string> sheet_names(const json& book) {
  std::vector<std::string> names;
  for (const json& s : book["sheets"]) names.push_back(s["name"]);
  return names;
}

// Excel stops at 1,048,576 rows; with the limit lowered to a few rows the vault's tables continue
// on "Panels (2)", "Joints (2)", "Joints (3)", … exactly as a 1M-panel schedule's Joints do.
TEST(ScheduleXlsxFile, tables_longer_than_a_sheet_continue_on_numbered_sheets_with_the_header_repeated) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_continued");
  const long data_rows = std::max<long>(1, static_cast<long>(package.panels.size() - 1) / 2);
  ASSERT_GT(static_cast<long>(package.joints.size()), 2 * data_rows);  // Joints needs three sheets or more
  internal::write_schedule_xlsx_with_sheet_rows((dir / "paged.xlsx").string(), package, cutting_plan(package), {}, data_rows + 1);
  write_schedule_xlsx((dir / "single.xlsx").string(), package, cutting_plan(package));
  const json paged = testing::read_xlsx(dir / "paged.xlsx");
  const json single = testing::read_xlsx(dir / "single.xlsx");
  ASSERT_FALSE(paged.is_null());
  ASSERT_FALSE(single.is_null());

  std::vector<std::string> expected;
  for (const std::string& name : sheet_names(single)) {
    const long rows = static_cast<long>((*sheet(single, name))["rows"].size());
    const long parts = name == "Summary" ? 1 : std::max(1L, (rows + data_rows - 1) / data_rows);
    for (long part = 0; part < parts; ++part)
      expected.push_back(part == 0 ? name : name + " (" + std::to_string(part + 1) + ")");
  }
  EXPECT_EQ(sheet_names(paged), expected);
  EXPECT_NE(std::find(expected.begin(), expected.end(), "Joints (3)"), expected.end());

  // Every continuation repeats the header, freezes it and filters it; its rows follow on.
  for (const std::string& name : sheet_names(single)) {
    const json& whole = *sheet(single, name);
    json rows = json::array();
    for (const json& s : paged["sheets"]) {
      const std::string title = s["name"];
      if (title != name && title.rfind(name + " (", 0) != 0) continue;
      EXPECT_EQ(s["headers"], whole["headers"]) << title;
      EXPECT_EQ(s["freeze_panes"], "B2") << title;
      EXPECT_EQ(s["auto_filter"], "A1:" + column_letters(s["max_column"].get<int>()) +
                                      std::to_string(s["max_row"].get<int>()))
          << title;
      if (name != "Summary") { EXPECT_LE(static_cast<long>(s["rows"].size()), data_rows) << title; }
      for (const json& row : s["rows"]) rows.push_back(row);
    }
    if (name != "Summary") { EXPECT_EQ(rows, whole["rows"]) << name; }
  }

  // The Summary's totals cover every sheet of their table: same values, formulas that say so.
  for (const json& row : (*sheet(single, "Summary"))["rows"]) {
    const json value = summary_value(paged, row[0].get<std::string>());
    if (row[1].is_number())
      EXPECT_NEAR(value.get<double>(), row[1].get<double>(), 1e-9 * std::max(1.0, std::fabs(row[1].get<double>())))
          << row[0];
    else
      EXPECT_EQ(value, row[1]) << row[0];
  }
  int covering = 0;
  for (const json& f : paged["formulas"]) {
    ASSERT_FALSE(f["evaluated"].is_null()) << f["formula"];
    EXPECT_NEAR(f["cached"].get<double>(), f["evaluated"].get<double>(),
                1e-9 * std::max(1.0, std::fabs(f["evaluated"].get<double>())))
        << f["sheet"] << "!" << f["cell"] << " " << f["formula"];
    const std::string formula = f["formula"];
    if (formula.find("'Joints (3)'!") != std::string::npos) ++covering;
  }
  EXPECT_EQ(covering, 3);  // joint count, violations, max deviation
}

// A schedule of millions of panels passes the 4 GiB of a plain ZIP and is written with ZIP64
// records; forced on for a small package, openpyxl must read the same workbook.
TEST(ScheduleXlsxFile, zip64_offsets_read_back_as_the_same_workbook) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_zip64");
  write_schedule_xlsx((dir / "plain.xlsx").string(), package, cutting_plan(package));
  internal::write_schedule_xlsx_with_sheet_rows((dir / "zip64.xlsx").string(), package, cutting_plan(package), {}, internal::kExcelMaxRows,
                                                1);
  const std::string plain = testing::file_bytes(dir / "plain.xlsx");
  const std::string zip64 = testing::file_bytes(dir / "zip64.xlsx");
  // Local headers: "version needed" 4.5 and a ZIP64 extra field (id 1, 16 bytes) after the name.
  const std::string zip64_field = std::string("[Content_Types].xml") + std::string("\x01\x00\x10\x00", 4);
  EXPECT_EQ(plain.substr(4, 2), std::string("\x14\x00", 2));
  EXPECT_EQ(zip64.substr(4, 2), std::string("\x2d\x00", 2));
  EXPECT_EQ(plain.find(zip64_field), std::string::npos);
  EXPECT_NE(zip64.find(zip64_field), std::string::npos);
  const json a = testing::read_xlsx(dir / "plain.xlsx");
  const json b = testing::read_xlsx(dir / "zip64.xlsx");
  ASSERT_FALSE(a.is_null());
  ASSERT_FALSE(b.is_null());
  EXPECT_EQ(a, b);
}

TEST(ScheduleXlsxFile, default_row_limit_is_excels) {
  EXPECT_EQ(internal::kExcelMaxRows, 1048576);
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("schedule_xlsx_default_rows");
  write_schedule_xlsx((dir / "a.xlsx").string(), package, cutting_plan(package));
  internal::write_schedule_xlsx_with_sheet_rows((dir / "b.xlsx").string(), package, cutting_plan(package), {}, 1048576);
  EXPECT_EQ(testing::file_bytes(dir / "a.xlsx"), testing::file_bytes(dir / "b.xlsx"));
  EXPECT_THROW(internal::write_schedule_xlsx_with_sheet_rows((dir / "c.xlsx").string(), package, cutting_plan(package), {}, 1),
               InvalidInput);
  EXPECT_THROW(internal::write_schedule_xlsx_with_sheet_rows((dir / "c.xlsx").string(), package, cutting_plan(package), {}, 1048577),
               InvalidInput);
}

}  // namespace
}  // namespace tessella
