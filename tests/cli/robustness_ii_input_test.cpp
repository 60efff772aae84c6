// Issue 20, the input cases through the real binary: a triangle soup is welded (its joints are
// checked again), stray vertices do not set the diagonal, --triangulate never flips a triangle,
// an open seam is warned and recorded.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include "formats/read_mesh.h"
#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::quoted;
using testing::run_tessella;
using namespace testing::robust;

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(testing::read_file(file)); }

TEST(RobustnessIIInput, an_obj_triangle_soup_is_welded_and_its_joints_are_audited) {
  const fs::path dir = testing::fresh_temp_dir("robustness_input_soup");
  write_file(dir / "soup.obj", grid_obj_soup());
  const auto welded = run_tessella("run " + quoted(dir / "soup.obj") + " --quiet -o " + quoted(dir / "pkg"));
  ASSERT_EQ(welded.exit_code, 0) << welded.err;
  // The grid has 8 interior edges: each is a joint of the audit (the soup gave 0 before issue 20).
  EXPECT_EQ(json_of(dir / "pkg" / "audit.json")["counts"]["joints"], 8);
  const nlohmann::json input = json_of(dir / "pkg" / "rationalization.json")["input"];
  EXPECT_EQ(input["welded_vertices"], 15);
  EXPECT_EQ(input["open_seam_edges"], 0);
  EXPECT_EQ(read_mesh((dir / "pkg" / "surface.obj").string()).V.rows(), 9);

  // --weld off keeps the soup, and says that its 16 seam edges (both sides of 8 joints) go unchecked.
  const auto apart = run_tessella("cluster " + quoted(dir / "soup.obj") + " --types 1 --weld off -o " + quoted(dir / "run"));
  ASSERT_EQ(apart.exit_code, 0) << apart.err;
  EXPECT_NE(apart.err.find("warning: " + (dir / "soup.obj").string() + ": 16 boundary edges lie along another"),
            std::string::npos)
      << apart.err;
  EXPECT_NE(apart.err.find("joints are not checked"), std::string::npos) << apart.err;
  EXPECT_EQ(json_of(dir / "run" / "rationalization.json")["input"]["open_seam_edges"], 16);
  const auto fabricated = run_tessella("fabricate " + quoted(dir / "run") + " -o " + quoted(dir / "pkg-apart"));
  EXPECT_NE(fabricated.err.find("16 boundary edges on open seams"), std::string::npos) << fabricated.err;
  // …and the report an engineer signs says it, beside the verdict.
  const std::string report = testing::read_file(dir / "pkg-apart" / "report.html");
  EXPECT_NE(report.find("data-key=\"open_seam_edges\" data-value=\"16\""), std::string::npos);
  EXPECT_NE(report.find("16 open-seam edges not checked"), std::string::npos);
  EXPECT_EQ(testing::read_file(dir / "pkg" / "report.html").find("open_seam_edges"), std::string::npos);
}

TEST(RobustnessIIInput, stray_unreferenced_vertices_do_not_set_the_diagonal_of_a_relative_tolerance) {
  const fs::path dir = testing::fresh_temp_dir("robustness_input_strays");
  // The strays are vertices 1 and 2: the grid's own indices move up by two.
  std::string obj = "v 100 100 100\nv -100 -100 -100\n" + grid_obj_vertices();
  for (const auto& f : grid_faces())
    obj += "f " + std::to_string(f[0] + 3) + " " + std::to_string(f[1] + 3) + " " + std::to_string(f[2] + 3) + "\n";
  write_file(dir / "strays.obj", obj);
  const auto r = run_tessella("cluster " + quoted(dir / "strays.obj") + " --types 1 --tolerance 0.05% -o " + quoted(dir / "run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("2 vertices used by no face are dropped"), std::string::npos) << r.err;
  const nlohmann::json run = json_of(dir / "run" / "rationalization.json");
  EXPECT_NEAR(run["input"]["diagonal"].get<double>(), std::sqrt(8.0), 1e-12);  // not 346
  EXPECT_EQ(run["input"]["unreferenced_vertices"], 2);
  EXPECT_NEAR(run["tolerance"]["absolute"].get<double>(), 0.0005 * std::sqrt(8.0), 1e-15);
}

// Every face of `mesh` faces +normal, and the faces' areas add up to `area` (no overlap).
void expect_faces_out_and_area(const Mesh& mesh, const Eigen::Vector3d& normal, double area) {
  double sum = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d m = (b - a).cross(c - a);
    EXPECT_GT(m.dot(normal), 0.0) << "face " << f << " is flipped";
    sum += m.norm() / 2;
  }
  EXPECT_NEAR(sum, area, 1e-9 * area);
}

TEST(RobustnessIIInput, triangulate_clips_a_concave_polygon_and_a_non_planar_quad_without_flipping) {
  const fs::path dir = testing::fresh_temp_dir("robustness_input_triangulate");
  // The L of area 3 started at (2,1), where a fan flips a triangle over its neighbours.
  write_file(dir / "concave.obj", grid_obj_vertices() + "f 6 5 8 7 1 3\n");
  const auto concave = run_tessella("cluster " + quoted(dir / "concave.obj") + " --triangulate --types 1 -o " +
                                    quoted(dir / "concave"));
  ASSERT_EQ(concave.exit_code, 0) << concave.err;
  const Mesh l = read_mesh((dir / "concave" / "surface.obj").string());
  EXPECT_EQ(l.F.rows(), 4);
  expect_faces_out_and_area(l, Eigen::Vector3d::UnitZ(), 3.0);

  // A quad with one corner lifted 0.4: two triangles, both facing up.
  write_file(dir / "warped.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0.4\nv 0 1 0\nf 1 2 3 4\n");
  const auto warped = run_tessella("cluster " + quoted(dir / "warped.obj") + " --triangulate --types 1 -o " +
                                   quoted(dir / "warped"));
  ASSERT_EQ(warped.exit_code, 0) << warped.err;
  const Mesh q = read_mesh((dir / "warped" / "surface.obj").string());
  ASSERT_EQ(q.F.rows(), 2);
  const Eigen::Vector3d up(-0.0, -0.4, 2.0);  // Newell's normal of the quad (direction only)
  double area = 0.0;
  for (int f = 0; f < 2; ++f)
    area += ((q.V.row(q.F(f, 1)) - q.V.row(q.F(f, 0))).cross(q.V.row(q.F(f, 2)) - q.V.row(q.F(f, 0)))).norm() / 2;
  expect_faces_out_and_area(q, up, area);
}

}  // namespace
}  // namespace tessella
