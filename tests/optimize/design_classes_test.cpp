// Starting from the design's own congruence classes (RationalizeOptions::start_from_design_classes):
// a design whose triangles repeat is found to repeat, the unmoved classes meet ε on every joint,
// and rationalize never returns more classes than the unmoved input already needed.
#include "optimize/internal/design_classes.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "examples/examples.h"
#include "optimize/internal/class_count_search.h"
#include "optimize/place_panels.h"
#include "optimize/rationalize.h"

namespace tessella {
namespace {

using internal::cluster_unmoved_to_tolerance;
using internal::distinct_shape_count;

// A ring of `sectors` copies of one strip of triangles about the z axis: every triangle of a strip
// repeats `sectors` times (rigid rotations), so the mesh holds at most 2 × rows shapes.
Mesh rotational_shell(int sectors, int rows) {
  Mesh mesh;
  mesh.V.resize(sectors * (rows + 1), 3);
  for (int r = 0; r <= rows; ++r) {
    const double radius = 10.0 - 0.6 * r, height = 0.5 * r + 0.04 * r * r;
    for (int s = 0; s < sectors; ++s) {
      const double angle = 2.0 * M_PI * (s + 0.5 * (r % 2)) / sectors;
      mesh.V.row(r * sectors + s) << radius * std::cos(angle), radius * std::sin(angle), height;
    }
  }
  mesh.F.resize(2 * sectors * rows, 3);
  int f = 0;
  for (int r = 0; r < rows; ++r)
    for (int s = 0; s < sectors; ++s) {
      const int a = r * sectors + s, b = r * sectors + (s + 1) % sectors;
      const int c = (r + 1) * sectors + s, d = (r + 1) * sectors + (s + 1) % sectors;
      if (r % 2 == 0) mesh.F.row(f++) << a, b, c, mesh.F.row(f++) << b, d, c;
      else mesh.F.row(f++) << a, d, c, mesh.F.row(f++) << a, b, d;
    }
  return mesh;
}

TEST(DesignClasses, a_rotationally_repeated_shell_has_as_many_shapes_as_one_strip) {
  const Mesh shell = rotational_shell(24, 6);
  // Each row has at most two shapes (the up and the down triangle), repeated 24 times.
  EXPECT_LE(distinct_shape_count(shell, 1e-4), 2 * 6);
  EXPECT_GE(distinct_shape_count(shell, 1e-4), 6);
  // Jittered by up to 1 cm, no two triangles share a cell of 0.1 mm any more.
  Mesh jittered = shell;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (int v = 0; v < jittered.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) jittered.V(v, k) += jitter(rng);
  EXPECT_GT(distinct_shape_count(jittered, 1e-4), 0.95 * shell.F.rows());
}

TEST(DesignClasses, the_unmoved_classes_meet_epsilon_on_every_joint_with_at_most_the_distinct_shapes) {
  const Mesh shell = rotational_shell(24, 6);
  const Topology topology = build_topology(shell);
  CongruenceClasses classes;
  const double epsilon = 1e-6;  // far below any difference between rows: only exact repeats share a class
  const int count = cluster_unmoved_to_tolerance(classes, shell, topology, epsilon, 100);
  ASSERT_GT(count, 0);
  EXPECT_LE(count, distinct_shape_count(shell, 1e-4));
  EXPECT_EQ(classes.type_count(), count);
  EXPECT_LE(joint_deviations(place_panels(shell, classes), topology).max, epsilon);
  // With too few classes allowed it reports failure instead of a result.
  CongruenceClasses few;
  EXPECT_EQ(cluster_unmoved_to_tolerance(few, shell, topology, epsilon, 2), 0);
}

// The built-in dome repeats each ring's triangles all the way round: the loop grown from one class
// moved it and did not meet 3 mm within its class cap (142 classes); from its own classes it does,
// and growth from k-means starts below that count (SearchTuning::starts_below_design) may do with fewer.
TEST(DesignClasses, rationalize_returns_no_more_classes_than_the_unmoved_design_needed) {
  const Mesh dome = make_example("dome");
  const Topology topology = build_topology(dome);
  RationalizeOptions options{.tolerance = {0.003, false}, .max_types = 144};
  options.surface_tolerance = {0.05, false};
  const RationalizeResult merged =
      internal::class_count_search(dome, topology, options, {.loop = {}, .starts_below_design = false});
  ASSERT_TRUE(merged.met_tolerance);
  ASSERT_GT(merged.design_classes, 0);
  EXPECT_LE(merged.class_types, merged.design_classes);
  EXPECT_EQ(merged.start_classes, 0);
  // The restarts below the design's count keep a run only when it meets both tolerances with
  // fewer classes: never more than the design path alone, and the winner's start is recorded.
  const RationalizeResult r = rationalize(dome, topology, options);
  ASSERT_TRUE(r.met_tolerance);
  EXPECT_LE(r.class_types, merged.class_types);
  EXPECT_LE(r.max_joint_dev, 0.003);
  EXPECT_LE(r.surface_dev_max, 0.05);
  if (r.class_types < merged.class_types) {
    EXPECT_GT(r.start_classes, 1);
    EXPECT_LT(r.start_classes, merged.design_classes);
    EXPECT_EQ(r.design_classes, 0);
  } else {
    EXPECT_EQ(r.start_classes, 0);
  }
  RationalizeOptions grown = options;
  grown.start_from_design_classes = false;
  const RationalizeResult g = rationalize(dome, topology, grown);
  EXPECT_EQ(g.design_classes, 0);
  EXPECT_TRUE(!g.met_tolerance || g.class_types >= r.class_types) << g.class_types << " vs " << r.class_types;
}

// A design with no repetition takes the loop from one class, byte for byte as without the option.
TEST(DesignClasses, a_design_without_repetition_runs_the_loop_from_one_class_unchanged) {
  const Mesh bump = make_example("bump");
  const Topology topology = build_topology(bump);
  RationalizeOptions options{.tolerance = {0.0005, true}, .max_types = 100};
  const RationalizeResult with = rationalize(bump, topology, options);
  options.start_from_design_classes = false;
  const RationalizeResult without = rationalize(bump, topology, options);
  EXPECT_EQ(with.design_classes, 0);
  EXPECT_EQ(with.iterations, without.iterations);
  EXPECT_EQ(with.panels.surface.V, without.panels.surface.V);
}

}  // namespace
}  // namespace tessella
