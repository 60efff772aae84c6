#include "formats/write_report_html.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "core/errors.h"
#include "fabricate/build_package.h"
#include "fabricate/cutting_plan.h"
#include "package/write_package_tables.h"
#include "tests/support/export_readers.h"
#include "tests/support/export_shapes.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using nlohmann::json;
using testing::shell_quote;
using testing::vault_package;

double value(const json& report, const std::string& key) {
  if (!report["keys"].contains(key)) {
    ADD_FAILURE() << "report has no data-key " << key;
    return NAN;
  }
  return std::stod(report["keys"][key].get<std::string>());
}

// data-value attributes carry 12 significant digits.
void expect_mm(const json& report, const std::string& key, double model_value) {
  const double expected = model_value * 1000.0;
  EXPECT_NEAR(value(report, key), expected, 1e-11 * std::max(1.0, std::fabs(expected))) << key;
}

// Writes the report of `package` to `html`, checks it with xmllint (well-formed XHTML) and reads
// its data-key values back (tests/support/export_report_check.py); null when unreadable.
json written_report(const std::filesystem::path& html, const Package& package) {
  write_report_html(html.string(), package);
  const testing::CommandResult xml = testing::run_command("xmllint --noout " + shell_quote(html.string()));
  EXPECT_EQ(xml.exit_code, 0) << xml.err;
  return testing::read_report(html);
}

TEST(ReportHtml, is_well_formed_and_self_contained) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("report_html_wellformed");
  const auto html = dir / "report.html";
  const json report = written_report(html, package);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["scripts"].get<int>(), 0);
  EXPECT_EQ(report["external"].get<int>(), 0);
  const std::string text = testing::file_bytes(html);
  EXPECT_EQ(text.find("<script"), std::string::npos);
  EXPECT_EQ(text.find("src="), std::string::npos);   // no images, fonts or frames to fetch
  EXPECT_EQ(text.find("@import"), std::string::npos);
  EXPECT_NE(text.find("@page { size: A4"), std::string::npos);
  for (const PanelType& type : package.types) {
    const std::string link = "drawings/" + type.id + ".svg";
    EXPECT_NE(std::find(report["links"].begin(), report["links"].end(), link), report["links"].end()) << link;
  }
}

TEST(ReportHtml, names_the_project_and_the_drawing_set_revision_and_issue_date_it_audits) {
  Package package = vault_package();
  package.job.project_name = "Roof over the Abbey court";
  package.job.client = "Stadt Neum\xc3\xbcnster";
  package.job.revision = "C";
  package.job.issue_date = "2027-01-15";
  package.job.drawing_prefix = "NA";
  const auto dir = testing::fresh_temp_dir("report_html_issue");
  const json report = written_report(dir / "report.html", package);
  ASSERT_FALSE(report.is_null());
  const std::string text = testing::file_bytes(dir / "report.html");
  EXPECT_NE(text.find("data-key=\"project\">Roof over the Abbey court<"), std::string::npos);
  EXPECT_NE(text.find("data-key=\"client\">Stadt Neum\xc3\xbcnster<"), std::string::npos);
  EXPECT_NE(text.find("data-key=\"revision\">C<"), std::string::npos);
  EXPECT_NE(text.find("data-key=\"issue_date\">2027-01-15<"), std::string::npos);
  EXPECT_NE(text.find("NA-001"), std::string::npos);
  const auto& links = report["links"];
  EXPECT_NE(std::find(links.begin(), links.end(), "drawings/set.pdf"), links.end());
}

// Issue 28: the report carries the glass order of the cutting plan — sheets per stock size, glass
// and stock area, yield and the area bound — as the plan computes them, and the set's sheet count.
TEST(ReportHtml, states_the_glass_order_and_the_drawing_set_s_sheet_count) {
  const Package package = vault_package();
  const CuttingPlan plan = cutting_plan(package);
  const auto dir = testing::fresh_temp_dir("report_html_glass_order");
  write_report_html((dir / "report.html").string(), package, {.cutting_plan = &plan, .drawing_set_sheets = 12});
  const json report = testing::read_report(dir / "report.html");
  ASSERT_FALSE(report.is_null());
  int sheets = 0;
  for (const int count : plan.sheets_per_stock) sheets += count;
  EXPECT_EQ(value(report, "stock_sheets"), sheets);
  EXPECT_EQ(value(report, "stock_sheets_1"), plan.sheets_per_stock.at(0));
  EXPECT_NEAR(value(report, "glass_area_m2"), plan.glass_area_mm2 * 1e-6, 1e-9);
  EXPECT_NEAR(value(report, "stock_area_m2"), plan.stock_area_mm2 * 1e-6, 1e-9);
  EXPECT_NEAR(value(report, "glass_yield_pct"), 100.0 * plan.glass_area_mm2 / plan.stock_area_mm2, 1e-8);
  EXPECT_EQ(value(report, "area_bound_sheets"), plan.area_bound_sheets);
  EXPECT_EQ(value(report, "drawing_set_sheets"), 12);
  EXPECT_NE(testing::file_bytes(dir / "report.html").find("TS-001 to TS-012"), std::string::npos);
}

TEST(ReportHtml, states_the_mirror_policy_and_the_option_that_avoids_turned_over_panels) {
  Package package = vault_package();  // half its panels are turned over
  const auto dir = testing::fresh_temp_dir("report_html_mirror");
  written_report(dir / "report.html", package);
  const std::string text = testing::file_bytes(dir / "report.html");
  EXPECT_NE(text.find("uncoated monolithic glass"), std::string::npos);
  EXPECT_NE(text.find("--no-mirror"), std::string::npos);
  package.job.allow_mirror = false;
  written_report(dir / "no_mirror.html", package);
  EXPECT_NE(testing::file_bytes(dir / "no_mirror.html").find("every panel is installed front face out"),
            std::string::npos);
}

TEST(ReportHtml, figures_carry_the_audit_summary_numbers) {
  const Package package = vault_package();
  const AuditSummary& a = package.audit;
  const auto dir = testing::fresh_temp_dir("report_html_figures");
  write_report_html((dir / "report.html").string(), package);
  const json report = testing::read_report(dir / "report.html");
  ASSERT_FALSE(report.is_null());
  expect_mm(report, "dev_max", a.dev_max);
  expect_mm(report, "dev_mean", a.dev_mean);
  expect_mm(report, "dev_rms", a.dev_rms);
  expect_mm(report, "dev_p95", a.dev_p95);
  expect_mm(report, "max_opening", a.max_opening);
  expect_mm(report, "max_overlap", a.max_overlap);
  expect_mm(report, "max_slip", a.max_slip);
  expect_mm(report, "max_step", a.max_step);
  expect_mm(report, "corner_dev_max", a.corner_dev_max);
  expect_mm(report, "corner_dev_rms", a.corner_dev_rms);
  expect_mm(report, "surface_dev_max", a.surface_dev_max);
  expect_mm(report, "tolerance_mm", a.tolerance_absolute);
  EXPECT_NEAR(value(report, "tolerance_relative_pct"), a.tolerance_relative * 100.0, 1e-12);
  EXPECT_EQ(value(report, "panels"), a.panels);
  EXPECT_EQ(value(report, "types"), a.types);
  EXPECT_EQ(value(report, "joints"), a.joints);
  EXPECT_EQ(value(report, "violations"), a.violations);
  EXPECT_EQ(report["keys"]["pass"], a.pass ? "true" : "false");
  EXPECT_EQ(report["keys"]["input_sha256"], package.job.input_sha256);

  // Histograms count every joint once; the heat map draws every joint with its deviation.
  for (const char* key : {"dev_histogram", "gap_histogram"}) {
    const json& h = report["histograms"][key];
    int total = 0;
    for (const json& count : h["bins"]) total += count.get<int>();
    EXPECT_EQ(total, a.joints) << key;
    EXPECT_EQ(h["count"].get<int>(), a.joints) << key;
  }
  EXPECT_GE(report["histograms"]["dev_histogram"]["to_mm"].get<double>(), a.dev_max * 1000.0);
  EXPECT_GE(report["histograms"]["dev_histogram"]["to_mm"].get<double>(), a.tolerance_absolute * 1000.0);
  ASSERT_EQ(report["heat_map_joints"].size(), package.joints.size());
  for (const Joint& joint : package.joints)
    EXPECT_NEAR(report["heat_map_joints"][joint.id].get<double>(), joint.dev * 1000.0, 1e-9) << joint.id;

  for (const PanelType& type : package.types) {
    const json& row = report["types"][type.id];
    EXPECT_EQ(std::stoi(row["count"].get<std::string>()), type.count);
    EXPECT_EQ(std::stoi(row["front_count"].get<std::string>()), type.front_count);
    EXPECT_EQ(std::stoi(row["back_count"].get<std::string>()), type.back_count);
    EXPECT_NEAR(std::stod(row["template_deviation"].get<std::string>()), type.template_deviation * 1000.0, 1e-9);
  }
  ASSERT_EQ(report["worst"].size(), a.worst.size());
  for (size_t i = 0; i < a.worst.size(); ++i) {
    EXPECT_EQ(report["worst"][i]["joint"], a.worst[i].joint_id);
    EXPECT_NEAR(report["worst"][i]["dev"].get<double>(), a.worst[i].dev * 1000.0, 1e-9);
  }
  ASSERT_EQ(report["convergence"].size(), package.run.history.size());
  for (size_t i = 0; i < package.run.history.size(); ++i) {
    EXPECT_EQ(report["convergence"][i]["iteration"].get<int>(), package.run.history[i].iteration);
    EXPECT_NEAR(report["convergence"][i]["max_mm"].get<double>(), package.run.history[i].max_joint_dev * 1000.0, 1e-9);
  }
}

TEST(ReportHtml, figures_equal_the_package_audit_json) {
  // Both written from one package: the report must state exactly what audit.json states.
  const Package package = vault_package({.tolerance_absolute = 0.002});
  const auto dir = testing::fresh_temp_dir("report_html_audit_json");
  write_package_tables(dir.string(), package);
  write_report_html((dir / "report.html").string(), package);
  const json audit = json::parse(testing::file_bytes(dir / "audit.json"));
  const json report = testing::read_report(dir / "report.html");
  ASSERT_FALSE(report.is_null());
  ASSERT_EQ(audit["tolerance"]["units"], "m");
  const std::map<std::string, json> mm_figures = {
      {"tolerance_mm", audit["tolerance"]["absolute"]},  {"dev_max", audit["joint_dev"]["max"]},
      {"dev_mean", audit["joint_dev"]["mean"]},          {"dev_rms", audit["joint_dev"]["rms"]},
      {"dev_p95", audit["joint_dev"]["p95"]},            {"max_opening", audit["gap"]["max_opening"]},
      {"max_overlap", audit["gap"]["max_overlap"]},      {"max_slip", audit["slip"]["max"]},
      {"max_step", audit["step"]["max"]},                {"corner_dev_max", audit["corner_dev"]["max"]},
      {"corner_dev_mean", audit["corner_dev"]["mean"]},  {"corner_dev_rms", audit["corner_dev"]["rms"]},
      {"surface_dev_max", audit["surface_dev"]["max"]},  {"surface_dev_mean", audit["surface_dev"]["mean"]}};
  for (const auto& [key, metres] : mm_figures) expect_mm(report, key, metres.get<double>());
  EXPECT_NEAR(value(report, "tolerance_relative_pct"), audit["tolerance"]["relative"].get<double>() * 100.0, 1e-12);
  EXPECT_EQ(value(report, "violations"), audit["violations"].get<int>());
  EXPECT_EQ(value(report, "panels"), audit["counts"]["panels"].get<int>());
  EXPECT_EQ(value(report, "joints"), audit["counts"]["joints"].get<int>());
  EXPECT_EQ(value(report, "types_repeated"), audit["counts"]["types_repeated"].get<int>());
  EXPECT_EQ(value(report, "unique_panels"), audit["counts"]["unique_panels"].get<int>());
  EXPECT_NEAR(value(report, "repeat_share_pct"), audit["counts"]["repeat_share"].get<double>() * 100.0, 1e-9);
  EXPECT_EQ(report["keys"]["pass"], audit["pass"].get<bool>() ? "true" : "false");
  ASSERT_EQ(report["worst"].size(), audit["worst"].size());
  for (size_t i = 0; i < audit["worst"].size(); ++i) {
    EXPECT_EQ(report["worst"][i]["joint"], audit["worst"][i]["joint_id"]);
    EXPECT_NEAR(report["worst"][i]["dev"].get<double>(), audit["worst"][i]["dev"].get<double>() * 1000.0, 1e-9);
  }
}

// Beside the type count the header says how much of it repeats: two custom panels among 18, the
// other 16 in types of 5, 9 and 2.
TEST(ReportHtml, states_how_many_types_and_panels_repeat_beside_the_type_count) {
  Panelization p = testing::flat_staircase({3, 5, 1}, {1.0, 0.5, 0.8});
  testing::make_custom_panel(p, 0);
  testing::make_custom_panel(p, 9);
  const Package package = build_package(p, {.tolerance = {.value = 0.004, .is_relative = false}});
  const auto dir = testing::fresh_temp_dir("report_html_repeat_share");
  const json report = written_report(dir / "report.html", package);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(value(report, "types"), 5);
  EXPECT_EQ(value(report, "types_repeated"), 3);
  EXPECT_EQ(value(report, "unique_panels"), 2);
  EXPECT_NEAR(value(report, "repeat_share_pct"), 100.0 * 16.0 / 18.0, 1e-9);
  const std::string text = testing::file_bytes(dir / "report.html");
  const size_t types_at = text.find("data-key=\"types\"");
  const size_t row_at = text.find("<tr><th>Repetition</th>");
  ASSERT_NE(row_at, std::string::npos);
  EXPECT_LT(types_at, row_at);  // the row right under the counts
  EXPECT_LT(row_at - types_at, 400u);
  EXPECT_NE(text.find(">3</span> types with two or more panels"), std::string::npos);
  EXPECT_NE(text.find(">2</span> unique panels"), std::string::npos);
  EXPECT_NE(text.find(">88.9 %</span> of panels repeat"), std::string::npos);
}

TEST(ReportHtml, failing_package_shows_a_fail_banner_with_the_violation_count) {
  const Package package = vault_package({.tolerance_absolute = 0.0015});
  ASSERT_FALSE(package.audit.pass);
  const auto dir = testing::fresh_temp_dir("report_html_fail");
  write_report_html((dir / "report.html").string(), package);
  const json report = testing::read_report(dir / "report.html");
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["keys"]["pass"], "false");
  const std::string banner = report["banner"];
  EXPECT_EQ(banner.rfind("FAIL", 0), 0u) << banner;
  EXPECT_NE(banner.find(std::to_string(package.audit.violations) + " of " + std::to_string(package.audit.joints)),
            std::string::npos)
      << banner;
}

// With class merging the history goes on past the iteration whose panels the package holds
// (failed attempts with fewer types): the plot marks that iteration and its labels are its figures.
TEST(ReportHtml, marks_the_kept_iteration_when_merge_attempts_follow_it) {
  Package package = vault_package({});
  const IterationRecord kept = package.run.history.back();
  for (int k = 1; k <= 3; ++k) {
    IterationRecord attempt = kept;
    attempt.iteration = kept.iteration + k;
    attempt.types = kept.types - 1;
    attempt.max_joint_dev = kept.max_joint_dev * 3.0;
    package.run.history.push_back(attempt);
  }
  package.run.result_iteration = kept.iteration;
  const auto dir = testing::fresh_temp_dir("report_html_kept");
  const json report = written_report(dir / "report.html", package);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["keys"]["kept_iteration"], std::to_string(kept.iteration));
  EXPECT_EQ(report["convergence"].size(), package.run.history.size());  // every iteration is still drawn
  const std::string html = testing::read_file(dir / "report.html");
  char label[64];
  std::snprintf(label, sizeof label, "max %.3f", kept.max_joint_dev * 1000.0);
  EXPECT_NE(html.find(label), std::string::npos) << label;
  EXPECT_NE(html.find("the panels are those of iteration " + std::to_string(kept.iteration)), std::string::npos);
  EXPECT_EQ(html.find("unmoved triangles"), std::string::npos);  // it grew from one class
  // A run that merged from the design's own classes says so.
  package.run.design_classes = kept.types + 4;
  const std::string merged = (written_report(dir / "merged.html", package), testing::read_file(dir / "merged.html"));
  EXPECT_NE(merged.find("started from the " + std::to_string(kept.types + 4) + " classes in which the design"),
            std::string::npos);
  package.run.design_classes = 0;
  // A run that grew from a k-means start below the design's count says so.
  package.run.start_classes = kept.types - 2;
  const std::string restarted = (written_report(dir / "restarted.html", package), testing::read_file(dir / "restarted.html"));
  EXPECT_NE(restarted.find("grew from " + std::to_string(kept.types - 2) + " classes of the design"), std::string::npos);
  package.run.start_classes = 0;
  // Without attempts after it, nothing is marked.
  package.run.history.resize(package.run.history.size() - 3);
  EXPECT_FALSE(written_report(dir / "plain.html", package)["keys"].contains("kept_iteration"));
}

// A package whose joints miss ε says in the convergence caption which cap ended the run; one that
// meets ε, or records no caps, says nothing of the kind.
TEST(ReportHtml, an_unmet_run_s_caption_names_the_cap_that_ended_it) {
  Package package = vault_package({});
  const auto dir = testing::fresh_temp_dir("report_html_caps");
  const auto caption_of = [&](const std::string& name) {
    written_report(dir / name, package);
    return testing::read_file(dir / name);
  };
  const int types = package.run.history.back().types;
  package.run.max_types = types;
  package.run.max_iterations = 10000;
  ASSERT_EQ(package.audit.violations, 0);
  EXPECT_EQ(caption_of("met.html").find("ε was not met"), std::string::npos);
  package.audit.violations = 3;
  package.audit.pass = false;
  EXPECT_NE(caption_of("class_cap.html").find("ε was not met: the run reached its class cap of " + std::to_string(types) + " types"),
            std::string::npos);
  package.run.max_iterations = static_cast<int>(package.run.history.size());
  EXPECT_NE(caption_of("iteration_cap.html").find("ε was not met: the run used all " +
                                                  std::to_string(package.run.history.size()) + " iterations of its cap"),
            std::string::npos);
  package.run.max_types = package.run.max_iterations = 0;  // a run folder from before the caps were recorded
  EXPECT_EQ(caption_of("unknown.html").find("ε was not met"), std::string::npos);
}

TEST(ReportHtml, two_panels_without_history_still_give_a_well_formed_report) {
  Package package = vault_package({.columns = 1, .rows = 1});
  package.run.history.clear();
  ASSERT_EQ(package.joints.size(), 1u);
  const auto dir = testing::fresh_temp_dir("report_html_tiny");
  const json report = written_report(dir / "report.html", package);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["keys"]["history"], "0");
  EXPECT_EQ(report["heat_map_joints"].size(), 1u);
  int total = 0;
  for (const json& count : report["histograms"]["dev_histogram"]["bins"]) total += count.get<int>();
  EXPECT_EQ(total, 1);
}

TEST(ReportHtml, renders_in_headless_chromium_to_a_non_blank_page) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("report_html_chromium");
  write_report_html((dir / "report.html").string(), package);
  const auto png = dir / "report.png";
  const std::string command = testing::headless_chromium(
      dir / "profile", "--screenshot=" + shell_quote(png.string()) + " --window-size=1240,1754 " +
                           shell_quote("file://" + (dir / "report.html").string()));
  const testing::CommandResult shot = testing::run_command(command);
  ASSERT_EQ(shot.exit_code, 0) << shot.err.substr(0, 2000);
  const json report = testing::read_report(dir / "report.html", png);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["png"]["width"].get<int>(), 1240);
  EXPECT_EQ(report["png"]["height"].get<int>(), 1754);
  // Text, the green banner and the tables: far more than the one colour of a blank page.
  EXPECT_GT(report["png"]["distinct_colours"].get<int>(), 16);
}

TEST(ReportHtml, rerun_gives_identical_bytes_and_a3_is_an_option) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("report_html_rerun");
  write_report_html((dir / "a.html").string(), package);
  write_report_html((dir / "b.html").string(), package);
  EXPECT_EQ(testing::file_bytes(dir / "a.html"), testing::file_bytes(dir / "b.html"));
  write_report_html((dir / "a3.html").string(), package, {.paper = "A3"});
  EXPECT_NE(testing::file_bytes(dir / "a3.html").find("@page { size: A3"), std::string::npos);
  EXPECT_THROW(write_report_html((dir / "letter.html").string(), package, {.paper = "Letter"}), InvalidInput);
  EXPECT_FALSE(std::filesystem::exists(dir / "letter.html"));
}

// A remeshed run (issue 27): the layout note is the first line under the title, and "Layouts side by
// side" gives each layout's figures as the record holds them (lengths in mm, areas in m², angles
// in degrees), row for row.
TEST(ReportHtml, a_remeshed_package_states_its_layout_first_and_sets_both_layouts_side_by_side) {
  Package package = vault_package();
  package.run.layout = testing::remeshed_layout_record(static_cast<int>(package.panels.size()));
  const LayoutRecord& record = *package.run.layout;
  const auto dir = testing::fresh_temp_dir("report_html_layouts");
  const json report = written_report(dir / "report.html", package);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["keys"]["layout_note"], record.note);
  const std::string text = testing::file_bytes(dir / "report.html");
  const size_t title = text.find("</h1>"), note = text.find(record.note);
  ASSERT_NE(note, std::string::npos);
  EXPECT_EQ(text.find("<p", title), text.find("<p class=\"layout-note\">"));  // the first paragraph under the title
  EXPECT_LT(note, text.find("<p class=\"lead\">"));
  EXPECT_LT(text.find("<h2>Checks</h2>"), text.find("<h2>Layouts side by side</h2>"));
  // The record's 8-fold mirrored symmetry is named in the section's caption; a layout by bays says so.
  EXPECT_NE(text.find("one wedge of the design's 8-fold symmetry, halved at its mirror plane, and turned round"),
            std::string::npos);
  Package by_bays = package;
  by_bays.run.layout->symmetry_order = 1;
  by_bays.run.layout->mirror_symmetric = false;
  by_bays.run.layout->bays = 6;
  ASSERT_FALSE(written_report(dir / "bays.html", by_bays).is_null());
  const std::string bays_text = testing::file_bytes(dir / "bays.html");
  EXPECT_NE(bays_text.find("laid on one of the design's 6 equal bays and moved on"), std::string::npos);
  EXPECT_EQ(bays_text.find("-fold symmetry"), std::string::npos);

  const std::pair<std::string, LayoutOutcome> columns[] = {{"architect_", *record.architect},
                                                           {"remeshed_", record.remeshed}};
  constexpr double kDigits = 1e-11;  // data-value attributes carry 12 significant digits
  for (const auto& [prefix, o] : columns) {
    SCOPED_TRACE(prefix);
    EXPECT_EQ(value(report, prefix + "types"), o.types);
    EXPECT_EQ(value(report, prefix + "types_repeated"), o.repeat.types_repeated);
    EXPECT_EQ(value(report, prefix + "unique_panels"), o.repeat.unique_panels);
    EXPECT_EQ(value(report, prefix + "panels"), o.quality.faces);
    EXPECT_EQ(value(report, prefix + "iterations"), o.iterations);
    EXPECT_NEAR(value(report, prefix + "repeat_share_pct"), 100.0 * o.repeat.repeat_share, kDigits * 100.0);
    // No wall-clock time: the same run must give the same report.
    EXPECT_FALSE(report["keys"].contains(prefix + "seconds"));
    EXPECT_EQ(report["keys"][prefix + "met_tolerance"], o.met_tolerance ? "true" : "false");
    expect_mm(report, prefix + "max_joint_dev_mm", o.max_joint_dev);
    expect_mm(report, prefix + "surface_dev_max_mm", o.surface_dev_max);
    expect_mm(report, prefix + "edge_min_mm", o.quality.edge_min);
    expect_mm(report, prefix + "edge_mean_mm", o.quality.edge_mean);
    expect_mm(report, prefix + "edge_max_mm", o.quality.edge_max);
    expect_mm(report, prefix + "layout_surface_dev_max_mm", o.quality.surface_dev_max);
    expect_mm(report, prefix + "boundary_dev_max_mm", o.quality.boundary_dev_max);
    EXPECT_NEAR(value(report, prefix + "area_min_m2"), o.quality.area_min, kDigits);  // a model in metres
    EXPECT_NEAR(value(report, prefix + "area_max_m2"), o.quality.area_max, kDigits);
    EXPECT_NEAR(value(report, prefix + "min_angle_inside_deg"), o.quality.min_angle_inside_deg, kDigits * 100.0);
    EXPECT_NEAR(value(report, prefix + "min_angle_strip_deg"), o.quality.min_angle_strip_deg, kDigits * 100.0);
    EXPECT_NEAR(value(report, prefix + "max_angle_deg"), o.quality.max_angle_deg, kDigits * 1000.0);
  }
  EXPECT_FALSE(report["keys"].contains("architect"));  // compared: no "not compared" cell
}

TEST(ReportHtml, a_remeshed_package_without_the_comparison_says_the_architect_s_layout_was_not_compared) {
  Package package = vault_package();
  package.run.layout = testing::remeshed_layout_record(static_cast<int>(package.panels.size()), false);
  const auto dir = testing::fresh_temp_dir("report_html_layouts_not_compared");
  const json report = written_report(dir / "report.html", package);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["keys"]["layout_note"], package.run.layout->note);
  EXPECT_EQ(report["keys"]["architect"], "not compared");
  EXPECT_EQ(value(report, "remeshed_types"), package.run.layout->remeshed.types);
  EXPECT_FALSE(report["keys"].contains("architect_types"));
}

TEST(ReportHtml, an_ordinary_package_has_no_layout_note_nor_side_by_side) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("report_html_no_layout");
  const json report = written_report(dir / "report.html", package);
  ASSERT_FALSE(report.is_null());
  EXPECT_FALSE(report["keys"].contains("layout_note"));
  EXPECT_FALSE(report["keys"].contains("remeshed_types"));
  const std::string text = testing::file_bytes(dir / "report.html");
  EXPECT_EQ(text.find("remeshed"), std::string::npos);
  EXPECT_EQ(text.find("layout-note"), std::string::npos);  // its style too: the bytes are those of before
  EXPECT_EQ(text.find("Layouts side by side"), std::string::npos);
}

}  // namespace
}  // namespace tessella
