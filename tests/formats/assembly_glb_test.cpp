#include "formats/write_assembly_glb.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <set>

#include "core/errors.h"
#include "formats/internal/export_colours.h"
#include "tests/support/export_readers.h"
#include "tests/support/export_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using nlohmann::json;
using testing::vault_package;

// float32 vertex data in a panel's own frame (≈ 1 m) rounds at ~6e-8 m; node transforms are
// doubles. 1e-6 m is far below every tolerance and far above that rounding.
constexpr double kPositionTolerance_m = 1e-6;

int issues(const json& result, const char* kind) { return result["report"]["issues"][kind].get<int>(); }

std::string issue_codes(const json& result) {
  std::string codes;
  for (const json& message : result["report"]["issues"]["messages"])
    codes += message["code"].get<std::string>() + " (" + message.value("pointer", "") + ") ";
  return codes;
}

// World (glTF, Y up) → source frame (Z up): the inverse of the root's −90° turn about x.
Eigen::Vector3d source_from_world(const json& p) {
  return {p[0].get<double>(), -p[2].get<double>(), p[1].get<double>()};
}

Eigen::Vector3d origin_of(const json& gltf) {
  const json& o = gltf["scenes"][0]["extras"]["project_origin_m"];
  return {o[0].get<double>(), o[1].get<double>(), o[2].get<double>()};
}

// Placed mesh vertex i is canonical corner i; panel corner k is canonical corner drawing_corner[k].
void expect_vertices_are_corners(const json& vertices, const Panel& panel, double metres_per_unit,
                                 const Eigen::Vector3d& origin_m) {
  ASSERT_EQ(vertices.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d placed = source_from_world(vertices[panel.drawing_corner[k]]) + origin_m;
    const Eigen::Vector3d expected = panel.corners.row(k).transpose() * metres_per_unit;
    EXPECT_LT((placed - expected).norm(), kPositionTolerance_m) << panel.id << " corner " << k;
  }
}

TEST(AssemblyGlb, validates_clean_with_one_named_node_per_panel_referencing_its_type_mesh) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("assembly_glb_nodes");
  write_assembly_glb((dir / "assembly.glb").string(), package);
  const json result = testing::validate_gltf(dir / "assembly.glb");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(issues(result, "numErrors"), 0) << issue_codes(result);
  EXPECT_EQ(issues(result, "numWarnings"), 0) << issue_codes(result);
  EXPECT_EQ(issues(result, "numInfos"), 0) << issue_codes(result);

  const json& gltf = result["gltf"];
  // Panels, plus the roots Facade and Audit and the audit surface node.
  ASSERT_EQ(gltf["nodes"].size(), package.panels.size() + 3);
  ASSERT_EQ(gltf["meshes"].size(), package.types.size() + 1);
  std::map<int, int> references;
  std::set<std::string> ids;
  for (const json& node : gltf["nodes"]) {
    if (!node.contains("extras") || !node["extras"].contains("panel_id")) continue;
    const std::string id = node["extras"]["panel_id"];
    EXPECT_EQ(node["name"], id);
    EXPECT_TRUE(ids.insert(id).second) << "duplicate " << id;
    ++references[node["mesh"].get<int>()];
    EXPECT_FALSE(node.contains("scale")) << id;  // turned-over panels by rotation only
  }
  std::set<std::string> package_ids;
  for (const Panel& panel : package.panels) package_ids.insert(panel.id);
  EXPECT_EQ(ids, package_ids);
  for (size_t t = 0; t < package.types.size(); ++t) {
    EXPECT_EQ(gltf["meshes"][t]["name"], package.types[t].id);
    EXPECT_EQ(references[static_cast<int>(t)], package.types[t].count) << package.types[t].id;
  }
  EXPECT_EQ(gltf["materials"].size(), package.types.size() + 1);
  for (size_t t = 0; t < package.types.size(); ++t) {
    const json& m = gltf["materials"][t];
    EXPECT_EQ(m["alphaMode"], "BLEND");
    EXPECT_TRUE(m["doubleSided"].get<bool>());
    EXPECT_NEAR(m["pbrMetallicRoughness"]["baseColorFactor"][3].get<double>(), 0.6, 1e-12);
  }
  EXPECT_EQ(gltf["asset"]["extras"]["units"], "m");
  EXPECT_EQ(gltf["asset"]["extras"]["source_up_axis"], "Z");
  EXPECT_EQ(gltf["nodes"][gltf["scenes"][0]["nodes"][0].get<int>()]["name"], "Facade");
}

TEST(AssemblyGlb, node_extras_carry_the_schedule_fields_of_each_panel) {
  const Package package = vault_package({.units = LengthUnit::m});
  const auto dir = testing::fresh_temp_dir("assembly_glb_extras");
  write_assembly_glb((dir / "assembly.glb").string(), package);
  const json result = testing::validate_gltf(dir / "assembly.glb");
  ASSERT_FALSE(result.is_null());
  std::map<std::string, json> extras_of;
  for (const json& node : result["gltf"]["nodes"])
    if (node.contains("extras") && node["extras"].contains("panel_id"))
      extras_of[node["extras"]["panel_id"]] = node["extras"];
  int backs = 0;
  for (const Panel& panel : package.panels) {
    ASSERT_TRUE(extras_of.count(panel.id)) << panel.id;
    const json& e = extras_of[panel.id];
    EXPECT_EQ(e["type_id"], package.types[panel.type].id);
    EXPECT_EQ(e["face_mark"], panel.is_back ? "B" : "F");
    EXPECT_EQ(e["mesh_triangle"].get<int>(), panel.face);
    EXPECT_FALSE(e.contains("hand") || e.contains("face")) << "one name for the face mark";
    EXPECT_EQ(e["zone"].get<int>(), panel.zone);
    EXPECT_EQ(e["sequence"].get<int>(), panel.sequence);
    EXPECT_DOUBLE_EQ(e["max_joint_dev"].get<double>(), panel.max_joint_dev);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_DOUBLE_EQ(e["corners_mm"][k][c].get<double>(), panel.corners(k, c) * 1000.0);
    backs += panel.is_back ? 1 : 0;
  }
  EXPECT_GT(backs, 0);  // the fixture has turned-over panels, so the rotation test below means something
}

TEST(AssemblyGlb, placed_type_meshes_reproduce_every_panel_corner_in_metres) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("assembly_glb_corners");
  write_assembly_glb((dir / "assembly.glb").string(), package);
  const json result = testing::validate_gltf(dir / "assembly.glb");
  ASSERT_FALSE(result.is_null());
  const json& gltf = result["gltf"];
  EXPECT_EQ(origin_of(gltf), Eigen::Vector3d::Zero());  // near the origin: nothing moved
  std::map<std::string, Panel> panel_of;
  for (const Panel& panel : package.panels) panel_of[panel.id] = panel;
  int checked = 0;
  for (size_t n = 0; n < gltf["nodes"].size(); ++n) {
    const json& node = gltf["nodes"][n];
    if (!node.contains("extras") || !node["extras"].contains("panel_id")) continue;
    const Panel& panel = panel_of[node["name"]];
    expect_vertices_are_corners(result["world_positions"][std::to_string(n)], panel, 1.0, origin_of(gltf));
    // A turned-over panel shows its front face (+z of the drawing frame) inward.
    const Eigen::Quaterniond q(node["rotation"][3].get<double>(), node["rotation"][0].get<double>(),
                               node["rotation"][1].get<double>(), node["rotation"][2].get<double>());
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    const double facing = (q * Eigen::Vector3d::UnitZ()).dot(panel.normal);
    EXPECT_NEAR(facing, panel.is_back ? -1.0 : 1.0, 1e-6) << panel.id;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(package.panels.size()));
}

TEST(AssemblyGlb, site_coordinates_in_millimetres_move_to_a_whole_metre_project_origin) {
  // A roof 3.2 km east and 5.1 km north of the survey origin, modelled in millimetres.
  const Package package = vault_package({.cell_length = 1200.0,
                                         .noise = 2.0,
                                         .tolerance_absolute = 4.0,
                                         .units = LengthUnit::mm,
                                         .site_offset = {3.2e6, 5.1e6, 41.0e3}});
  const auto dir = testing::fresh_temp_dir("assembly_glb_site");
  write_assembly_glb((dir / "assembly.glb").string(), package);
  const json result = testing::validate_gltf(dir / "assembly.glb");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(issues(result, "numErrors"), 0) << issue_codes(result);
  EXPECT_EQ(issues(result, "numWarnings"), 0) << issue_codes(result);
  const json& gltf = result["gltf"];
  const Eigen::Vector3d origin = origin_of(gltf);
  EXPECT_TRUE(gltf["scenes"][0]["extras"]["project_origin_applied"].get<bool>());
  for (int c = 0; c < 3; ++c) EXPECT_EQ(origin[c], std::round(origin[c]));
  EXPECT_NEAR(origin.x(), 3203.0, 5.0);
  EXPECT_NEAR(origin.y(), 5100.0, 5.0);
  std::map<std::string, Panel> panel_of;
  for (const Panel& panel : package.panels) panel_of[panel.id] = panel;
  for (size_t n = 0; n < gltf["nodes"].size(); ++n) {
    const json& node = gltf["nodes"][n];
    if (!node.contains("extras") || !node["extras"].contains("panel_id")) continue;
    for (int c = 0; c < 3; ++c) EXPECT_LT(std::fabs(node["translation"][c].get<double>()), 20.0);
    expect_vertices_are_corners(result["world_positions"][std::to_string(n)], panel_of[node["name"]], 0.001,
                                origin);
  }
  // The audit surface's float32 positions stay near the project origin, so they keep precision.
  for (const json& accessor : gltf["accessors"])
    if (accessor.contains("max")) {
      for (const json& bound : accessor["max"]) EXPECT_LT(std::fabs(bound.get<double>()), 20.0);
    }
}

TEST(AssemblyGlb, audit_scene_is_separate_and_coloured_by_joint_deviation_over_the_tolerance) {
  const Package package = vault_package({.tolerance_absolute = 0.0015});
  const auto dir = testing::fresh_temp_dir("assembly_glb_audit");
  write_assembly_glb((dir / "assembly.glb").string(), package);
  json result = testing::validate_gltf(dir / "assembly.glb");
  ASSERT_FALSE(result.is_null());
  const json& gltf = result["gltf"];
  EXPECT_EQ(gltf["scene"].get<int>(), 0);  // viewers show the facade; the audit is one click away
  ASSERT_EQ(gltf["scenes"].size(), 2u);
  EXPECT_EQ(gltf["scenes"][1]["name"], "Audit");
  const json& audit_root = gltf["nodes"][gltf["scenes"][1]["nodes"][0].get<int>()];
  EXPECT_EQ(audit_root["name"], "Audit");
  EXPECT_TRUE(audit_root["extras"]["hidden"].get<bool>());
  const json& surface_node = gltf["nodes"][audit_root["children"][0].get<int>()];
  const json& primitive = gltf["meshes"][surface_node["mesh"].get<int>()]["primitives"][0];
  const int colours = primitive["attributes"]["COLOR_0"];
  const int positions = primitive["attributes"]["POSITION"];
  result = testing::validate_gltf(dir / "assembly.glb", std::to_string(colours) + " " + std::to_string(positions));
  ASSERT_FALSE(result.is_null());
  const json& colour = result["accessors"][std::to_string(colours)];
  ASSERT_EQ(colour.size(), static_cast<size_t>(package.panelization.surface.V.rows()));

  std::vector<double> ratio(package.panelization.surface.V.rows(), 0.0);
  for (const Joint& joint : package.joints) {
    ratio[joint.node_u] = std::max(ratio[joint.node_u], joint.dev_u / package.audit.tolerance_absolute);
    ratio[joint.node_v] = std::max(ratio[joint.node_v], joint.dev_v / package.audit.tolerance_absolute);
  }
  int red = 0, blue = 0;
  for (size_t v = 0; v < ratio.size(); ++v) {
    const internal::Rgb expected = internal::srgb_to_linear(internal::deviation_colour(ratio[v]));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(colour[v][c].get<double>(), expected[c], 1e-6);
    if (ratio[v] >= 1.0) red += colour[v][0].get<double>() > 0.5 && colour[v][2].get<double>() < 0.05;
    if (ratio[v] < 0.25) blue += colour[v][2].get<double>() > colour[v][0].get<double>();
  }
  EXPECT_GT(red, 0);   // ε = 1.5 mm against joint deviations up to 2.3 mm: some vertices exceed it …
  EXPECT_GT(blue, 0);  // … and the boundary corners of a single panel do not
  // The audit surface lies where the panels are: its positions are in the Audit root's local,
  // source (Z-up) frame, less the project origin (zero here).
  const json& first = result["accessors"][std::to_string(positions)][0];
  const Eigen::Vector3d local(first[0].get<double>(), first[1].get<double>(), first[2].get<double>());
  EXPECT_LT((local - package.panelization.surface.V.row(0).transpose()).norm(), kPositionTolerance_m);
}

TEST(AssemblyGlb, gpu_instancing_puts_each_type_on_one_node_with_per_panel_transforms) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("assembly_glb_instancing");
  write_assembly_glb((dir / "assembly.glb").string(), package, {.gpu_instancing = true});
  const json result = testing::validate_gltf(dir / "assembly.glb");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(issues(result, "numErrors"), 0) << issue_codes(result);
  EXPECT_EQ(issues(result, "numWarnings"), 0) << issue_codes(result);
  // The validator cannot check EXT_mesh_gpu_instancing: it reports it, and the instancing
  // accessors as possibly unused, as infos only.
  for (const json& message : result["report"]["issues"]["messages"]) {
    const std::string code = message["code"];
    EXPECT_TRUE(code == "UNSUPPORTED_EXTENSION" || code == "UNUSED_OBJECT") << code;
  }
  const json& gltf = result["gltf"];
  EXPECT_EQ(gltf["extensionsUsed"], json::array({"EXT_mesh_gpu_instancing"}));
  EXPECT_FALSE(gltf.contains("extensionsRequired"));  // viewers without it still open the file
  ASSERT_EQ(gltf["nodes"].size(), package.types.size() + 3);
  std::map<std::string, Panel> panel_of;
  for (const Panel& panel : package.panels) panel_of[panel.id] = panel;
  int instances = 0;
  for (size_t n = 0; n < gltf["nodes"].size(); ++n) {
    const json& node = gltf["nodes"][n];
    if (!node.contains("extensions")) continue;
    const json& ids = node["extras"]["panel_ids"];
    const json& placed = result["instance_world_positions"][std::to_string(n)];
    ASSERT_EQ(placed.size(), ids.size());
    for (size_t i = 0; i < ids.size(); ++i) {
      const Panel& panel = panel_of[ids[i]];
      EXPECT_EQ(package.types[panel.type].id, node["name"]);
      // Instance transforms are float32: a few µm at these 10 m distances.
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = source_from_world(placed[i][panel.drawing_corner[k]]) + origin_of(gltf);
        EXPECT_LT((p - panel.corners.row(k).transpose()).norm(), 1e-5) << panel.id;
      }
      ++instances;
    }
  }
  EXPECT_EQ(instances, static_cast<int>(package.panels.size()));
}

TEST(AssemblyGlb, two_panels_of_one_type_validate_clean) {
  const Package package = vault_package({.columns = 1, .rows = 1});
  ASSERT_EQ(package.types.size(), 1u);
  const auto dir = testing::fresh_temp_dir("assembly_glb_tiny");
  write_assembly_glb((dir / "assembly.glb").string(), package);
  const json result = testing::validate_gltf(dir / "assembly.glb");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(issues(result, "numErrors") + issues(result, "numWarnings") + issues(result, "numInfos"), 0)
      << issue_codes(result);
  EXPECT_EQ(result["gltf"]["nodes"].size(), 2u + 3u);
}

TEST(AssemblyGlb, rerun_gives_identical_bytes) {
  const Package package = vault_package();
  const auto dir = testing::fresh_temp_dir("assembly_glb_rerun");
  write_assembly_glb((dir / "a.glb").string(), package);
  write_assembly_glb((dir / "b.glb").string(), package);
  const std::string a = testing::file_bytes(dir / "a.glb");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, testing::file_bytes(dir / "b.glb"));
}

TEST(AssemblyGlb, inconsistent_package_or_missing_folder_throw_without_writing) {
  const auto dir = testing::fresh_temp_dir("assembly_glb_errors");
  Package package = vault_package();
  package.panels[3].type = 99;
  EXPECT_THROW(write_assembly_glb((dir / "bad.glb").string(), package), InvalidInput);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.glb"));
  EXPECT_THROW(write_assembly_glb((dir / "missing" / "a.glb").string(), vault_package()), IoError);
}

}  // namespace
}  // namespace tessella
