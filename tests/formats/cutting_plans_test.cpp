#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "fabricate/check_cut_rule.h"
#include "formats/write_cutting_plans.h"
#include "tests/support/draw_readers.h"
#include "tests/support/draw_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::entity_points;
using testing::fresh_temp_dir;
using Tri = std::array<Eigen::Vector2d, 3>;

// Coordinates are read back from the files (16 digits in DXF): 0.01 mm is the tolerance
// and far above rounding, far below the 3 mm kerf that is being checked.
constexpr double tol_mm = 0.01;

std::array<double, 3> sorted_edges(const Tri& t) {
  std::array<double, 3> e{(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()};
  std::sort(e.begin(), e.end());
  return e;
}

double signed_area(const Tri& t) {
  const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

bool inside(const Tri& t, const Eigen::Vector2d& p) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d e = t[(k + 1) % 3] - t[k], q = p - t[k];
    if (e.x() * q.y() - e.y() * q.x() < 0) return false;
  }
  return true;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(testing::read_file(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        row.push_back(field), field.clear();
      else
        field += c;
    }
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

// The type's cut triangle computed independently: the nominal triangle in mm inset along the bisectors.
Tri expected_cut(const Package& package, const PanelType& type) {
  const double mm = metres_per_unit(package.job.units) * 1000.0;
  const Tri nominal{Eigen::Vector2d(0, 0), Eigen::Vector2d(type.shape.x1 * mm, 0),
                    Eigen::Vector2d(type.shape.x2 * mm, type.shape.y2 * mm)};
  Tri cut;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d u = (nominal[(k + 1) % 3] - nominal[k]).normalized();
    const Eigen::Vector2d v = (nominal[(k + 2) % 3] - nominal[k]).normalized();
    cut[k] = nominal[k] + (u + v).normalized() * (package.job.joint_width_mm / 2 / std::sin(std::acos(u.dot(v)) / 2));
  }
  return cut;
}

std::string fixed1(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

/// Checks every sheet file of `plan` as read back by ezdxf, xmllint and rsvg: the geometry of the
/// DXF alone must show parts congruent to their types, inside the trim, kerf apart, the stated
/// yields, and a SCORE cut sequence that obeys the glass rule. Counts each panel ID found.
void check_sheets(const Package& package, const CuttingPlan& plan, const std::filesystem::path& dir, bool r12,
                  std::map<std::string, int>& labels_seen) {
  const double kerf = package.job.kerf_mm, trim = plan.edge_margin_mm;
  std::map<std::string, const PanelType*> type_of_panel;
  for (const Panel& panel : package.panels) type_of_panel[panel.id] = &package.types[panel.type];
  for (const SheetLayout& layout : plan.sheets) {
    const double W = layout.width_mm, H = layout.height_mm;
    const auto dxf_path = dir / (layout.id + ".dxf"), svg_path = dir / (layout.id + ".svg");
    SCOPED_TRACE(dxf_path.string());
    const nlohmann::json dxf = testing::read_dxf_back(dxf_path);
    ASSERT_FALSE(dxf.is_null());
    EXPECT_EQ(dxf["version"], r12 ? "AC1009" : "AC1015");
    for (const char* list : {"recover_errors", "audit_errors", "recover_fixes", "audit_fixes"})
      EXPECT_TRUE(dxf[list].empty()) << list << ": " << dxf[list].dump();
    EXPECT_EQ(dxf["insunits"], 4);
    for (const auto& problem : testing::dxf_hygiene_problems(dxf)) ADD_FAILURE() << problem;

    SheetLayout read;  // the sheet as the DXF shows it
    read.id = layout.id, read.width_mm = W, read.height_mm = H;
    std::vector<std::pair<std::string, Eigen::Vector2d>> labels;
    std::string label_text;
    bool sheet_outline = false, trim_line = trim <= 0;
    for (const auto& e : dxf["entities"]) {
      const auto points = entity_points(e);
      if (e["layer"] == "LABEL" && e["type"] == "TEXT") {
        label_text += e["text"].get<std::string>() + "\n";
        if (std::regex_match(e["text"].get<std::string>(), std::regex("T[0-9]+-[0-9]+")))
          labels.emplace_back(e["text"], points[0]);
      }
      if (e["layer"] == "CUT") {
        ASSERT_TRUE(e["closed"].get<bool>());
        ASSERT_EQ(points.size(), 3u);
        PlacedPart part;
        part.corners_mm = {points[0], points[1], points[2]};
        read.parts.push_back(part);
      } else if (e["layer"] == "SCORE" && e["type"] == "LINE") {
        read.cuts.push_back({points[0], points[1]});
      } else if (e["layer"] == "OUTLINE" && points.size() == 4 && e["closed"].get<bool>()) {
        sheet_outline = (points[0] - Eigen::Vector2d(0, 0)).norm() < tol_mm &&
                        (points[2] - Eigen::Vector2d(W, H)).norm() < tol_mm;
      } else if (e["layer"] == "DIM" && points.size() == 4 && trim > 0) {
        trim_line = trim_line || ((points[0] - Eigen::Vector2d(trim, trim)).norm() < tol_mm &&
                                  (points[2] - Eigen::Vector2d(W - trim, H - trim)).norm() < tol_mm);
      }
    }
    EXPECT_TRUE(sheet_outline) << "sheet outline (0,0)–(W,H) on OUTLINE";
    EXPECT_TRUE(trim_line) << "trim line on DIM";
    ASSERT_EQ(read.parts.size(), layout.parts.size());
    EXPECT_EQ(labels.size(), read.parts.size());
    EXPECT_EQ(read.cuts.size(), layout.cuts.size());
    double area = 0.0;
    for (auto& part : read.parts) {
      // The label inside the part names the panel; the part is congruent to its type's cut
      // triangle and not mirrored.
      int holders = 0;
      for (const auto& [id, at] : labels)
        if (inside(part.corners_mm, at)) ++holders, part.panel_id = id;
      ASSERT_EQ(holders, 1);
      ++labels_seen[part.panel_id];
      const Tri cut = expected_cut(package, *type_of_panel.at(part.panel_id));
      const auto e = sorted_edges(part.corners_mm), expected = sorted_edges(cut);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], expected[k], tol_mm) << part.panel_id;
      EXPECT_NEAR(signed_area(part.corners_mm), signed_area(cut), 1.0) << part.panel_id;
      area += signed_area(part.corners_mm);
      for (const auto& p : part.corners_mm) {
        EXPECT_GE(std::min(p.x(), p.y()), trim - tol_mm);
        EXPECT_LE(p.x(), W - trim + tol_mm);
        EXPECT_LE(p.y(), H - trim + tol_mm);
      }
    }
    for (size_t i = 0; i < read.parts.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        EXPECT_GE(testing::draw_triangle_distance(read.parts[i].corners_mm, read.parts[j].corners_mm), kerf - tol_mm)
            << read.parts[i].panel_id << " and " << read.parts[j].panel_id;
    // The glass rule holds on the cuts as the DXF draws them, in the order it lists them.
    const auto problems = check_cut_rule(read, tol_mm);
    EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << (problems.empty() ? "" : problems[0]);
    // The yields the sheet states, recomputed from its geometry.
    const double sheet_yield = 100.0 * area / (W * H);
    EXPECT_NEAR(sheet_yield, layout.yield_pct, 0.01);
    EXPECT_NE(label_text.find("sheet yield " + fixed1(sheet_yield) + " %"), std::string::npos) << label_text;
    EXPECT_NE(label_text.find("plan yield " + fixed1(plan.yield_pct) + " %"), std::string::npos) << label_text;

    EXPECT_EQ(testing::svg_dtd_errors(svg_path), "") << svg_path;
    const nlohmann::json svg = testing::read_svg_back(svg_path);
    ASSERT_FALSE(svg.is_null());
    EXPECT_EQ(svg["cut_polygons"].size(), read.parts.size());
    const auto px = testing::rendered_size_px_at_25_4_dpi(svg_path);
    EXPECT_NEAR(px[0], svg["width_mm"].get<double>(), 1.0);
    EXPECT_NEAR(px[1], svg["height_mm"].get<double>(), 1.0);
  }
}

TEST(WriteCuttingPlans, sheets_read_back_with_every_panel_once_kerf_apart_cuttable_and_at_their_yield) {
  const Package package = testing::draw_sample_package();
  const CuttingPlan plan = cutting_plan(package);
  const auto dir = fresh_temp_dir("WriteCuttingPlans.r2000");
  const auto written = write_cutting_plans(package, plan, dir / "cutting");
  EXPECT_EQ(written.size(), 2u * plan.sheets.size() + 1);
  std::map<std::string, int> seen;
  check_sheets(package, plan, dir / "cutting", false, seen);
  for (const Panel& panel : package.panels) EXPECT_EQ(seen.count(panel.id) ? seen.at(panel.id) : 0, 1) << panel.id;
  EXPECT_EQ(seen.size(), package.panels.size());
  // The plan's yield, recomputed from every sheet's geometry, is the stated one.
  double glass = 0, stock = 0;
  for (const SheetLayout& sheet : plan.sheets) glass += sheet.used_area_mm2, stock += sheet.width_mm * sheet.height_mm;
  EXPECT_NEAR(100.0 * glass / stock, plan.yield_pct, 1e-9);
}

TEST(WriteCuttingPlans, r12_sheets_of_two_stock_sizes_need_no_fixes) {
  Package package = testing::draw_package({{testing::draw_obtuse(), 30, 9}, {testing::draw_right(), 12, 3}});
  package.job.stock_sizes = {{3210.0, 6000.0}, {3210.0, 2250.0}};
  const CuttingPlan plan = cutting_plan(package, {.edge_margin_mm = 25.0});
  ASSERT_GE(plan.sheets.size(), 2u);
  const auto dir = fresh_temp_dir("WriteCuttingPlans.r12");
  CuttingPlanFilesOptions options;
  options.dxf_version = DxfVersion::r12;
  write_cutting_plans(package, plan, dir, options);
  std::map<std::string, int> seen;
  check_sheets(package, plan, dir, true, seen);
  EXPECT_EQ(seen.size(), package.panels.size());
}

TEST(WriteCuttingPlans, plan_csv_has_one_row_per_sheet_and_type) {
  const Package package = testing::draw_sample_package();
  const CuttingPlan plan = cutting_plan(package);
  const auto dir = fresh_temp_dir("WriteCuttingPlans.csv");
  write_cutting_plans(package, plan, dir);
  const auto rows = read_csv(dir / "plan.csv");
  ASSERT_FALSE(rows.empty());
  const std::vector<std::string> header{
      "sheet",       "stock_width_mm", "stock_height_mm",   "trim_mm",      "kerf_mm",
      "joint_mm",    "type_id",        "parts",             "front_parts",  "back_parts",
      "part_cut_area_mm2", "cut_area_mm2", "sheet_yield_pct", "plan_yield_pct", "panel_ids"};
  EXPECT_EQ(rows[0], header);
  std::map<std::string, int> parts_of_type, ids_seen;
  std::map<std::string, double> sheet_area_sum;
  std::set<std::pair<std::string, std::string>> keys;
  for (size_t row = 1; row < rows.size(); ++row) {
    const auto& r = rows[row];
    ASSERT_EQ(r.size(), header.size());
    EXPECT_TRUE(keys.insert({r[0], r[6]}).second) << "repeated key " << r[0] << ", " << r[6];
    EXPECT_TRUE(std::filesystem::exists(dir / (r[0] + ".dxf")) && std::filesystem::exists(dir / (r[0] + ".svg")));
    const int parts = std::stoi(r[7]);
    EXPECT_EQ(parts, std::stoi(r[8]) + std::stoi(r[9]));
    EXPECT_NEAR(std::stod(r[11]), parts * std::stod(r[10]), 0.1 * parts);
    parts_of_type[r[6]] += parts;
    sheet_area_sum[r[0]] += std::stod(r[11]);
    // This sheet's yield = its rows' cut area / its stock area, to the 2 decimals printed.
    EXPECT_NEAR(std::stod(r[13]), plan.yield_pct, 0.006);
    std::istringstream ids(r[14]);
    std::string id;
    int count = 0;
    while (ids >> id) ++ids_seen[id], ++count;
    EXPECT_EQ(count, parts);
  }
  for (size_t row = 1; row < rows.size(); ++row) {
    const auto& r = rows[row];
    EXPECT_NEAR(std::stod(r[12]), 100.0 * sheet_area_sum[r[0]] / (std::stod(r[1]) * std::stod(r[2])), 0.006);
  }
  EXPECT_EQ(sheet_area_sum.size(), plan.sheets.size());
  for (const auto& type : package.types) EXPECT_EQ(parts_of_type[type.id], type.count) << type.id;
  for (const Panel& panel : package.panels) EXPECT_EQ(ids_seen[panel.id], 1) << panel.id;
}

TEST(WriteCuttingPlans, same_package_gives_byte_identical_files) {
  const Package package = testing::draw_sample_package();
  const auto a = fresh_temp_dir("WriteCuttingPlans.same_a"), b = fresh_temp_dir("WriteCuttingPlans.same_b");
  const auto files = write_cutting_plans(package, cutting_plan(package), a);
  write_cutting_plans(package, cutting_plan(package), b);
  for (const auto& f : files) EXPECT_EQ(testing::read_file(f), testing::read_file(b / f.filename())) << f.filename();
}

}  // namespace
}  // namespace tessella
