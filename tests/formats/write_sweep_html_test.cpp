#include "formats/write_sweep_html.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "tests/support/export_readers.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using nlohmann::json;
using testing::file_bytes;
using testing::shell_quote;

SweepReportRow met_row(const std::string& name, std::vector<std::string> values, int types, double eps_mm,
                       double surface_dev_mm, bool pareto) {
  SweepReportRow row;
  row.name = name;
  row.values = std::move(values);
  row.status = "met";
  row.has_figures = true;
  row.panels = 240;
  row.types = types;
  row.unique_panels = types / 3;
  row.tolerance_mm = eps_mm;
  row.max_joint_dev_mm = 0.9 * eps_mm;
  row.surface_tolerance_mm = 20.0;
  row.surface_dev_max_mm = surface_dev_mm;
  row.seconds = 1.5 + 0.1 * types;
  row.pareto = pareto;
  return row;
}

SweepReportRow failed_row(const std::string& name, std::vector<std::string> values, const std::string& message) {
  SweepReportRow row;
  row.name = name;
  row.values = std::move(values);
  row.status = "failed";
  row.message = message;
  return row;
}

// Three ε against two surface tolerances: three variants on the front, one not met, one failed,
// glass figures on all but one finished variant. ε of variant-01 needs more than the table's
// three decimals, so only the data attribute can give it back.
SweepReport sample_sweep() {
  SweepReport report;
  report.input = "roofs/atrium.obj";
  report.input_sha256 = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";
  report.tool_version = "0.1.0";
  report.axes = {"--tolerance", "--surface-tolerance"};
  report.rows = {met_row("variant-01", {"2mm", "20mm"}, 40, 2.0000004, 18.2, true),
                 met_row("variant-02", {"2mm", "none"}, 34, 2.0, 61.0, true),
                 met_row("variant-03", {"3mm", "20mm"}, 30, 3.0, 19.5, false),
                 met_row("variant-04", {"3mm", "none"}, 22, 3.0, 64.0, true),
                 failed_row("variant-05", {"5mm", "20mm"}, "the solver diverged"),
                 met_row("variant-06", {"5mm", "none"}, 22, 5.0, 70.0, false)};
  report.rows[1].surface_tolerance_mm = report.rows[3].surface_tolerance_mm = report.rows[5].surface_tolerance_mm = 0.0;
  report.rows[2].status = "not met";
  report.rows[2].message = "max joint dev 3.4 mm over ε 3 mm";
  for (SweepReportRow& row : report.rows)
    if (row.has_figures && row.name != "variant-06") row.glass_m2 = 81.25, row.stock_sheets = 7, row.yield_pct = 72.4;
  report.fabricate_example = "tessella fabricate sweep/variant-01 -o pkg";
  return report;
}

std::filesystem::path written(const std::filesystem::path& dir, const SweepReport& report) {
  const std::filesystem::path html = dir / "sweep.html";
  write_sweep_html(html, report);
  return html;
}

testing::CommandResult xmllint(const std::filesystem::path& html) {
  return testing::run_command("xmllint --noout --nonet " + shell_quote(html.string()));
}

// The DOM Chromium builds from the page: rows and plotted points as a browser sees them.
json chromium_dom(const std::filesystem::path& dir, const std::filesystem::path& html) {
  const testing::CommandResult dump =
      testing::run_command(testing::headless_chromium(
          dir / "profile", "--dump-dom " + shell_quote("file://" + html.string())));
  EXPECT_EQ(dump.exit_code, 0) << dump.err.substr(0, 2000);
  const std::filesystem::path dom = dir / "dom.html";
  std::ofstream(dom, std::ios::binary) << dump.out;
  return testing::read_sweep_dom(dom);
}

#define SKIP_WITHOUT_CHROMIUM() \
  if (!testing::chromium_installed()) GTEST_SKIP() << "chromium is not installed"

int pareto_circles(const json& plot) {
  int count = 0;
  for (const json& circle : plot["circles"])
    for (const json& c : circle["classes"]) count += c == "pareto";
  return count;
}

TEST(SweepHtml, is_well_formed_xhtml_with_no_script_and_nothing_to_fetch) {
  const auto dir = testing::fresh_temp_dir("sweep_html_wellformed");
  const auto html = written(dir, sample_sweep());
  const testing::CommandResult lint = xmllint(html);
  EXPECT_EQ(lint.exit_code, 0) << lint.err;
  const std::string text = file_bytes(html);
  EXPECT_EQ(text.find("<script"), std::string::npos);
  EXPECT_EQ(text.find("src="), std::string::npos);
  EXPECT_EQ(text.find("@import"), std::string::npos);
  EXPECT_NE(text.find("@page { size: A4 landscape"), std::string::npos);
  EXPECT_NE(text.find("<title>Design sweep — roofs/atrium.obj</title>"), std::string::npos);
  EXPECT_NE(text.find(">0123456789ab</span>"), std::string::npos);  // the digest's first 12 hex digits
  EXPECT_NE(text.find("<code data-key=\"fabricate_example\">tessella fabricate sweep/variant-01 -o pkg</code>"),
            std::string::npos);
}

TEST(SweepHtml, chromium_sees_every_row_with_its_front_flag_and_plots_only_finished_variants) {
  SKIP_WITHOUT_CHROMIUM();
  const SweepReport report = sample_sweep();
  const auto dir = testing::fresh_temp_dir("sweep_html_dom");
  const json dom = chromium_dom(dir, written(dir, report));
  ASSERT_FALSE(dom.is_null());
  EXPECT_EQ(dom["scripts"].get<int>(), 0);
  ASSERT_EQ(dom["rows"].size(), report.rows.size());
  int front_with_figures = 0;
  for (std::size_t i = 0; i < report.rows.size(); ++i) {
    const SweepReportRow& row = report.rows[i];
    const json& seen = dom["rows"][i];
    EXPECT_EQ(seen["variant"], row.name);
    EXPECT_EQ(seen["pareto"], row.pareto ? "true" : "false") << row.name;
    EXPECT_EQ(seen["status"], row.status) << row.name;
    const json& classes = seen["classes"];
    const bool pareto_class = std::find(classes.begin(), classes.end(), "pareto") != classes.end();
    EXPECT_EQ(pareto_class, row.pareto) << row.name;
    front_with_figures += row.pareto && row.has_figures;
    if (row.has_figures) {  // to 1e-9 relative, finer than the table's rounded cells
      EXPECT_NEAR(std::stod(seen["attributes"]["data-tolerance-mm"].get<std::string>()), row.tolerance_mm,
                  1e-9 * row.tolerance_mm) << row.name;
    }
  }
  ASSERT_EQ(dom["plots"].size(), 4u);
  EXPECT_EQ(pareto_circles(dom["plots"]["types_vs_tolerance"]), front_with_figures);
  for (const auto& [key, plot] : dom["plots"].items()) {
    EXPECT_EQ(plot["circles"].size(), 5u) << key;  // the six variants but the failed one
    for (const json& circle : plot["circles"]) EXPECT_NE(circle["variant"], "variant-05") << key;
  }
  EXPECT_EQ(dom["plots"]["types_vs_tolerance"]["paths"], json::array({"front-line"}));
}

TEST(SweepHtml, renders_in_headless_chromium_to_a_page_with_content) {
  SKIP_WITHOUT_CHROMIUM();
  const auto dir = testing::fresh_temp_dir("sweep_html_png");
  const auto html = written(dir, sample_sweep());
  const auto png = dir / "sweep.png";
  const testing::CommandResult shot = testing::run_command(testing::headless_chromium(
      dir / "profile", "--screenshot=" + shell_quote(png.string()) + " --window-size=1400,2000 " +
                           shell_quote("file://" + html.string())));
  ASSERT_EQ(shot.exit_code, 0) << shot.err.substr(0, 2000);
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 0u);
  const json read = testing::read_report(html, png);
  ASSERT_FALSE(read.is_null());
  EXPECT_EQ(read["png"]["width"].get<int>(), 1400);
  // Text, the front's tint and the plots: far more than the one colour of a blank page.
  EXPECT_GT(read["png"]["distinct_colours"].get<int>(), 16);
}

TEST(SweepHtml, the_same_report_gives_the_same_bytes) {
  const auto dir = testing::fresh_temp_dir("sweep_html_determinism");
  const SweepReport report = sample_sweep();
  write_sweep_html(dir / "a.html", report);
  write_sweep_html(dir / "b.html", report);
  const std::string a = file_bytes(dir / "a.html");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, file_bytes(dir / "b.html"));
}

TEST(SweepHtml, markup_in_messages_and_names_is_escaped_and_reads_back) {
  SweepReport report = sample_sweep();
  const std::string message = "mesh <face 12> & \"edge\" 'a'";
  report.rows[4].message = message;
  report.rows[2].message = "not met: " + message;
  report.input = "R&D <roof>.obj";
  const auto dir = testing::fresh_temp_dir("sweep_html_escaping");
  const auto html = written(dir, report);
  const testing::CommandResult lint = xmllint(html);
  ASSERT_EQ(lint.exit_code, 0) << lint.err;
  const std::string text = file_bytes(html);
  EXPECT_EQ(text.find("<face 12>"), std::string::npos);
  EXPECT_NE(text.find("mesh &lt;face 12&gt; &amp; &quot;edge&quot; &#39;a&#39;"), std::string::npos);
  EXPECT_NE(text.find("Design sweep — R&amp;D &lt;roof&gt;.obj"), std::string::npos);
  const testing::CommandResult read = testing::run_command(
      "xmllint --nonet --xpath 'string(//*[local-name()=\"td\"][@class=\"message\"])' " + shell_quote(html.string()));
  EXPECT_EQ(read.out.substr(0, message.size()), message);
}

// A page that could hold a division by zero: one point, equal points, an axis of zeros.
void expect_finite_coordinates(const std::string& text) {
  for (const char* bad : {"NaN", "nan", "inf", "n/a"}) EXPECT_EQ(text.find(bad), std::string::npos) << bad;
}

TEST(SweepHtml, one_variant_and_equal_variants_give_finite_plots) {
  const auto dir = testing::fresh_temp_dir("sweep_html_single");
  SweepReport one = sample_sweep();
  one.rows = {met_row("variant-01", {"2mm", "20mm"}, 1, 2.0, 0.0, true)};
  one.rows[0].seconds = 0.0;  // with types 1 and surface dev 0: nothing has a range
  const auto html = written(dir, one);
  EXPECT_EQ(xmllint(html).exit_code, 0);
  std::string text = file_bytes(html);
  expect_finite_coordinates(text);
  EXPECT_EQ(text.find("class=\"front-line\""), std::string::npos);  // no line through one point

  SweepReport equal = sample_sweep();
  equal.rows = {met_row("variant-01", {"2mm", "20mm"}, 0, 0.0, 0.0, true),
                met_row("variant-02", {"2mm", "none"}, 0, 0.0, 0.0, true)};
  write_sweep_html(dir / "equal.html", equal);
  EXPECT_EQ(xmllint(dir / "equal.html").exit_code, 0);
  expect_finite_coordinates(file_bytes(dir / "equal.html"));
}

TEST(SweepHtml, all_variants_failed_gives_a_well_formed_page_without_points_or_links) {
  SKIP_WITHOUT_CHROMIUM();
  SweepReport report = sample_sweep();
  report.rows = {failed_row("variant-01", {"2mm", "20mm"}, "out of memory"),
                 failed_row("variant-02", {"2mm", "none"}, "interrupted")};
  report.fabricate_example.clear();
  const auto dir = testing::fresh_temp_dir("sweep_html_all_failed");
  const auto html = written(dir, report);
  EXPECT_EQ(xmllint(html).exit_code, 0);
  const std::string text = file_bytes(html);
  expect_finite_coordinates(text);
  EXPECT_EQ(text.find("rationalization.json\""), std::string::npos);  // no run folder to link
  EXPECT_EQ(text.find("<pre>"), std::string::npos);                   // no command to offer
  EXPECT_NE(text.find("0</span> met · <span data-key=\"not_met\">0</span> not met · <span data-key=\"failed\">2"),
            std::string::npos);
  const json dom = chromium_dom(dir, html);
  ASSERT_FALSE(dom.is_null());
  EXPECT_EQ(dom["rows"].size(), 2u);
  ASSERT_EQ(dom["plots"].size(), 4u);
  for (const auto& [key, plot] : dom["plots"].items()) {
    EXPECT_TRUE(plot["circles"].empty()) << key;
    EXPECT_NE(std::find(plot["texts"].begin(), plot["texts"].end(), "no variant finished"), plot["texts"].end()) << key;
  }
}

TEST(SweepHtml, glass_columns_appear_only_when_some_variant_has_glass_figures) {
  const auto dir = testing::fresh_temp_dir("sweep_html_glass");
  const SweepReport with_glass = sample_sweep();
  write_sweep_html(dir / "glass.html", with_glass);
  const std::string glass = file_bytes(dir / "glass.html");
  EXPECT_NE(glass.find("<th class=\"num\">Glass [m²]</th>"), std::string::npos);
  EXPECT_NE(glass.find("<td class=\"num\">81.25</td><td class=\"num\">7</td><td class=\"num\">72.4</td>"),
            std::string::npos);
  EXPECT_NE(glass.find("<td class=\"num\">—</td><td class=\"num\">—</td><td class=\"num\">—</td>"),
            std::string::npos);  // variant-06 was not nested
  EXPECT_NE(glass.find("colspan=\"11\""), std::string::npos);  // the failed row: 7 figures, 3 of glass, the time

  SweepReport without = with_glass;
  for (SweepReportRow& row : without.rows) row.glass_m2.reset(), row.stock_sheets.reset(), row.yield_pct.reset();
  write_sweep_html(dir / "plain.html", without);
  const std::string plain = file_bytes(dir / "plain.html");
  EXPECT_EQ(xmllint(dir / "plain.html").exit_code, 0);
  for (const char* header : {"Glass [m²]", "Stock sheets", "Yield [%]"})
    EXPECT_EQ(plain.find(header), std::string::npos) << header;
  EXPECT_EQ(plain.find("—</td>"), std::string::npos);
  EXPECT_NE(plain.find("colspan=\"8\""), std::string::npos);
}

}  // namespace
}  // namespace tessella
