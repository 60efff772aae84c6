// A new layout rationalized held to the design it was laid on (HeldDesign, docs/design.md §3.8):
// the surface tolerance bounds nodes and panel corners against the design itself, not against the
// layout's flat faces, which sag off the design between their corners.
#include <algorithm>

#include <gtest/gtest.h>

#include "core/topology.h"
#include "examples/examples.h"
#include "optimize/internal/surface_oracle.h"
#include "optimize/layout_quality.h"
#include "optimize/rationalize.h"
#include "optimize/remesh_surface.h"

namespace tessella {
namespace {

struct LaidOut {
  Mesh design;
  Topology design_topology;
  RemeshResult layout;
  Topology layout_topology;
};

// The built-in dome laid out anew with panels of 1/8 of its diagonal: coarse, so that the flat
// panels sag well off the dome between their corners.
LaidOut coarse_dome_layout() {
  LaidOut d;
  d.design = make_example("dome");
  d.design_topology = build_topology(d.design);
  d.layout = remesh_surface(d.design, d.design_topology,
                            {.edge_length = bounding_box_diagonal(d.design) / 8, .offsets = 1, .use_symmetry = false});
  d.layout_topology = build_topology(d.layout.mesh);
  return d;
}

// Every node and placed panel corner of a result.
Eigen::MatrixX3d nodes_and_corners(const Panelization& p) {
  Eigen::MatrixX3d points(p.surface.V.rows() + 3 * p.panel_corners.rows(), 3);
  points.topRows(p.surface.V.rows()) = p.surface.V;
  for (int f = 0; f < p.panel_corners.rows(); ++f)
    for (int k = 0; k < 3; ++k) points.row(p.surface.V.rows() + 3 * f + k) = p.panel_corners.block<1, 3>(f, 3 * k);
  return points;
}

TEST(HeldDesign, the_surface_tolerance_bounds_nodes_and_corners_against_the_design_not_the_layout) {
  const LaidOut d = coarse_dome_layout();
  const double diagonal = bounding_box_diagonal(d.design);
  const double sag = d.layout.quality.surface_dev_max;
  ASSERT_GT(sag, 0.004 * diagonal);  // the faces sag more than the tolerance below
  // A tolerance under the layout's sag: nodes start on the design, so it can be met.
  RationalizeOptions options{.tolerance = {0.002, true}, .max_types = 60};
  options.surface_tolerance = {0.003, true};
  const RationalizeResult r =
      rationalize(d.layout.mesh, d.layout_topology, options, HeldDesign{d.design, d.design_topology});
  ASSERT_EQ(r.panels.surface.F.rows(), d.layout.mesh.F.rows());
  EXPECT_TRUE((r.panels.surface.F.array() == d.layout.mesh.F.array()).all());  // the layout's faces, in its order
  // The result's figure is the exact distance to the design of every node and corner.
  const double to_design = max_distance_to_surface(nodes_and_corners(r.panels), d.design, d.design_topology);
  EXPECT_NEAR(r.surface_dev_max, to_design, 1e-9 * diagonal);
  EXPECT_TRUE(r.met_surface_tolerance) << "surface dev " << r.surface_dev_max << " for " << r.surface_tolerance_absolute;
  EXPECT_LE(r.surface_dev_max, 0.003 * diagonal * (1 + 1e-9));
  // Boundary nodes within the tolerance of the design's boundary, corners where they were.
  const internal::SurfaceOracle design(d.design, d.design_topology);
  double boundary = 0.0;
  for (int v = 0; v < d.layout.mesh.V.rows(); ++v)
    if (d.layout_topology.is_boundary_vertex(v))
      boundary = std::max(boundary, design.boundary_distance(r.panels.surface.V.row(v).transpose()));
  EXPECT_NEAR(r.boundary_dev_max, boundary, 1e-9 * diagonal);
  EXPECT_LE(boundary, 0.003 * diagonal * (1 + 1e-9));
  EXPECT_TRUE(r.met_joint_tolerance) << r.max_joint_dev / diagonal;
}

TEST(HeldDesign, a_held_run_is_the_same_bytes_on_a_rerun) {
  const LaidOut d = coarse_dome_layout();
  RationalizeOptions options{.tolerance = {0.004, true}, .max_types = 30};
  options.surface_tolerance = {0.004, true};
  const HeldDesign held{d.design, d.design_topology};
  const RationalizeResult a = rationalize(d.layout.mesh, d.layout_topology, options, held);
  const RationalizeResult b = rationalize(d.layout.mesh, d.layout_topology, options, held);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_TRUE(a.panels.surface.V == b.panels.surface.V);
  EXPECT_TRUE(a.panels.panel_corners == b.panels.panel_corners);
}

}  // namespace
}  // namespace tessella
