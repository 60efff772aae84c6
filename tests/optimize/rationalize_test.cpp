#include "optimize/rationalize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/errors.h"
#include "examples/examples.h"
#include "optimize/internal/class_count_search.h"
#include "optimize/internal/surface_oracle.h"
#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

std::array<double, 3> sorted_lengths(const Eigen::Matrix3d& t) {
  std::array<double, 3> l{(t.row(1) - t.row(0)).norm(), (t.row(2) - t.row(1)).norm(), (t.row(0) - t.row(2)).norm()};
  std::sort(l.begin(), l.end());
  return l;
}

RationalizeResult rationalize_example(const std::string& name, double tolerance_fraction, int max_types) {
  const Mesh mesh = make_example(name);
  const Topology topology = build_topology(mesh);
  return rationalize(mesh, topology, {.tolerance = {tolerance_fraction, true}, .max_types = max_types});
}

TEST(Rationalize, membrane_meets_a_tenth_of_a_percent_with_few_classes) {
  const RationalizeResult r = rationalize_example("membrane", 0.001, 16);
  EXPECT_TRUE(r.met_tolerance);
  EXPECT_LE(r.max_joint_dev, r.tolerance_absolute);
  EXPECT_LE(r.class_types, 16);
  EXPECT_EQ(r.history.size(), static_cast<size_t>(r.iterations));
}

// Merging (the default): once ε is met, classes are removed one at a time while ε can be met
// again. It never needs more classes than growth alone, the returned panels meet ε, and
// result_iteration names the history entry they come from (later entries are failed attempts).
TEST(Rationalize, merging_classes_after_growth_meets_epsilon_with_no_more_classes) {
  const Mesh mesh = make_example("genus3");
  const Topology topology = build_topology(mesh);
  RationalizeOptions options{.tolerance = {0.002, true}};
  const RationalizeResult merged = rationalize(mesh, topology, options);
  options.merge_types = false;
  const RationalizeResult grown = rationalize(mesh, topology, options);
  ASSERT_TRUE(grown.met_tolerance);
  ASSERT_TRUE(merged.met_tolerance);
  // Growth adds a class wherever the worst joint stalls (10 here); most are not needed at the end.
  EXPECT_LT(merged.class_types, grown.class_types);
  const JointDeviations joints = joint_deviations(merged.panels, topology);
  EXPECT_LE(joints.max * (1 - 1e-12), merged.tolerance_absolute);
  EXPECT_NEAR(joints.max, merged.max_joint_dev, 1e-12 * merged.diagonal);
  ASSERT_GE(merged.result_iteration, 1);
  ASSERT_LE(merged.result_iteration, merged.iterations);
  const IterationStats& kept = merged.history[merged.result_iteration - 1];
  EXPECT_EQ(kept.types, merged.class_types);
  EXPECT_NEAR(kept.max_joint_dev, merged.max_joint_dev, 1e-12 * merged.diagonal);
  for (int i = merged.result_iteration; i < merged.iterations; ++i) {
    EXPECT_TRUE(merged.history[i].merging) << "iteration " << i + 1;  // failed attempts only
  }
  for (const IterationStats& s : grown.history) EXPECT_FALSE(s.merging);
  // Without merging the returned panels are those of the last iteration.
  EXPECT_EQ(grown.result_iteration, grown.iterations);
}

// A merge attempt that stalls within 1.5 ε goes on, once, with Lawson's weights (docs §3.2): only
// ever inside a merge attempt, and until the first such step the run is the unpolished one.
TEST(Rationalize, only_stalled_merge_attempts_are_polished_and_nothing_before_them_changes) {
  const Mesh mesh = make_example("membrane");
  const Topology topology = build_topology(mesh);
  const RationalizeOptions options{.tolerance = {0.001, true}};
  const RationalizeResult polished = rationalize(mesh, topology, options);
  const RationalizeResult plain =
      internal::class_count_search(mesh, topology, options, {.loop = {.polish_stalled_attempts = false}});
  ASSERT_TRUE(polished.met_tolerance);
  EXPECT_LE(polished.max_joint_dev, polished.tolerance_absolute);
  int first = -1, steps = 0;
  for (size_t i = 0; i < polished.history.size(); ++i) {
    if (!polished.history[i].polishing) continue;
    EXPECT_TRUE(polished.history[i].merging) << "iteration " << i + 1;
    if (first < 0) first = static_cast<int>(i);
    ++steps;
  }
  ASSERT_GT(steps, 0);
  for (const IterationStats& s : plain.history) EXPECT_FALSE(s.polishing);
  // The polished step changes the vertices after iteration `first`; every iterate up to it agrees.
  ASSERT_GT(static_cast<int>(plain.history.size()), first + 1);
  ASSERT_GT(static_cast<int>(polished.history.size()), first + 1);
  for (int i = 0; i <= first; ++i) {
    EXPECT_EQ(polished.history[i].types, plain.history[i].types) << "iteration " << i + 1;
    EXPECT_EQ(polished.history[i].max_joint_dev, plain.history[i].max_joint_dev) << "iteration " << i + 1;
  }
  EXPECT_NE(polished.history[first + 1].max_joint_dev, plain.history[first + 1].max_joint_dev);
}

// A larger merge budget continues the same attempts in the same order: never more classes, and
// the iterations up to the smaller budget's end are the same ones.
TEST(Rationalize, a_larger_merge_budget_never_ends_with_more_classes) {
  const Mesh mesh = make_example("dome");
  const Topology topology = build_topology(mesh);
  // Growth from one class (the dome's own classes would start the runs elsewhere, DesignClasses).
  RationalizeOptions options{.tolerance = {0.002, true}, .merge_budget = 1.0};
  options.start_from_design_classes = false;
  const RationalizeResult one = rationalize(mesh, topology, options);
  options.merge_budget = 3.0;
  const RationalizeResult three = rationalize(mesh, topology, options);
  ASSERT_TRUE(one.met_tolerance);
  ASSERT_TRUE(three.met_tolerance);
  EXPECT_LE(three.class_types, one.class_types);
  EXPECT_GE(three.iterations, one.iterations);
  for (int i = 0; i < one.result_iteration; ++i) {
    EXPECT_EQ(three.history[i].types, one.history[i].types) << "iteration " << i + 1;
    EXPECT_EQ(three.history[i].max_joint_dev, one.history[i].max_joint_dev) << "iteration " << i + 1;
  }
  EXPECT_THROW(rationalize(mesh, topology, {.merge_budget = -1.0}), InvalidInput);
}

TEST(Rationalize, keeps_topology_and_places_panels_exactly_congruent_to_their_type) {
  const Mesh mesh = make_example("membrane");
  const Topology topology = build_topology(mesh);
  const RationalizeResult r = rationalize(mesh, topology, {.tolerance = {0.001, true}, .max_types = 16});
  ASSERT_EQ(r.panels.surface.F, mesh.F);
  ASSERT_EQ(r.panels.surface.V.rows(), mesh.V.rows());
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const auto placed = sorted_lengths(panel_corner_rows(r.panels, f));
    const auto type = sorted_lengths(canonical_corners(r.panels.types[r.panels.type_of_face[f]]));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(placed[k], type[k], 1e-9 * type[k]);
  }
  // The reported maximum equals the one recomputed from the panels.
  EXPECT_NEAR(joint_deviations(r.panels, topology).max, r.max_joint_dev, 1e-12 * r.diagonal);
}

TEST(Rationalize, a_surface_of_congruent_shapes_converges_at_one_class_with_zero_deviation) {
  const Mesh grid = testing::square_grid(10, 8, 0.5);
  const Topology topology = build_topology(grid);
  const RationalizeResult r = rationalize(grid, topology, {.tolerance = {1e-9, true}, .max_types = 4});
  EXPECT_TRUE(r.met_tolerance);
  EXPECT_EQ(r.class_types, 1);
  EXPECT_LT(r.max_joint_dev, 1e-9 * r.diagonal);
  EXPECT_EQ(r.iterations, 1);
}

TEST(Rationalize, boundary_vertices_stay_within_the_reported_surface_deviation) {
  const Mesh mesh = make_example("hypar");
  const Topology topology = build_topology(mesh);
  const RationalizeResult r = rationalize(mesh, topology, {.tolerance = {0.001, true}, .max_types = 12});
  // Distance of each boundary vertex to the input surface (an upper bound on nothing else).
  internal::SurfaceOracle oracle(mesh, topology);
  for (int v = 0; v < mesh.V.rows(); ++v) {
    if (!topology.is_boundary_vertex(v)) continue;
    const Eigen::Vector3d p = r.panels.surface.V.row(v).transpose();
    EXPECT_LE((oracle.closest_point(p).point - p).norm(), r.surface_dev_max * (1 + 1e-9) + 1e-12);
  }
}

TEST(Rationalize, is_deterministic) {
  const RationalizeResult a = rationalize_example("dome", 0.002, 6);
  const RationalizeResult b = rationalize_example("dome", 0.002, 6);
  EXPECT_EQ(a.panels.surface.V, b.panels.surface.V);
  EXPECT_EQ(a.panels.panel_corners, b.panels.panel_corners);
  EXPECT_EQ(a.panels.type_of_face, b.panels.type_of_face);
  EXPECT_EQ(a.iterations, b.iterations);
}

// A stop request (the Python binding's KeyboardInterrupt) ends the run after the iteration it
// follows, with the same best iterate as a run capped there: stopping changes nothing before it.
TEST(Rationalize, a_stop_request_ends_the_run_with_the_best_iterate_so_far) {
  const Mesh mesh = make_example("dome");
  const Topology topology = build_topology(mesh);
  int seen = 0;
  RationalizeOptions options{.tolerance = {1e-6, true}};
  options.on_iteration = [&seen](const IterationStats&) { ++seen; };
  options.stop_requested = [&seen] { return seen >= 5; };
  const RationalizeResult stopped = rationalize(mesh, topology, options);
  const RationalizeResult capped = rationalize(mesh, topology, {.tolerance = {1e-6, true}, .max_iterations = 5});
  EXPECT_TRUE(stopped.stopped);
  EXPECT_FALSE(capped.stopped);
  EXPECT_EQ(stopped.iterations, 5);
  EXPECT_EQ(stopped.panels.panel_corners, capped.panels.panel_corners);
  EXPECT_EQ(stopped.result_iteration, capped.result_iteration);
  EXPECT_EQ(stopped.max_joint_dev, capped.max_joint_dev);
  ASSERT_FALSE(stopped.warnings.empty());
  EXPECT_NE(stopped.warnings.back().find("stopped on request after 5 iterations"), std::string::npos);
}

TEST(Rationalize, fixed_mode_never_adds_classes) {
  const Mesh mesh = make_example("dome");
  const Topology topology = build_topology(mesh);
  const RationalizeResult r = rationalize(
      mesh, topology, {.tolerance = {1e-6, true}, .mode = RationalizeMode::fixed, .types = 4, .max_iterations = 60});
  EXPECT_FALSE(r.met_tolerance);
  for (const IterationStats& s : r.history) EXPECT_EQ(s.types, 4);
}

TEST(Rationalize, custom_panels_stay_within_their_share_and_are_types_of_their_own) {
  const Mesh mesh = make_example("dome");
  const Topology topology = build_topology(mesh);
  const RationalizeResult r =
      rationalize(mesh, topology, {.tolerance = {0.001, true}, .max_types = 6, .max_iterations = 300, .custom_share = 0.05});
  // ε = 0.1 % is out of reach at 6 classes on the dome (README), so the budget gets used.
  EXPECT_GT(r.custom_panels, 0);
  EXPECT_LE(r.custom_panels, static_cast<int>(0.05 * mesh.F.rows()));
  EXPECT_EQ(static_cast<int>(r.panels.types.size()), r.class_types + r.custom_panels);
  EXPECT_LE(r.class_types, 6);
}

TEST(Rationalize, rejects_options_out_of_range) {
  const Mesh grid = testing::square_grid(2, 2, 1.0);
  const Topology topology = build_topology(grid);
  EXPECT_THROW(rationalize(grid, topology, {.types = 0}), std::invalid_argument);
  EXPECT_THROW(rationalize(grid, topology, {.types = 9}), std::invalid_argument);
  EXPECT_THROW(rationalize(grid, topology, {.types = 3, .max_types = 2}), std::invalid_argument);
  EXPECT_THROW(rationalize(grid, topology, {.tolerance = {-1, true}}), std::invalid_argument);
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

TEST(Rationalize, least_type_search_never_needs_more_classes_than_the_incremental_run) {
  const Mesh mesh = make_example("membrane");
  const Topology topology = build_topology(mesh);
  const RationalizeResult incremental = rationalize(mesh, topology, {.tolerance = {0.001, true}, .max_types = 16});
  const RationalizeResult least =
      rationalize(mesh, topology, {.tolerance = {0.001, true}, .max_types = 16, .minimize_types = true});
  ASSERT_TRUE(least.met_tolerance);
  EXPECT_LE(least.class_types, incremental.class_types);
  EXPECT_LE(least.max_joint_dev, least.tolerance_absolute);
  for (size_t i = 0; i < least.history.size(); ++i) EXPECT_EQ(least.history[i].iteration, static_cast<int>(i) + 1);
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

TEST(Rationalize, a_surface_tolerance_holds_every_vertex_and_corner_within_it_and_epsilon_is_still_met) {
  const Mesh mesh = make_example("membrane");
  const Topology topology = build_topology(mesh);
  const RationalizeResult loose = rationalize(mesh, topology, {.tolerance = {0.001, true}, .max_types = 32});
  const double bound = 0.25 * loose.surface_dev_max;
  RationalizeOptions options{.tolerance = {0.001, true}, .max_types = 32};
  options.surface_tolerance = {bound, false};
  const RationalizeResult held = rationalize(mesh, topology, options);
  ASSERT_TRUE(held.met_tolerance);
  EXPECT_TRUE(held.met_surface_tolerance);
  EXPECT_LE(held.surface_dev_max, bound);   // vertices and panel corners, measured exactly
  EXPECT_LE(held.boundary_dev_max, bound);  // boundary vertices to the input boundary curve
  EXPECT_LE(held.max_joint_dev, held.tolerance_absolute);
}

// A surface tolerance no panel corner can keep (0.1 mm against ε of a millimetre or more): the
// result says so, with the measured deviation and the tolerance in one unit, as the summary gives.
TEST(Rationalize, a_missed_surface_tolerance_is_a_warning_with_both_figures) {
  const Mesh mesh = make_example("membrane");
  RationalizeOptions options{.tolerance = {0.001, true}, .max_types = 8, .max_iterations = 20};
  options.surface_tolerance = {0.0001, false};
  const RationalizeResult r = rationalize(mesh, build_topology(mesh), options);
  ASSERT_FALSE(r.met_surface_tolerance);
  EXPECT_FALSE(r.met_tolerance);
  EXPECT_GT(r.surface_dev_max, 0.0001);
  char deviation[32];
  std::snprintf(deviation, sizeof deviation, "up to %.4g (", r.surface_dev_max);
  const auto warning = std::find_if(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.rfind("surface tolerance not met", 0) == 0;
  });
  ASSERT_NE(warning, r.warnings.end());
  EXPECT_NE(warning->find(deviation), std::string::npos) << *warning;
  EXPECT_NE(warning->find("tolerance 0.0001 ("), std::string::npos) << *warning;
  EXPECT_NE(warning->find("model units"), std::string::npos) << *warning;
}

}  // namespace
}  // namespace tessella
