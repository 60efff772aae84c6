#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "core/errors.h"
#include "formats/write_drawings.h"
#include "tests/support/draw_readers.h"
#include "tests/support/draw_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::draw_sample_package;
using testing::entity_points;
using testing::fresh_temp_dir;
using Tri = std::array<Eigen::Vector2d, 3>;

// The tolerance for cut corners; the files carry 16 significant digits (DXF) and 3
// decimals in mm (SVG), so this leaves room only for real errors.
constexpr double corner_tol_mm = 0.01;

Tri nominal_mm(const PanelType& type, double mm_per_unit) {
  return {Eigen::Vector2d(0, 0), Eigen::Vector2d(type.shape.x1, 0) * mm_per_unit,
          Eigen::Vector2d(type.shape.x2, type.shape.y2) * mm_per_unit};
}

// Independent of the library: each corner moves along its bisector by (w/2) / sin(θ/2).
Tri bisector_inset(const Tri& t, double inset) {
  Tri out;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d u = (t[(k + 1) % 3] - t[k]).normalized(),
                          v = (t[(k + 2) % 3] - t[k]).normalized();
    const double theta = std::acos(std::clamp(u.dot(v), -1.0, 1.0));
    out[k] = t[k] + (u + v).normalized() * (inset / std::sin(theta / 2));
  }
  return out;
}

bool inside(const Tri& t, const Eigen::Vector2d& p) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d e = t[(k + 1) % 3] - t[k], q = p - t[k];
    if (e.x() * q.y() - e.y() * q.x() < 0) return false;
  }
  return true;
}

std::vector<nlohmann::json> on_layer(const nlohmann::json& dxf, const std::string& layer) {
  std::vector<nlohmann::json> out;
  for (const auto& e : dxf["entities"])
    if (e["layer"] == layer) out.push_back(e);
  return out;
}

std::string all_texts(const nlohmann::json& dxf, const std::string& layer) {
  std::string s;
  for (const auto& e : on_layer(dxf, layer))
    if (e["type"] == "TEXT" || e["type"] == "DIMENSION") s += e["text"].get<std::string>() + "\n";
  return s;
}

// ezdxf recovers and audits the file without an error or a fix, R2000 and R12 alike (the owners of
// dxflib's OBJECTS section are written in, draw_dxf.h).
void expect_clean_audit(const nlohmann::json& dxf) {
  for (const char* list : {"recover_errors", "audit_errors", "recover_fixes", "audit_fixes"})
    EXPECT_TRUE(dxf[list].empty()) << list << ": " << dxf[list].dump();
}

void check_type_dxf(const Package& package, const PanelType& type,
                    const std::filesystem::path& path, bool r12) {
  SCOPED_TRACE(path.string());
  const nlohmann::json dxf = testing::read_dxf_back(path);
  ASSERT_FALSE(dxf.is_null());
  EXPECT_EQ(dxf["version"], r12 ? "AC1009" : "AC1015");
  expect_clean_audit(dxf);
  EXPECT_EQ(dxf["insunits"], 4);
  if (!r12) {
    EXPECT_EQ(dxf["measurement"], 1);
  }
  const std::map<std::string, int> colours{
      {"CUT", 1}, {"OUTLINE", 7}, {"ETCH", 5}, {"LABEL", 3}, {"DIM", 2}};
  for (const auto& [layer, aci] : colours) EXPECT_EQ(dxf["layers"].value(layer, -1), aci) << layer;
  for (const auto& problem : testing::dxf_hygiene_problems(dxf)) ADD_FAILURE() << problem;
  // Every entity takes colour, linetype, its scale and lineweight from its layer, as ezdxf reads
  // them (the writer leaves those groups out at their defaults).
  for (const auto& e : dxf["entities"]) {
    EXPECT_EQ(e["color"], 256) << e.dump();
    EXPECT_EQ(e["linetype"], "BYLAYER") << e.dump();
    EXPECT_EQ(e["lineweight"], -1) << e.dump();
    EXPECT_EQ(e["ltscale"], 1.0) << e.dump();
  }
  // …and the file does not spell those defaults out on each entity (a fifth of a cutting file).
  const std::string text = testing::read_file(path);
  const size_t entities = text.find("\nENTITIES\n"), end = text.find("\nENDSEC\n", entities);
  ASSERT_NE(entities, std::string::npos);
  const std::string section = text.substr(entities, end - entities);
  for (const char* group : {"\n 62\n256\n", "\n370\n-1\n", "\n 48\n1.0\n", "\n  6\nBYLAYER\n"})
    EXPECT_EQ(section.find(group), std::string::npos) << "a default group in ENTITIES: " << group;

  const double mm = metres_per_unit(package.job.units) * 1000.0;
  const Tri nominal = nominal_mm(type, mm);
  const Tri expected_cut = bisector_inset(nominal, package.job.joint_width_mm / 2);
  const auto cut = on_layer(dxf, "CUT");
  ASSERT_EQ(cut.size(), 1u) << "the CUT layer holds the cut outline only";
  EXPECT_EQ(cut[0]["type"], r12 ? "POLYLINE" : "LWPOLYLINE");
  EXPECT_TRUE(cut[0]["closed"].get<bool>());
  const auto points = entity_points(cut[0]);
  ASSERT_EQ(points.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT((points[k] - expected_cut[k]).norm(), corner_tol_mm) << "c" << k;

  const auto outline = on_layer(dxf, "OUTLINE");
  ASSERT_EQ(outline.size(), 1u);
  const auto nominal_points = entity_points(outline[0]);
  ASSERT_EQ(nominal_points.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_LT((nominal_points[k] - nominal[k]).norm(), corner_tol_mm);

  // Etching: polylines only (machines ignore TEXT), all inside the cut part.
  const auto etch = on_layer(dxf, "ETCH");
  EXPECT_GE(etch.size(), 3u);  // at least the ID's strokes and the arrow
  for (const auto& e : etch) {
    EXPECT_NE(e["type"], "TEXT");
    for (const auto& p : entity_points(e)) EXPECT_TRUE(inside(expected_cut, p)) << p.transpose();
  }
  // Every DIMENSION measures what its text says: "CUT lk" the cut edge k (to 0.1 mm, the issue's
  // tolerance; the text has one decimal), "NOMINAL lk … REF" the nominal edge, "ak" the angle at
  // cut corner k (two decimals).
  int cut_dims = 0, nominal_dims = 0, angle_dims = 0;
  for (const auto& e : on_layer(dxf, "DIM")) {
    EXPECT_TRUE(e["type"] == "DIMENSION" || e["type"] == "TEXT") << e.dump();
    if (e["type"] != "DIMENSION") continue;
    const std::string text = e["text"];
    const auto ends = entity_points(e);
    ASSERT_EQ(ends.size(), 2u);
    int k = -1;
    if ((e["dimtype"].get<int>() & 7) == 5) {
      ++angle_dims;
      const Eigen::Vector2d vertex(e["vertex"][0].get<double>(), e["vertex"][1].get<double>());
      for (int c = 0; c < 3; ++c)
        if ((vertex - expected_cut[c]).norm() < corner_tol_mm) k = c;
      ASSERT_GE(k, 0) << e.dump();
      EXPECT_EQ(text.rfind("a" + std::to_string(k) + " ", 0), 0u) << text;
      EXPECT_NEAR(std::stod(text.substr(3)), type.angles_deg[k], 0.005 + 1e-9) << text;
      const double measured = std::acos(std::clamp((ends[0] - vertex).normalized().dot((ends[1] - vertex).normalized()), -1.0, 1.0));
      EXPECT_NEAR(measured * 180.0 / std::numbers::pi, type.angles_deg[k], 1e-6) << text;
      continue;
    }
    const bool is_cut = text.rfind("CUT l", 0) == 0, is_nominal = text.rfind("NOMINAL l", 0) == 0;
    ASSERT_TRUE(is_cut || is_nominal) << text;
    const Tri& outline = is_cut ? expected_cut : nominal;
    for (int c = 0; c < 3; ++c)
      if ((ends[0] - outline[c]).norm() < corner_tol_mm && (ends[1] - outline[(c + 1) % 3]).norm() < corner_tol_mm) k = c;
    ASSERT_GE(k, 0) << "measures an edge of its outline: " << e.dump();
    const double edge = (outline[(k + 1) % 3] - outline[k]).norm();
    EXPECT_NEAR((ends[1] - ends[0]).norm(), edge, 0.1);
    const std::string number = text.substr(text.find(' ', is_cut ? 4 : 8) + 1);
    EXPECT_NEAR(std::stod(number), edge, 0.1) << text;
    EXPECT_EQ(text.find("l" + std::to_string(k) + " "), is_cut ? 4u : 8u) << text;
    if (is_nominal) {
      EXPECT_NE(text.find(" REF"), std::string::npos) << text;
    }
    (is_cut ? cut_dims : nominal_dims) += 1;
  }
  EXPECT_EQ(cut_dims, 3) << "one CUT DIMENSION per edge";
  EXPECT_EQ(nominal_dims, 3) << "one reference DIMENSION per nominal edge";
  EXPECT_EQ(angle_dims, 3) << "one angular DIMENSION per corner";

  const std::string labels = all_texts(dxf, "LABEL"), dims = all_texts(dxf, "DIM");
  for (const char* corner : {"c0\n", "c1\n", "c2\n"})
    EXPECT_NE(labels.find(corner), std::string::npos) << corner;
  EXPECT_NE(labels.find("Type " + type.id), std::string::npos);
  EXPECT_NE(labels.find("front " + std::to_string(type.front_count) + ", back " +
                        std::to_string(type.back_count)),
            std::string::npos);
  EXPECT_NE(labels.find("Project: " + package.job.project_name), std::string::npos);
  EXPECT_NE(labels.find("Scale: 1:1"), std::string::npos);
  EXPECT_NE(labels.find("Mirror policy:"), std::string::npos);
  EXPECT_NE(labels.find("--no-mirror"), std::string::npos);
  EXPECT_NE(labels.find("tessella " + package.job.tool_version), std::string::npos);
  // Back panels are listed after the "Back panels" heading, front ones before it.
  const size_t back_heading = labels.find("Back panels (" + std::to_string(type.back_count) + ")");
  ASSERT_NE(back_heading, std::string::npos);
  for (const int i : type.panels) {
    const size_t at = labels.find(package.panels[i].id);
    ASSERT_NE(at, std::string::npos) << package.panels[i].id;
    EXPECT_EQ(at > back_heading, package.panels[i].is_back) << package.panels[i].id;
  }
  for (int k = 0; k < 3; ++k) {
    char length[32];
    std::snprintf(length, sizeof length, "CUT l%d %.1f", k, (expected_cut[(k + 1) % 3] - expected_cut[k]).norm());
    EXPECT_NE(dims.find(length), std::string::npos) << length;
    std::snprintf(length, sizeof length, "NOMINAL l%d %.1f REF", k, (nominal[(k + 1) % 3] - nominal[k]).norm());
    EXPECT_NE(dims.find(length), std::string::npos) << length;
    char angle[32];
    std::snprintf(angle, sizeof angle, "a%d %.2f%%%%d", k, type.angles_deg[k]);
    EXPECT_NE(dims.find(angle), std::string::npos) << angle;
  }
}

void check_type_svg(const Package& package, const PanelType& type,
                    const std::filesystem::path& path) {
  SCOPED_TRACE(path.string());
  EXPECT_EQ(testing::svg_dtd_errors(path), "");
  const nlohmann::json svg = testing::read_svg_back(path);
  ASSERT_FALSE(svg.is_null());
  const double w = svg["width_mm"], h = svg["height_mm"];
  EXPECT_EQ(svg["viewBox"], nlohmann::json({0.0, 0.0, w, h}));
  EXPECT_EQ(svg["groups"], nlohmann::json({"CUT", "OUTLINE", "ETCH", "LABEL", "DIM"}));
  EXPECT_EQ(svg["transforms_outside_text"], 0)
      << "y is flipped in the coordinates, not by a transform";
  const auto px = testing::rendered_size_px_at_25_4_dpi(path);
  EXPECT_NEAR(px[0], w, 1.0);
  EXPECT_NEAR(px[1], h, 1.0);
  // The cut polygon is the exact inset seen with y pointing down: x_svg = x + a, y_svg = b − y.
  const Tri cut = bisector_inset(nominal_mm(type, metres_per_unit(package.job.units) * 1000.0),
                                 package.job.joint_width_mm / 2);
  ASSERT_EQ(svg["cut_polygons"].size(), 1u);
  const auto& poly = svg["cut_polygons"][0];
  ASSERT_EQ(poly.size(), 3u);
  const double a = poly[0][0].get<double>() - cut[0].x(), b = poly[0][1].get<double>() + cut[0].y();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(poly[k][0].get<double>(), cut[k].x() + a, corner_tol_mm);
    EXPECT_NEAR(poly[k][1].get<double>(), b - cut[k].y(), corner_tol_mm);
    EXPECT_GE(poly[k][0].get<double>(), 0.0);
    EXPECT_LE(poly[k][0].get<double>(), w);
    EXPECT_GE(poly[k][1].get<double>(), 0.0);
    EXPECT_LE(poly[k][1].get<double>(), h);
  }
}

TEST(WriteDrawings, r2000_dxf_and_svg_per_type_pass_third_party_readers) {
  const Package package = draw_sample_package();
  const auto dir = fresh_temp_dir("WriteDrawings.r2000");
  const auto written = write_drawings(package, dir / "drawings");
  EXPECT_EQ(written.size(), 2 * package.types.size());
  for (const PanelType& type : package.types) {
    check_type_dxf(package, type, dir / "drawings" / (type.id + ".dxf"), false);
    check_type_svg(package, type, dir / "drawings" / (type.id + ".svg"));
  }
}

TEST(WriteDrawings, r12_dxf_uses_polylines_and_needs_no_fixes) {
  const Package package = draw_sample_package();
  const auto dir = fresh_temp_dir("WriteDrawings.r12");
  DrawingOptions options;
  options.dxf_version = DxfVersion::r12;
  write_drawings(package, dir, options);
  for (const PanelType& type : package.types)
    check_type_dxf(package, type, dir / (type.id + ".dxf"), true);
}

TEST(WriteDrawings, model_units_other_than_metres_are_drawn_in_mm) {
  // The same 1.2 m triangle given in millimetres and in feet draws at 1200 mm and 1.2 ft.
  for (const LengthUnit unit : {LengthUnit::mm, LengthUnit::ft}) {
    const double scale = 1.0 / metres_per_unit(unit);  // model units per metre
    const CanonicalTriangle e = testing::draw_equilateral();
    Package package =
        testing::draw_package({{{e.x1 * scale, e.x2 * scale, e.y2 * scale}, 2, 1}}, unit);
    const auto dir = fresh_temp_dir("WriteDrawings.units_" + unit_name(unit));
    write_drawings(package, dir);
    check_type_dxf(package, package.types[0], dir / "T01.dxf", false);
    const nlohmann::json dxf = testing::read_dxf_back(dir / "T01.dxf");
    EXPECT_NEAR(entity_points(on_layer(dxf, "OUTLINE")[0])[1].x(), 1200.0, 1e-6);
  }
}

TEST(WriteDrawings, same_package_gives_byte_identical_files) {
  const Package package = draw_sample_package();
  const auto a = fresh_temp_dir("WriteDrawings.same_a"), b = fresh_temp_dir("WriteDrawings.same_b");
  write_drawings(package, a);
  write_drawings(package, b);
  for (const PanelType& type : package.types)
    for (const char* ext : {".svg", ".dxf"}) {
      const std::string name = type.id + ext;
      EXPECT_FALSE(testing::read_file(a / name).empty());
      EXPECT_EQ(testing::read_file(a / name), testing::read_file(b / name)) << name;
    }
  // Only the output files are left: temporaries were renamed into place.
  EXPECT_EQ(
      std::distance(std::filesystem::directory_iterator(a), std::filesystem::directory_iterator()),
      static_cast<long>(2 * package.types.size()));
}

TEST(WriteDrawings, svg_colours_are_configurable) {
  const Package package = testing::draw_package({{testing::draw_right(), 1, 0}});
  const auto dir = fresh_temp_dir("WriteDrawings.colours");
  DrawingOptions options;
  options.colours.cut = "#123456";
  options.colours.etch = "#654321";
  write_drawings(package, dir, options);
  const std::string svg = testing::read_file(dir / "T01.svg");
  EXPECT_NE(svg.find("<g id=\"CUT\" fill=\"none\" stroke=\"#123456\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"ETCH\" fill=\"none\" stroke=\"#654321\""), std::string::npos);
  EXPECT_EQ(testing::svg_dtd_errors(dir / "T01.svg"), "");
}

TEST(WriteDrawings, a_joint_wider_than_the_panel_is_rejected_and_nothing_is_written) {
  Package package = testing::draw_package({{{0.05, 0.025, 0.0433}, 1, 0}});
  package.job.joint_width_mm = 40.0;
  const auto dir = fresh_temp_dir("WriteDrawings.joint");
  EXPECT_THROW(write_drawings(package, dir / "drawings"), InvalidInput);
  EXPECT_FALSE(std::filesystem::exists(dir / "drawings"));
}

TEST(WriteDrawings, an_output_folder_that_is_a_file_is_an_io_error) {
  const Package package = draw_sample_package();
  const auto dir = fresh_temp_dir("WriteDrawings.file");
  std::ofstream(dir / "drawings") << "x";
  EXPECT_THROW(write_drawings(package, dir / "drawings"), IoError);
}

}  // namespace
}  // namespace tessella
