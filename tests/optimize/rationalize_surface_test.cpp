// The surface tolerance of the rationalize loop (RationalizeOptions::surface_tolerance) and its
// Anderson acceleration, on the built-in shapes: the bound is met or the result says so, boundary
// vertices stay within it of the input boundary, the boundary's corners stay put.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "examples/examples.h"
#include "optimize/internal/surface_oracle.h"
#include "optimize/rationalize.h"
#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

// ε 0.05 % and a surface tolerance of 0.1 % of the diagonal (16 mm and 32 mm on the 32 m
// membrane): tight enough that the free loop would leave it on most shapes (README), loose enough
// to run in a second each.
RationalizeOptions held_options() {
  RationalizeOptions options{.tolerance = {0.0005, true}, .max_types = 200};
  options.surface_tolerance = {0.001, true};
  return options;
}

class SurfaceToleranceOnExample : public ::testing::TestWithParam<const char*> {};

TEST_P(SurfaceToleranceOnExample, is_honoured_or_the_result_says_it_is_not) {
  const Mesh mesh = make_example(GetParam());
  const Topology topology = build_topology(mesh);
  const RationalizeResult r = rationalize(mesh, topology, held_options());
  const double bound = r.surface_tolerance_absolute;
  ASSERT_NEAR(bound, 0.001 * r.diagonal, 1e-12 * r.diagonal);
  // Exact distances of every vertex and panel corner (not the loop's own bound): met means within.
  if (r.met_surface_tolerance) {
    EXPECT_LE(r.surface_dev_max, bound);
    EXPECT_LE(r.boundary_dev_max, bound);
  } else {
    EXPECT_FALSE(r.met_tolerance);
  }
  EXPECT_TRUE(r.met_surface_tolerance) << GetParam() << ": surface dev " << r.surface_dev_max << " for " << bound;
  EXPECT_EQ(r.met_tolerance, r.met_joint_tolerance && r.met_surface_tolerance);
  std::vector<int> members(r.panels.types.size(), 0);
  for (int type : r.panels.type_of_face) ++members[type];
  for (size_t t = 0; t < members.size(); ++t) EXPECT_GT(members[t], 0) << "type " << t << " holds no panel";
  ASSERT_EQ(r.vertex_surface_dev.size(), static_cast<size_t>(mesh.V.rows()));
  EXPECT_LE(*std::max_element(r.vertex_surface_dev.begin(), r.vertex_surface_dev.end()), r.surface_dev_max);
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, SurfaceToleranceOnExample,
                         ::testing::Values("dome", "barrel-vault", "membrane", "hypar", "bump", "saddle", "wavy",
                                           "paraboloid"));

TEST(RationalizeSurface, the_corners_of_the_boundary_stay_where_they_are) {
  const Mesh mesh = make_example("hypar");  // a square outline: four corners
  const Topology topology = build_topology(mesh);
  const RationalizeResult r = rationalize(mesh, topology, held_options());
  ASSERT_TRUE(r.met_tolerance);
  int corners = 0;
  for (const std::vector<int>& loop : topology.boundary_loops)
    for (size_t i = 0; i < loop.size(); ++i) {
      const Eigen::RowVector3d before = mesh.V.row(loop[(i + loop.size() - 1) % loop.size()]);
      const Eigen::RowVector3d here = mesh.V.row(loop[i]), after = mesh.V.row(loop[(i + 1) % loop.size()]);
      if ((here - before).normalized().dot((after - here).normalized()) > 0.5) continue;  // turns < 60°
      ++corners;
      // Pinned by a stiff spring (κ = 10⁴ against a Laplacian of ~4) and put back after each step.
      EXPECT_LE((r.panels.surface.V.row(loop[i]) - here).norm(), 1e-9 * r.diagonal) << loop[i];
    }
  EXPECT_EQ(corners, 4);
}

// The shapes the loops are compared on; under the sanitizers (ten times slower) the dome, the
// slowest by far, is left to the Release build.
#ifdef TESSELLA_SANITIZED_BUILD
const std::vector<const char*> kComparedShapes = {"hypar", "saddle"};
#else
const std::vector<const char*> kComparedShapes = {"dome", "hypar", "saddle"};
#endif

TEST(RationalizeSurface, the_accelerated_loop_meets_epsilon_wherever_the_plain_loop_does) {
  for (const char* name : kComparedShapes) {
    const Mesh mesh = make_example(name);
    const Topology topology = build_topology(mesh);
    const RationalizeResult slow = rationalize(mesh, topology, held_options());
    RationalizeOptions accelerated = held_options();
    accelerated.accelerate = true;
    const RationalizeResult fast = rationalize(mesh, topology, accelerated);
    if (slow.met_joint_tolerance) { EXPECT_TRUE(fast.met_joint_tolerance) << name; }
    if (fast.met_joint_tolerance) { EXPECT_LE(fast.max_joint_dev, fast.tolerance_absolute) << name; }
    // …and when neither meets ε, the accelerated loop does not end worse.
    if (!slow.met_joint_tolerance && !fast.met_joint_tolerance) { EXPECT_LE(fast.max_joint_dev, slow.max_joint_dev) << name; }
    // The surface is the result's own verdict either way (an extrapolated step may fold a face).
    EXPECT_EQ(fast.met_tolerance, fast.met_joint_tolerance && fast.met_surface_tolerance) << name;
    if (fast.folded_faces > 0) { EXPECT_FALSE(fast.met_surface_tolerance) << name; }
  }
}

TEST(RationalizeSurface, a_held_run_is_deterministic) {
  const Mesh mesh = make_example("dome");
  const Topology topology = build_topology(mesh);
  const RationalizeResult a = rationalize(mesh, topology, held_options());
  const RationalizeResult b = rationalize(mesh, topology, held_options());
  EXPECT_EQ(a.panels.surface.V, b.panels.surface.V);
  EXPECT_EQ(a.panels.panel_corners, b.panels.panel_corners);
  EXPECT_EQ(a.iterations, b.iterations);
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

// A folded plate (a ridge along x = 4, normals 90° apart) whose vertices are jittered within the
// planes: the ridge is a line of the design, held like the boundary.
TEST(RationalizeSurface, a_crease_stays_on_its_line_and_no_face_turns_over) {
  Mesh plate = testing::square_grid(8, 8, 1.0);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int v = 0; v < plate.V.rows(); ++v) {
    const bool on_ridge = plate.V(v, 0) == 4.0, on_boundary = plate.V(v, 0) == 0 || plate.V(v, 0) == 8 ||
                                                               plate.V(v, 1) == 0 || plate.V(v, 1) == 8;
    if (!on_ridge && !on_boundary) plate.V(v, 0) += jitter(random);
    if (!on_boundary) plate.V(v, 1) += jitter(random);
    plate.V(v, 2) = -std::abs(plate.V(v, 0) - 4.0);
  }
  const Topology topology = build_topology(plate);
  RationalizeOptions options{.tolerance = {0.002, true}, .max_types = 100};
  options.surface_tolerance = {0.005, true};
  const RationalizeResult r = rationalize(plate, topology, options);
  EXPECT_TRUE(r.met_tolerance) << r.max_joint_dev << " " << r.surface_dev_max;
  EXPECT_EQ(r.folded_faces, 0);
  const double bound = r.surface_tolerance_absolute;
  for (int v = 0; v < plate.V.rows(); ++v) {
    if (plate.V(v, 0) != 4.0) continue;
    const Eigen::RowVector3d p = r.panels.surface.V.row(v);
    // Distance to the ridge line x = 4, z = 0.
    EXPECT_LE(std::hypot(p.x() - 4.0, p.z()), bound) << v;
  }
}

}  // namespace
}  // namespace tessella
