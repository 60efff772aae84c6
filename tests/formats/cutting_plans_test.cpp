#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "formats/write_cutting_plans.h"
#include "tests/support/draw_readers.h"
#include "tests/support/draw_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::entity_points;
using testing::fresh_temp_dir;
using Tri = std::array<Eigen::Vector2d, 3>;

// Coordinates are read back from the files (16 digits in DXF): 0.01 mm is the issue's tolerance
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

/// Checks every sheet file of `plan` as read back by ezdxf and xmllint/rsvg, and counts how often
/// each panel ID was found as a part label in the DXFs.
void check_sheets(const Package& package, const CuttingPlan& plan, const std::filesystem::path& dir,
                  bool r12, std::map<std::string, int>& labels_seen) {
  const double W = package.job.sheet_width_mm, H = package.job.sheet_height_mm,
               kerf = package.job.kerf_mm;
  for (const TypeCuttingPlan& tp : plan.types) {
    // Expected part shape, independently: the nominal triangle in mm inset along the bisectors.
    const PanelType& type = package.types[tp.type];
    const double mm = metres_per_unit(package.job.units) * 1000.0;
    const Tri nominal{Eigen::Vector2d(0, 0), Eigen::Vector2d(type.shape.x1 * mm, 0),
                      Eigen::Vector2d(type.shape.x2 * mm, type.shape.y2 * mm)};
    Tri cut;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d u = (nominal[(k + 1) % 3] - nominal[k]).normalized();
      const Eigen::Vector2d v = (nominal[(k + 2) % 3] - nominal[k]).normalized();
      cut[k] = nominal[k] + (u + v).normalized() * (package.job.joint_width_mm / 2 /
                                                    std::sin(std::acos(u.dot(v)) / 2));
    }
    for (int s = 1; s <= tp.sheet_count; ++s) {
      char stem[64];
      std::snprintf(stem, sizeof stem, "%s-sheet%02d", tp.type_id.c_str(), s);
      const auto dxf_path = dir / (std::string(stem) + ".dxf"),
                 svg_path = dir / (std::string(stem) + ".svg");
      SCOPED_TRACE(dxf_path.string());
      const nlohmann::json dxf = testing::read_dxf_back(dxf_path);
      ASSERT_FALSE(dxf.is_null());
      EXPECT_EQ(dxf["version"], r12 ? "AC1009" : "AC1015");
      // No error and no fix in either version (R2000: the OBJECTS owners are written in).
      for (const char* list : {"recover_errors", "audit_errors", "recover_fixes", "audit_fixes"})
        EXPECT_TRUE(dxf[list].empty()) << list << ": " << dxf[list].dump();
      EXPECT_EQ(dxf["insunits"], 4);
      for (const auto& problem : testing::dxf_hygiene_problems(dxf)) ADD_FAILURE() << problem;

      std::vector<Tri> parts;
      std::vector<std::pair<std::string, Eigen::Vector2d>> labels;
      std::vector<Eigen::Vector2d> etched;
      std::string label_text;
      bool sheet_outline = false;
      for (const auto& e : dxf["entities"]) {
        const auto points = entity_points(e);
        if (e["layer"] == "ETCH") {
          EXPECT_NE(e["type"], "TEXT") << "etching is strokes: machines ignore TEXT";
          etched.insert(etched.end(), points.begin(), points.end());
        }
        if (e["layer"] == "LABEL" && e["type"] == "TEXT") label_text += e["text"].get<std::string>() + "\n";
        if (e["layer"] == "CUT") {
          ASSERT_NE(e["type"], "TEXT");
          ASSERT_TRUE(e["closed"].get<bool>());
          ASSERT_EQ(points.size(), 3u);
          parts.push_back({points[0], points[1], points[2]});
        } else if (e["layer"] == "LABEL" && e["type"] == "TEXT") {
          const std::string text = e["text"];
          if (std::regex_match(text, std::regex("T[0-9]+-[0-9]+")))
            labels.emplace_back(text, points[0]);
        } else if (e["layer"] == "OUTLINE" && points.size() == 4 && e["closed"].get<bool>()) {
          sheet_outline = (points[0] - Eigen::Vector2d(0, 0)).norm() < tol_mm &&
                          (points[1] - Eigen::Vector2d(W, 0)).norm() < tol_mm &&
                          (points[2] - Eigen::Vector2d(W, H)).norm() < tol_mm &&
                          (points[3] - Eigen::Vector2d(0, H)).norm() < tol_mm;
        }
      }
      EXPECT_TRUE(sheet_outline) << "sheet outline (0,0)–(W,H) on OUTLINE";
      EXPECT_EQ(parts.size(), tp.sheets[s - 1].parts.size());
      EXPECT_EQ(labels.size(), parts.size());
      for (size_t i = 0; i < parts.size(); ++i) {
        // Congruent to the cut triangle and not mirrored (counter-clockwise like the drawing
        // frame).
        const auto e = sorted_edges(parts[i]), expected = sorted_edges(cut);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], expected[k], tol_mm);
        EXPECT_NEAR(signed_area(parts[i]), signed_area(cut), 1.0);
        for (const auto& p : parts[i]) {
          EXPECT_GE(p.x(), -tol_mm);
          EXPECT_GE(p.y(), -tol_mm);
          EXPECT_LE(p.x(), W + tol_mm);
          EXPECT_LE(p.y(), H + tol_mm);
        }
        for (size_t j = 0; j < i; ++j)
          EXPECT_GE(testing::draw_triangle_distance(parts[i], parts[j]), kerf - tol_mm)
              << "parts " << i << ", " << j;
      }
      // Every part carries its etched ID, inside it; the face note matches the parts' hands.
      for (const auto& part : parts) {
        int inside_part = 0;
        for (const auto& p : etched) inside_part += inside(part, p) ? 1 : 0;
        EXPECT_GT(inside_part, 0) << "a part without etching";
      }
      for (const auto& p : etched) {
        int holders = 0;
        for (const auto& part : parts) holders += inside(part, p) ? 1 : 0;
        EXPECT_EQ(holders, 1) << "etch point outside every part " << p.transpose();
      }
      int backs = 0;
      for (const PlacedPart& part : tp.sheets[s - 1].parts) backs += part.is_back ? 1 : 0;
      EXPECT_EQ(label_text.find("installed turned over") != std::string::npos, backs > 0) << label_text;
      // Each label sits inside exactly one part.
      for (const auto& [id, at] : labels) {
        ++labels_seen[id];
        int holders = 0;
        for (const auto& part : parts) holders += inside(part, at) ? 1 : 0;
        EXPECT_EQ(holders, 1) << id;
      }

      EXPECT_EQ(testing::svg_dtd_errors(svg_path), "") << svg_path;
      {  // cut lines about a pixel wide when the whole sheet fits a 1,500-pixel screen
        const std::string svg_text = testing::read_file(svg_path);
        std::smatch m;
        ASSERT_TRUE(std::regex_search(svg_text, m, std::regex(R"re(<g id="CUT"[^>]*stroke-width="([0-9.]+)")re")));
        EXPECT_GE(std::stod(m[1]), std::max(W, H) / 1500.0 - 1e-3);
      }
      const nlohmann::json svg = testing::read_svg_back(svg_path);
      ASSERT_FALSE(svg.is_null());
      EXPECT_EQ(svg["cut_polygons"].size(), parts.size());
      const auto px = testing::rendered_size_px_at_25_4_dpi(svg_path);
      EXPECT_NEAR(px[0], svg["width_mm"].get<double>(), 1.0);
      EXPECT_NEAR(px[1], svg["height_mm"].get<double>(), 1.0);
    }
  }
}

TEST(WriteCuttingPlans, sheets_read_back_with_every_panel_once_and_parts_kerf_apart) {
  const Package package = testing::draw_sample_package();
  const CuttingPlan plan = cutting_plan(package);
  const auto dir = fresh_temp_dir("WriteCuttingPlans.r2000");
  const auto written = write_cutting_plans(package, plan, dir / "cutting");
  int sheets = 0;
  for (const auto& tp : plan.types) sheets += tp.sheet_count;
  EXPECT_EQ(written.size(), 2u * sheets + 1);
  std::map<std::string, int> seen;
  check_sheets(package, plan, dir / "cutting", false, seen);
  for (const Panel& panel : package.panels)
    EXPECT_EQ(seen.count(panel.id) ? seen.at(panel.id) : 0, 1) << panel.id;
  EXPECT_EQ(seen.size(), package.panels.size());
}

TEST(WriteCuttingPlans, an_edge_trim_keeps_every_part_inside_the_trim_line) {
  const Package package = testing::draw_sample_package();
  const double trim = 25.0;
  const CuttingPlan plan = cutting_plan(package, {.edge_margin_mm = trim});
  const auto dir = fresh_temp_dir("WriteCuttingPlans.trim");
  write_cutting_plans(package, plan, dir);
  const double W = package.job.sheet_width_mm, H = package.job.sheet_height_mm;
  for (const TypeCuttingPlan& tp : plan.types) {
    EXPECT_EQ(tp.edge_margin_mm, trim);
    const nlohmann::json dxf = testing::read_dxf_back(dir / (tp.type_id + "-sheet01.dxf"));
    bool trim_line = false;
    for (const auto& e : dxf["entities"]) {
      const auto points = entity_points(e);
      if (e["layer"] == "DIM" && points.size() == 4)
        trim_line = trim_line || ((points[0] - Eigen::Vector2d(trim, trim)).norm() < tol_mm &&
                                  (points[2] - Eigen::Vector2d(W - trim, H - trim)).norm() < tol_mm);
      if (e["layer"] != "CUT") continue;
      for (const auto& p : points) {
        EXPECT_GE(p.x(), trim - tol_mm);
        EXPECT_GE(p.y(), trim - tol_mm);
        EXPECT_LE(p.x(), W - trim + tol_mm);
        EXPECT_LE(p.y(), H - trim + tol_mm);
      }
    }
    EXPECT_TRUE(trim_line) << tp.type_id;
  }
}

TEST(WriteCuttingPlans, r12_sheets_need_no_fixes) {
  // One full sheet and a part-filled one, with both hands.
  const int capacity = cutting_plan(testing::draw_package({{testing::draw_obtuse(), 1, 0}}))
                           .types[0]
                           .parts_per_sheet;
  Package package = testing::draw_package({{testing::draw_obtuse(), capacity, 9}});
  const CuttingPlan plan = cutting_plan(package);
  ASSERT_EQ(plan.types[0].sheet_count, 2);
  const auto dir = fresh_temp_dir("WriteCuttingPlans.r12");
  CuttingPlanFilesOptions options;
  options.dxf_version = DxfVersion::r12;
  write_cutting_plans(package, plan, dir, options);
  std::map<std::string, int> seen;
  check_sheets(package, plan, dir, true, seen);
  EXPECT_EQ(seen.size(), static_cast<size_t>(capacity + 9));
}

TEST(WriteCuttingPlans, plan_csv_has_one_row_per_type_and_sheet) {
  const Package package = testing::draw_sample_package();
  const CuttingPlan plan = cutting_plan(package);
  const auto dir = fresh_temp_dir("WriteCuttingPlans.csv");
  write_cutting_plans(package, plan, dir);
  const auto rows = read_csv(dir / "plan.csv");
  ASSERT_FALSE(rows.empty());
  const std::vector<std::string> header{
      "type_id",         "sheet",           "sheets_of_type",    "file_stem", "sheet_width_mm",
      "sheet_height_mm", "kerf_mm",         "joint_mm",          "parts",     "front_parts",
      "back_parts",      "parts_per_sheet", "part_cut_area_mm2", "yield_pct", "type_yield_pct",
      "layout",          "panel_ids"};
  EXPECT_EQ(rows[0], header);
  std::map<std::string, int> parts_of_type, ids_seen;
  size_t row = 1;
  for (const auto& tp : plan.types)
    for (const auto& sheet : tp.sheets) {
      ASSERT_LT(row, rows.size());
      const auto& r = rows[row++];
      ASSERT_EQ(r.size(), header.size());
      EXPECT_EQ(r[0], tp.type_id);
      EXPECT_EQ(std::stoi(r[1]), sheet.number);
      EXPECT_EQ(std::stoi(r[2]), tp.sheet_count);
      EXPECT_TRUE(std::filesystem::exists(dir / (r[3] + ".dxf")) &&
                  std::filesystem::exists(dir / (r[3] + ".svg")));
      const int parts = std::stoi(r[8]);
      EXPECT_EQ(parts, std::stoi(r[9]) + std::stoi(r[10]));
      parts_of_type[r[0]] += parts;
      // yield = parts · cut area / sheet area, to the 2 decimals printed.
      const double yield = 100.0 * parts * std::stod(r[12]) / (std::stod(r[4]) * std::stod(r[5]));
      EXPECT_NEAR(std::stod(r[13]), yield, 0.006);
      std::istringstream ids(r[16]);
      std::string id;
      int count = 0;
      while (ids >> id) ++ids_seen[id], ++count;
      EXPECT_EQ(count, parts);
    }
  EXPECT_EQ(row, rows.size());
  for (const auto& type : package.types) EXPECT_EQ(parts_of_type[type.id], type.count) << type.id;
  for (const Panel& panel : package.panels) EXPECT_EQ(ids_seen[panel.id], 1) << panel.id;
}

TEST(WriteCuttingPlans, same_plan_gives_byte_identical_files) {
  const Package package = testing::draw_sample_package();
  const CuttingPlan plan = cutting_plan(package);
  const auto a = fresh_temp_dir("WriteCuttingPlans.same_a"),
             b = fresh_temp_dir("WriteCuttingPlans.same_b");
  const auto files = write_cutting_plans(package, plan, a);
  write_cutting_plans(package, cutting_plan(package), b);
  for (const auto& f : files) EXPECT_EQ(testing::read_file(f), testing::read_file(b / f.filename())) << f.filename();
}

}  // namespace
}  // namespace tessella
