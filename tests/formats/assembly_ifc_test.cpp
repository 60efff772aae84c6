#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/errors.h"
#include "fabricate/cutting_plan.h"
#include "formats/internal/export_colours.h"
#include "formats/write_assembly_ifc.h"
#include "tests/support/export_readers.h"
#include "tests/support/export_shapes.h"
#include "tests/support/paths.h"
#include "tests/support/step_reader.h"

namespace tessella {
namespace {

using nlohmann::json;
using testing::StepEntity;
using testing::StepValue;
using testing::vault_package;

// web-ifc tessellates in a element's own frame in float32 (≈ 1 m: rounding ~1e-7 m) and places
// it in doubles. 1e-5 m is far below the 10 mm glass, the 6 mm joint inset and every member size,
// so a swapped hand, a missed inset or a unit slip fails by orders of magnitude.
constexpr double kWorldTolerance_m = 1e-5;

std::filesystem::path written_ifc(const Package& package, const std::string& test,
                                  const IfcAssemblyOptions& options = {}) {
  const auto dir = testing::fresh_temp_dir(test);
  write_assembly_ifc((dir / "assembly.ifc").string(), package, cutting_plan(package), options);
  return dir / "assembly.ifc";
}

Eigen::Vector3d vec(const json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

std::map<std::string, json> elements_by_name(const json& result, const std::string& entity) {
  std::map<std::string, json> out;
  for (const json& e : result["elements"])
    if (e["entity"] == entity) out[e["name"].get<std::string>()] = e;
  return out;
}

// The glass prism of a placed panel, in metres: the cut triangle at local z ∈ [0, t] (front) or
// [−t, 0] (turned over), moved by the panel's rotation and translation.
std::pair<Eigen::Vector3d, Eigen::Vector3d> expected_glass_box(const Package& package,
                                                               const CuttingPlan& plan,
                                                               const Panel& panel) {
  const double m = metres_per_unit(package.job.units), t = package.job.glass_thickness_mm / 1000.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector2d& c : plan.types[panel.type].cut.cut_mm)
    for (double z :
         panel.is_back ? std::array<double, 2>{-t, 0.0} : std::array<double, 2>{0.0, t}) {
      const Eigen::Vector3d p =
          panel.rotation * Eigen::Vector3d(c.x() / 1000.0, c.y() / 1000.0, z) +
          panel.translation * m;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  return {lo, hi};
}

TEST(AssemblyIfc, web_ifc_reads_one_typed_named_plate_per_panel_with_its_property_sets) {
  const Package package = vault_package();
  const CuttingPlan plan = cutting_plan(package);
  const json result = testing::validate_ifc(written_ifc(package, "assembly_ifc_plates"));
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(result["schema"], "IFC4");
  EXPECT_EQ(result["counts"]["IfcPlate"].get<int>(), static_cast<int>(package.panels.size()));
  EXPECT_EQ(result["counts"]["IfcPlateType"].get<int>(), static_cast<int>(package.types.size()));
  EXPECT_EQ(result["counts"]["IfcProject"].get<int>(), 1);
  EXPECT_EQ(result["counts"]["IfcBuildingStorey"].get<int>(), 1);
  EXPECT_EQ(result["storey_elements"].get<size_t>(),
            package.panels.size() + package.members.size() + package.nodes.size());
  const auto plates = elements_by_name(result, "IfcPlate");
  ASSERT_EQ(plates.size(), package.panels.size());
  const double m = metres_per_unit(package.job.units);
  for (const Panel& panel : package.panels) {
    ASSERT_TRUE(plates.count(panel.id)) << panel.id;
    const json& plate = plates.at(panel.id);
    const PanelType& type = package.types[panel.type];
    EXPECT_EQ(plate["tag"], panel.id);
    EXPECT_EQ(plate["predefined_type"], "CURTAIN_PANEL");
    EXPECT_EQ(plate["type_name"], type.id);
    EXPECT_EQ(plate["triangles"].get<int>(), 8)
        << panel.id;  // a triangular prism: 2 caps + 3 quads
    const json& own = plate["property_sets"]["Tessella_Panel"];
    EXPECT_EQ(own["PanelId"], panel.id);
    EXPECT_EQ(own["TypeId"], type.id);
    EXPECT_EQ(own["FaceMark"], panel.is_back ? "B" : "F");
    EXPECT_FALSE(own.contains("Hand") || own.contains("Face")) << "one name for the face mark";
    EXPECT_EQ(own["Zone"].get<int>(), panel.zone);
    EXPECT_EQ(own["Sequence"].get<int>(), panel.sequence);
    EXPECT_EQ(own["MeshTriangle"].get<int>(), panel.face);
    EXPECT_DOUBLE_EQ(own["MaxJointDeviation"].get<double>(), panel.max_joint_dev * m);
    for (int k = 0; k < 3; ++k)  // the placed panel's edges: the type's, up to the corner order
      EXPECT_NEAR(own["EdgeLength" + std::to_string(k + 1)].get<double>(),
                  (panel.corners.row((k + 1) % 3) - panel.corners.row(k)).norm() * m, 1e-12);
    EXPECT_EQ(plate["property_sets"]["Pset_PlateCommon"]["Reference"], type.id);
    EXPECT_EQ(plate["property_sets"]["Pset_PlateCommon"]["IsExternal"], true);
    EXPECT_EQ(plate["property_sets"]["Pset_PlateCommon"]["LoadBearing"], false);
    const json& qto = plate["property_sets"]["Qto_PlateBaseQuantities"];
    EXPECT_NEAR(qto["GrossArea"].get<double>(), plan.types[panel.type].cut.cut_area_mm2 * 1e-6,
                1e-12);
    EXPECT_NEAR(qto["Width"].get<double>(), package.job.glass_thickness_mm / 1000.0, 1e-15);
    EXPECT_NEAR(qto["GrossWeight"].get<double>(), 2500.0 * qto["GrossVolume"].get<double>(), 1e-9);
    EXPECT_EQ(plate["groups"], json::array({"Zone " + std::to_string(panel.zone)}));
    // Viewers show the type's colour (as assembly.glb), translucent: web-ifc's alpha = 1 − 0.4.
    ASSERT_TRUE(plate["colour"].is_array()) << panel.id << " has no style";
    const internal::Rgb rgb = internal::type_colour(panel.type);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(plate["colour"][c].get<double>(), rgb[c], 1e-6);
    EXPECT_NEAR(plate["colour"][3].get<double>(), 0.6, 1e-6);
  }
}

TEST(AssemblyIfc, web_ifc_world_boxes_are_the_placed_glass_prisms_on_the_outward_side) {
  const Package package = vault_package();
  const CuttingPlan plan = cutting_plan(package);
  const json result = testing::validate_ifc(written_ifc(package, "assembly_ifc_boxes"));
  ASSERT_FALSE(result.is_null());
  const auto plates = elements_by_name(result, "IfcPlate");
  int backs = 0;
  for (const Panel& panel : package.panels) {
    const json& plate = plates.at(panel.id);
    ASSERT_FALSE(plate["world_min"].is_null()) << panel.id << " has no geometry";
    const auto [lo, hi] = expected_glass_box(package, plan, panel);
    EXPECT_LT((vec(plate["world_min"]) - lo).cwiseAbs().maxCoeff(), kWorldTolerance_m) << panel.id;
    EXPECT_LT((vec(plate["world_max"]) - hi).cwiseAbs().maxCoeff(), kWorldTolerance_m) << panel.id;
    // The box centre sits half the thickness out from the surface along the outward normal, for
    // turned-over panels too (vault panels are near the surface's tangent plane: centroid-based).
    const Eigen::Vector3d centre = 0.5 * (vec(plate["world_min"]) + vec(plate["world_max"]));
    const Eigen::Vector3d expected_centre = 0.5 * (lo + hi);
    EXPECT_LT((centre - expected_centre).norm(), kWorldTolerance_m);
    EXPECT_GT((expected_centre - panel.centroid).dot(panel.normal), 0.0) << panel.id;
    backs += panel.is_back ? 1 : 0;
  }
  EXPECT_GT(backs, 0);  // the fixture turns half the panels over, so the hand offset is exercised
}

TEST(AssemblyIfc, members_and_nodes_stand_on_the_package_nodes_with_the_given_section) {
  const Package package = vault_package();
  const IfcAssemblyOptions options{.member_width_mm = 50.0, .member_depth_mm = 100.0};
  const json result = testing::validate_ifc(written_ifc(package, "assembly_ifc_members", options));
  ASSERT_FALSE(result.is_null());
  const auto members = elements_by_name(result, "IfcMember");
  ASSERT_EQ(members.size(), package.members.size());
  const double m = metres_per_unit(package.job.units);
  const double section_diagonal_m = std::hypot(0.05, 0.1);
  for (const Member& member : package.members) {
    const json& e = members.at(member.id);
    EXPECT_EQ(e["type_name"], member.member_type);
    EXPECT_EQ(e["triangles"].get<int>(), 12) << member.id;  // a box
    ASSERT_TRUE(e["colour"].is_array()) << member.id;
    EXPECT_NEAR(e["colour"][3].get<double>(), 1.0, 1e-6);  // steel: opaque
    EXPECT_EQ(e["property_sets"]["Tessella_Member"]["MemberType"], member.member_type);
    EXPECT_NEAR(e["property_sets"]["Tessella_Member"]["Length"].get<double>(), member.length * m,
                1e-12);
    const Eigen::Vector3d lo = vec(e["world_min"]), hi = vec(e["world_max"]);
    const Eigen::Vector3d a = package.nodes[member.node_u].position * m,
                          b = package.nodes[member.node_v].position * m;
    // Both ends lie on the member's top face, so inside its box; nothing reaches farther from the
    // axis than the section's diagonal.
    for (const Eigen::Vector3d& p : {a, b}) {
      EXPECT_TRUE((p.array() >= lo.array() - kWorldTolerance_m).all() &&
                  (p.array() <= hi.array() + kWorldTolerance_m).all())
          << member.id;
    }
    EXPECT_LT((lo - a.cwiseMin(b)).cwiseAbs().maxCoeff(), section_diagonal_m + kWorldTolerance_m)
        << member.id;
    EXPECT_LT((hi - a.cwiseMax(b)).cwiseAbs().maxCoeff(), section_diagonal_m + kWorldTolerance_m)
        << member.id;
    EXPECT_GT((hi - lo).norm(), (b - a).norm() - kWorldTolerance_m);
  }
  const auto nodes = elements_by_name(result, "IfcBuildingElementProxy");
  ASSERT_EQ(nodes.size(), package.nodes.size());
  for (const Node& node : package.nodes) {
    const json& e = nodes.at("N" + std::to_string(node.index));
    EXPECT_EQ(e["type_name"], "V" + std::to_string(node.valence));
    EXPECT_EQ(e["property_sets"]["Tessella_Node"]["Valence"].get<int>(), node.valence);
    const Eigen::Vector3d p = node.position * m, lo = vec(e["world_min"]), hi = vec(e["world_max"]);
    // The disc's top centre is the node: inside its box; no point of the disc (radius 50 mm,
    // 100 mm deep) lies farther from it than hypot(r, depth), whatever its tilt.
    EXPECT_TRUE((p.array() >= lo.array() - kWorldTolerance_m).all() &&
                (p.array() <= hi.array() + kWorldTolerance_m).all());
    EXPECT_LT(std::max((hi - p).maxCoeff(), (p - lo).maxCoeff()),
              std::hypot(0.05, 0.1) + kWorldTolerance_m);
    EXPECT_GT((hi - lo).maxCoeff(), 0.05);  // a real solid, not a point
  }
}

TEST(AssemblyIfc, millimetre_site_coordinates_are_written_in_metres) {
  const Package package = vault_package({.cell_length = 1200.0,
                                         .noise = 2.0,
                                         .tolerance_absolute = 4.0,
                                         .units = LengthUnit::mm,
                                         .site_offset = {3.2e6, 5.1e6, 41.0e3}});
  const CuttingPlan plan = cutting_plan(package);
  const auto path = written_ifc(package, "assembly_ifc_mm");
  const json result = testing::validate_ifc(path);
  ASSERT_FALSE(result.is_null());
  // The survey offset sits in one point, the site's placement (whole metres); every other point is
  // within the roof's extent of it, so float32 viewers keep sub-millimetre precision.
  int far_points = 0;
  for (const auto& [id, e] : testing::read_step_file(testing::file_bytes(path)).entities) {
    if (e.name != "IFCCARTESIANPOINT") continue;
    double largest = 0.0;
    for (const StepValue& c : e.attributes.at(0).items)
      largest = std::max(largest, std::fabs(std::stod(c.text)));
    if (largest < 100.0) continue;
    ++far_points;
    const auto& xyz = e.attributes[0].items;
    EXPECT_NEAR(std::stod(xyz.at(0).text), 3203.0, 5.0);
    EXPECT_EQ(std::stod(xyz.at(1).text), std::round(std::stod(xyz.at(1).text)));
  }
  EXPECT_EQ(far_points, 1);
  const auto plates = elements_by_name(result, "IfcPlate");
  for (const Panel& panel : package.panels) {
    const auto [lo, hi] = expected_glass_box(package, plan, panel);
    EXPECT_NEAR(lo.x(), 3200.0, 20.0);  // metres: 3.2 km east, not 3.2e6
    EXPECT_LT((vec(plates.at(panel.id)["world_min"]) - lo).cwiseAbs().maxCoeff(), kWorldTolerance_m)
        << panel.id;
    EXPECT_LT((vec(plates.at(panel.id)["world_max"]) - hi).cwiseAbs().maxCoeff(), kWorldTolerance_m)
        << panel.id;
    EXPECT_NEAR(
        plates.at(panel.id)["property_sets"]["Tessella_Panel"]["MaxJointDeviation"].get<double>(),
        panel.max_joint_dev / 1000.0, 1e-15);
  }
}

}  // namespace
}  // namespace tessella
