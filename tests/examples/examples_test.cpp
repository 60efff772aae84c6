#include "examples/examples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "core/topology.h"
#include "core/validate_mesh.h"

namespace tessella {
namespace {

struct ExpectedShape {
  std::string name;
  int faces;              ///< documented triangle count
  double face_tolerance;  ///< relative; 0 = exact
  int euler_characteristic;
  int boundary_loops;
};

// Disks have χ = 1 and one boundary loop; a closed surface of genus g has χ = 2 − 2g. The patches
// of seed §H: 240 Delaunay points, 40 of them on the convex hull, give 2·240 − 40 − 2 = 438 faces.
const ExpectedShape expected_shapes[] = {
    {"dome", 576, 0.0, 1, 1},      {"barrel-vault", 800, 0.0, 1, 1}, {"membrane", 1280, 0.0, 1, 1},
    {"hypar", 968, 0.0, 1, 1},     {"bump", 438, 0.0, 1, 1},         {"saddle", 438, 0.0, 1, 1},
    {"wavy", 438, 0.0, 1, 1},      {"paraboloid", 438, 0.0, 1, 1},   {"torus", 2496, 0.0, 0, 0},
    {"genus3", 2492, 0.05, -4, 0},
};

double signed_volume(const Mesh& mesh) {
  double six_volume = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Matrix3d c = face_corners(mesh, f);
    six_volume += c.row(0).dot(c.row(1).cross(c.row(2)));
  }
  return six_volume / 6.0;
}

Eigen::Vector3d area_weighted_normal(const Mesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Matrix3d c = face_corners(mesh, f);
    sum += 0.5 * (c.row(1) - c.row(0)).cross(c.row(2) - c.row(0)).transpose();
  }
  return sum;
}

class EveryShape : public ::testing::TestWithParam<ExpectedShape> {};

TEST_P(EveryShape, validates_without_warnings) {
  const ValidatedMesh validated = validate_mesh(make_example(GetParam().name));
  EXPECT_TRUE(validated.warnings.empty()) << validated.warnings.front();
  EXPECT_EQ(validated.component_count, 1);
}

TEST_P(EveryShape, has_the_documented_triangle_count) {
  const ExpectedShape& expected = GetParam();
  const Mesh mesh = make_example(expected.name);
  if (expected.face_tolerance == 0.0) EXPECT_EQ(mesh.F.rows(), expected.faces);
  else EXPECT_NEAR(static_cast<double>(mesh.F.rows()), expected.faces, expected.face_tolerance * expected.faces);
}

TEST_P(EveryShape, is_deterministic) {
  const Mesh first = make_example(GetParam().name), second = make_example(GetParam().name);
  ASSERT_EQ(first.V.rows(), second.V.rows());
  ASSERT_EQ(first.F.rows(), second.F.rows());
  EXPECT_TRUE(first.V == second.V);  // bit-identical, not merely close
  EXPECT_TRUE(first.F == second.F);
}

TEST_P(EveryShape, has_the_expected_topology) {
  const ExpectedShape& expected = GetParam();
  const Mesh mesh = make_example(expected.name);
  const Topology topology = build_topology(mesh);
  const long long euler = mesh.V.rows() - topology.edge_count() + mesh.F.rows();
  EXPECT_EQ(euler, expected.euler_characteristic);
  EXPECT_EQ(static_cast<int>(topology.boundary_loops.size()), expected.boundary_loops);
}

TEST_P(EveryShape, faces_point_outward_or_up) {
  const ExpectedShape& expected = GetParam();
  const Mesh mesh = make_example(expected.name);
  if (expected.boundary_loops == 0) {
    EXPECT_GT(signed_volume(mesh), 0.0);
  } else {
    const Eigen::Vector3d normal = area_weighted_normal(mesh);
    EXPECT_GT(normal.z(), 0.0);
  }
}

TEST_P(EveryShape, is_in_metres_z_up_on_the_ground) {
  const Mesh mesh = make_example(GetParam().name);
  // Architectural scale: every shape spans between 5 m and 50 m and stands on or above z = 0.
  const double diagonal_m = bounding_box_diagonal(mesh);
  EXPECT_GT(diagonal_m, 5.0);
  EXPECT_LT(diagonal_m, 50.0);
  EXPECT_GE(mesh.V.col(2).minCoeff(), -1e-9 * diagonal_m);
}

INSTANTIATE_TEST_SUITE_P(Examples, EveryShape, ::testing::ValuesIn(expected_shapes),
                         [](const ::testing::TestParamInfo<ExpectedShape>& info) {
                           std::string name = info.param.name;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(Examples, the_registry_lists_exactly_the_tested_shapes_in_order) {
  const auto& shapes = example_shapes();
  ASSERT_EQ(shapes.size(), std::size(expected_shapes));
  for (size_t i = 0; i < shapes.size(); ++i) {
    EXPECT_EQ(shapes[i].name, expected_shapes[i].name);
    EXPECT_FALSE(shapes[i].description.empty());
  }
}

TEST(Examples, an_unknown_name_throws_invalid_input_naming_the_known_shapes) {
  try {
    make_example("nope");
    FAIL() << "make_example(\"nope\") returned";
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("nope"), std::string::npos) << message;
    for (const ExpectedShape& shape : expected_shapes)
      EXPECT_NE(message.find(shape.name), std::string::npos) << message;
  }
}

TEST(Dome, is_a_hemisphere_of_20_m_span_on_the_ground) {
  const Mesh mesh = make_example("dome");
  const double tolerance_m = 1e-12;  // positions come straight from sin/cos
  for (int v = 0; v < mesh.V.rows(); ++v) {
    EXPECT_NEAR(mesh.V.row(v).norm(), 10.0, tolerance_m);
    EXPECT_GE(mesh.V(v, 2), 0.0);
  }
  const Topology topology = build_topology(mesh);
  for (int v : topology.boundary_loops.at(0)) EXPECT_EQ(mesh.V(v, 2), 0.0);
  EXPECT_EQ(topology.boundary_loops.at(0).size(), 48u);
}

TEST(Torus, encloses_close_to_the_analytic_volume) {
  // 2π²Rr² = 394.8 m³; the inscribed polyhedron of a 52 × 24 grid loses ~1.5 % of it.
  const double analytic_m3 = 2.0 * std::numbers::pi * std::numbers::pi * 5.0 * 2.0 * 2.0;
  EXPECT_NEAR(signed_volume(make_example("torus")), analytic_m3, 0.02 * analytic_m3);
  EXPECT_LT(signed_volume(make_example("torus")), analytic_m3);
}

TEST(AlgebraicPatches, follow_seed_section_h_240_points_40_on_the_boundary_lifted_exactly) {
  struct Patch {
    std::string name;
    double (*height)(double u, double v);
  };
  const Patch patches[] = {
      {"bump", [](double u, double v) { return 3.0 * std::exp(-4.0 * (u * u + v * v)); }},
      {"saddle", [](double u, double v) { return 2.0 + 2.0 * (u * u - v * v); }},
      {"wavy", [](double u, double v) { return 1.0 + std::sin(std::numbers::pi * u) * std::cos(std::numbers::pi * v); }},
      {"paraboloid", [](double u, double v) { return 2.5 * (u * u + v * v); }},
  };
  Eigen::MatrixX2d first_plan;
  for (const Patch& patch : patches) {
    const Mesh mesh = make_example(patch.name);
    ASSERT_EQ(mesh.V.rows(), 240);
    const Topology topology = build_topology(mesh);
    ASSERT_EQ(topology.boundary_loops.size(), 1u);
    EXPECT_EQ(topology.boundary_loops[0].size(), 40u);
    for (int v : topology.boundary_loops[0])
      EXPECT_NEAR(std::max(std::abs(mesh.V(v, 0)), std::abs(mesh.V(v, 1))), 5.0, 1e-12);
    for (int v = 0; v < mesh.V.rows(); ++v)
      EXPECT_NEAR(mesh.V(v, 2), patch.height(mesh.V(v, 0) / 5.0, mesh.V(v, 1) / 5.0), 1e-12);
    // A height field over a Delaunay plan: every face points up.
    for (int f = 0; f < mesh.F.rows(); ++f) {
      const Eigen::Matrix3d c = face_corners(mesh, f);
      EXPECT_GT((c.row(1) - c.row(0)).cross(c.row(2) - c.row(0)).z(), 0.0) << patch.name << " face " << f;
    }
    // All four share one plan, as in seed Fig. 33.
    if (first_plan.rows() == 0) first_plan = mesh.V.leftCols(2);
    else EXPECT_TRUE(first_plan == mesh.V.leftCols(2));
  }
}

}  // namespace
}  // namespace tessella
