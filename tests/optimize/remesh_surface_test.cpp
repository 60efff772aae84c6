// Remeshing the design surface for repetition (docs/design.md §3.8): a lattice in the flattening,
// nodes on the design, boundary and creases kept as edge lines.
#include "optimize/remesh_surface.h"

#include <cmath>

#include <Eigen/Geometry>
#include <cstring>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/errors.h"
#include "examples/examples.h"
#include "optimize/internal/boundary_corners.h"
#include "optimize/internal/design_classes.h"
#include "optimize/internal/design_symmetry.h"
#include "optimize/internal/surface_oracle.h"
#include "optimize/triangle_distance.h"
#include "tests/support/random_geometry.h"

namespace tessella {
namespace {

// A patch of the cylinder of radius r about the y axis, `around` facets over `arc` radians and
// `along` rows over length l: every quad of the grid is a flat rectangle, so the piecewise-flat
// surface develops exactly onto the plane.
Mesh cylinder_patch(double r, double arc, double l, int around, int along) {
  Mesh mesh;
  mesh.V.resize((around + 1) * (along + 1), 3);
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i <= around; ++i) {
      const double t = arc * (static_cast<double>(i) / around - 0.5);
      mesh.V.row(j * (around + 1) + i) << r * std::sin(t), l * j / along, r * std::cos(t);
    }
  mesh.F.resize(2 * around * along, 3);
  int f = 0;
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      const int a = j * (around + 1) + i, b = a + 1, c = a + around + 1, d = c + 1;
      mesh.F.row(f++) << a, d, b;  // outward (+z at the crown)
      mesh.F.row(f++) << a, c, d;
    }
  return mesh;
}

// Rigid distance of every lattice (non-strip) face to the first one: the spread of its shapes.
double lattice_shape_spread(const RemeshResult& r) {
  int first = -1;
  double worst = 0.0;
  for (int f = 0; f < r.mesh.F.rows(); ++f) {
    if (r.is_strip_face[f]) continue;
    if (first < 0) first = f;
    worst = std::max(worst, std::sqrt(triangle_distance(face_corners(r.mesh, first), face_corners(r.mesh, f)).squared_distance));
  }
  EXPECT_GE(first, 0) << "no lattice face";
  return worst;
}

int lattice_faces(const RemeshResult& r) {
  int n = 0;
  for (const char s : r.is_strip_face) n += !s;
  return n;
}

TEST(RemeshSurface, a_planes_lattice_triangles_are_all_one_shape_at_the_target_edge) {
  const Mesh plane = testing::square_grid(12, 8, 1.0);  // 12 m × 8 m
  const RemeshResult r = remesh_surface(plane, build_topology(plane), {.edge_length = 0.9});
  ASSERT_GT(lattice_faces(r), 60);
  EXPECT_LT(lattice_shape_spread(r), 1e-9 * 0.9);  // one interior type, to rounding
  EXPECT_NEAR(r.quality.edge_mean, 0.9, 0.05);     // the strip's edges differ a little
  EXPECT_NEAR(r.quality.min_angle_inside_deg, 60.0, 1e-6);
}

TEST(RemeshSurface, a_developable_cylinder_remeshes_isometrically_to_one_interior_shape) {
  const Mesh cylinder = cylinder_patch(8.0, 2.0, 12.0, 160, 12);  // 16 m of arc, facets of 0.1 m
  const RemeshResult r = remesh_surface(cylinder, build_topology(cylinder), {.edge_length = 1.0});
  ASSERT_GT(lattice_faces(r), 200);
  EXPECT_LT(r.area_ratio_p95 - r.area_ratio_p05, 1e-6);  // the flattening is an isometry
  // On the smooth cylinder every lattice triangle is congruent (its isometries move any one onto
  // any other); the facets' chords of 0.1 m over r = 8 m change a 1 m edge by at most ~r·(Δθ)²/8.
  EXPECT_LT(lattice_shape_spread(r), 2e-4);
}

TEST(RemeshSurface, boundary_nodes_lie_on_the_design_boundary_and_its_corners_are_nodes) {
  const Mesh membrane = make_example("membrane");
  const Topology topology = build_topology(membrane);
  const RemeshResult r = remesh_surface(membrane, topology, {.edge_length = 1.0});
  const double diagonal = bounding_box_diagonal(membrane);
  EXPECT_LT(r.quality.boundary_dev_max, 1e-9 * diagonal);
  const Topology layout = build_topology(r.mesh);
  ASSERT_EQ(layout.boundary_loops.size(), topology.boundary_loops.size());
  // A corner of the outline (a mast or anchor point) is a node of the new layout, exactly.
  const std::vector<int> corners = internal::boundary_corners(membrane, topology, 30.0);
  ASSERT_FALSE(corners.empty());
  for (const int v : corners) {
    double nearest = 1e300;
    for (int w = 0; w < r.mesh.V.rows(); ++w) nearest = std::min(nearest, (r.mesh.V.row(w) - membrane.V.row(v)).norm());
    EXPECT_EQ(nearest, 0.0) << "corner " << v;
  }
}

TEST(RemeshSurface, a_polygonal_boundary_is_reproduced_edge_for_edge) {
  const Mesh plane = testing::square_grid(10, 6, 1.0);
  const Topology topology = build_topology(plane);
  const RemeshResult r = remesh_surface(plane, topology, {.edge_length = 0.8});
  const Topology layout = build_topology(r.mesh);
  const internal::SurfaceOracle design(plane, topology);
  const double diagonal = bounding_box_diagonal(plane);
  for (int e = 0; e < layout.edge_count(); ++e) {
    if (!layout.is_boundary_edge(e)) continue;
    const Eigen::Vector3d mid = 0.5 * (r.mesh.V.row(layout.edges(e, 0)) + r.mesh.V.row(layout.edges(e, 1))).transpose();
    EXPECT_LT(design.boundary_distance(mid), 1e-9 * diagonal);
  }
  for (const Eigen::Vector3d& corner : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, 6, 0),
                                       Eigen::Vector3d(10, 6, 0)}) {
    double nearest = 1e300;
    for (int v = 0; v < r.mesh.V.rows(); ++v) nearest = std::min(nearest, (r.mesh.V.row(v).transpose() - corner).norm());
    EXPECT_LT(nearest, 1e-9 * diagonal);
  }
}

TEST(RemeshSurface, a_crease_is_kept_as_a_line_of_edges) {
  Mesh plate = testing::square_grid(12, 8, 1.0);
  for (int v = 0; v < plate.V.rows(); ++v) plate.V(v, 2) = -0.8 * std::abs(plate.V(v, 0) - 6.0);  // a ridge at x = 6
  const Topology topology = build_topology(plate);
  const RemeshResult r = remesh_surface(plate, topology, {.edge_length = 0.9});
  const double diagonal = bounding_box_diagonal(plate);
  // The ridge (x = 6, z = 0, 0 ≤ y ≤ 8) is covered by edges of the layout, end to end.
  const Topology layout = build_topology(r.mesh);
  double covered = 0.0;
  for (int e = 0; e < layout.edge_count(); ++e) {
    const Eigen::Vector3d a = r.mesh.V.row(layout.edges(e, 0)), b = r.mesh.V.row(layout.edges(e, 1));
    const auto on_ridge = [&](const Eigen::Vector3d& p) {
      return std::abs(p.x() - 6.0) < 1e-9 * diagonal && std::abs(p.z()) < 1e-9 * diagonal;
    };
    if (on_ridge(a) && on_ridge(b)) covered += (b - a).norm();
  }
  EXPECT_NEAR(covered, 8.0, 1e-9 * diagonal);
  // No panel straddles the ridge: each lies on one side of it.
  for (int f = 0; f < r.mesh.F.rows(); ++f) {
    double low = 1e300, high = -1e300;
    for (int k = 0; k < 3; ++k) low = std::min(low, r.mesh.V(r.mesh.F(f, k), 0)), high = std::max(high, r.mesh.V(r.mesh.F(f, k), 0));
    EXPECT_FALSE(low < 6.0 - 1e-9 && high > 6.0 + 1e-9) << "face " << f;
  }
}

TEST(RemeshSurface, every_panel_faces_the_way_the_design_faces) {
  for (const std::string name : {"membrane", "dome", "hypar"}) {
    const Mesh design = make_example(name);
    const Topology topology = build_topology(design);
    const double edge = 0.04 * bounding_box_diagonal(design);
    const RemeshResult r = remesh_surface(design, topology, {.edge_length = edge});
    const internal::SurfaceOracle oracle(design, topology);
    int against = 0;
    for (int f = 0; f < r.mesh.F.rows(); ++f) {
      const Eigen::Matrix3d c = face_corners(r.mesh, f);
      const Eigen::Vector3d n = (c.row(1) - c.row(0)).cross(c.row(2) - c.row(0)).transpose();
      against += n.dot(oracle.closest_point(c.colwise().mean().transpose()).normal) <= 0.0;
    }
    EXPECT_EQ(against, 0) << name;
  }
}

TEST(RemeshSurface, nodes_lie_on_the_design_surface) {
  const Mesh design = make_example("membrane");
  const Topology topology = build_topology(design);
  const RemeshResult r = remesh_surface(design, topology, {.edge_length = 1.0});
  const internal::SurfaceOracle oracle(design, topology);
  const std::vector<double> d = oracle.distances(r.mesh.V);
  EXPECT_LT(*std::max_element(d.begin(), d.end()), 1e-9 * bounding_box_diagonal(design));
}

TEST(RemeshSurface, the_layout_is_the_same_bytes_on_every_rerun_and_thread_count) {
  const Mesh design = make_example("membrane");
  const Topology topology = build_topology(design);
  const RemeshResult one = remesh_surface(design, topology, {.edge_length = 1.0});
  RemeshResult serial;
  {
    const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    serial = remesh_surface(design, topology, {.edge_length = 1.0});
  }
  ASSERT_EQ(one.mesh.V.rows(), serial.mesh.V.rows());
  ASSERT_EQ(one.mesh.F.rows(), serial.mesh.F.rows());
  EXPECT_TRUE((one.mesh.F.array() == serial.mesh.F.array()).all());
  EXPECT_EQ(std::memcmp(one.mesh.V.data(), serial.mesh.V.data(), sizeof(double) * one.mesh.V.size()), 0);
  EXPECT_EQ(one.direction_deg, serial.direction_deg);
}

TEST(RemeshSurface, a_given_direction_is_the_only_one_tried) {
  const Mesh plane = testing::square_grid(10, 6, 1.0);
  const RemeshResult r = remesh_surface(plane, build_topology(plane), {.edge_length = 0.8, .direction_deg = 25.0, .offsets = 2, .use_symmetry = false});
  ASSERT_EQ(r.candidates.size(), 2u);  // a plane's flattening is exact: no other is tried
  for (const LayoutCandidate& c : r.candidates) EXPECT_EQ(c.direction_deg, 25.0);
  EXPECT_EQ(r.direction_deg, 25.0);
}

TEST(RemeshSurface, an_edge_larger_than_the_shape_or_too_small_for_max_faces_is_refused) {
  const Mesh plane = testing::square_grid(10, 6, 1.0);
  const Topology topology = build_topology(plane);
  EXPECT_THROW(remesh_surface(plane, topology, {.edge_length = 20.0}), InvalidInput);
  EXPECT_THROW(remesh_surface(plane, topology, {.edge_length = 0.0}), InvalidInput);
  EXPECT_THROW(remesh_surface(plane, topology, {.edge_length = 0.01, .max_faces = 10000}), InvalidInput);
}

TEST(RemeshSurface, a_closed_surface_or_one_with_handles_is_refused) {
  const Mesh torus = make_example("torus");
  EXPECT_THROW(remesh_surface(torus, build_topology(torus), {.edge_length = 1.0}), InvalidInput);
}

}  // namespace
}  // namespace tessella

namespace tessella {
namespace {

// The built-in dome is a ring disk of `sides` sectors: it turns onto itself by 360°/sides.
TEST(RemeshSurface, a_symmetric_design_is_laid_out_on_one_wedge_and_turned_round_so_every_panel_repeats) {
  const Mesh dome = make_example("dome");
  const Topology topology = build_topology(dome);
  const RemeshResult r = remesh_surface(dome, topology, {.edge_length = 1.6});
  ASSERT_GE(r.symmetry_order, 2);
  const double diagonal = bounding_box_diagonal(dome);
  // The turn maps the layout onto itself: every turned node is a node, so every turned panel is a
  // panel and each shape occurs a multiple of `order` times.
  const Eigen::Vector3d centre = dome.V.colwise().mean().transpose();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(2.0 * M_PI / r.symmetry_order, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  int unmatched = 0;
  for (int v = 0; v < r.mesh.V.rows(); ++v) {
    const Eigen::Vector3d p = centre + turn * (r.mesh.V.row(v).transpose() - centre);
    double nearest = 1e300;
    for (int w = 0; w < r.mesh.V.rows(); ++w) nearest = std::min(nearest, (r.mesh.V.row(w).transpose() - p).norm());
    unmatched += nearest > 1e-6 * diagonal;
  }
  EXPECT_EQ(unmatched, 0);
  EXPECT_EQ(r.mesh.F.rows() % r.symmetry_order, 0);
  const internal::SurfaceOracle oracle(dome, topology);
  const std::vector<double> d = oracle.distances(r.mesh.V);
  EXPECT_LT(*std::max_element(d.begin(), d.end()), 1e-9 * diagonal);  // still on the design
  EXPECT_EQ(build_topology(r.mesh).boundary_loops.size(), 1u);          // the wedges meet: one piece, one boundary
  // The dome is mirror symmetric too: the layout is laid on half a wedge and reflected.
  EXPECT_TRUE(r.mirror_symmetric);
  EXPECT_EQ(r.mesh.F.rows() % (2 * r.symmetry_order), 0);
}

TEST(RemeshSurface, symmetry_can_be_turned_off) {
  const Mesh dome = make_example("dome");
  const RemeshResult r = remesh_surface(dome, build_topology(dome), {.edge_length = 1.6, .use_symmetry = false});
  EXPECT_EQ(r.symmetry_order, 1);
}

// A vault of `bays` equal bays along x: a barrel of rise `rise` across its width, undulating
// `wave` along it once per bay and sloping `tilt` across (no half-turn, no mirror along y), so
// that it is doubly curved (no flattening lifts one lattice to one shape) and moves onto itself
// by one bay. Its grid repeats per bay, its ends are straight across.
Mesh vault_in_bays(int bays, double bay_length, double width, double rise, double wave, double tilt) {
  const int per_bay = 12, across = 16;
  Mesh mesh = testing::square_grid(bays * per_bay, across, 1.0);
  for (int v = 0; v < mesh.V.rows(); ++v) {
    const double x = mesh.V(v, 0) * bay_length / per_bay, s = mesh.V(v, 1) / across - 0.5;
    mesh.V.row(v) << x, s * width, rise * (1.0 - 4.0 * s * s) + wave * std::cos(2.0 * M_PI * x / bay_length) + tilt * s;
  }
  return mesh;
}

TEST(RemeshSurface, a_vault_of_equal_bays_is_laid_out_on_one_bay_and_moved_on_so_every_panel_repeats) {
  const int bays = 8;
  const double bay = 6.0;
  const Mesh vault = vault_in_bays(bays, bay, 8.0, 2.0, 0.6, 1.0);
  const Topology topology = build_topology(vault);
  const RemeshResult r = remesh_surface(vault, topology, {.edge_length = 1.0});
  ASSERT_EQ(r.bays, bays) << (r.warnings.empty() ? "" : r.warnings.front());
  EXPECT_EQ(r.symmetry_order, 1);
  const double diagonal = bounding_box_diagonal(vault);
  // Moved on by a bay, every node short of the last bay is a node: each moved panel is a panel.
  int unmatched = 0, moved = 0;
  for (int v = 0; v < r.mesh.V.rows(); ++v) {
    if (r.mesh.V(v, 0) > (bays - 1) * bay + 1e-9 * diagonal) continue;
    const Eigen::Vector3d p = r.mesh.V.row(v).transpose() + Eigen::Vector3d(bay, 0.0, 0.0);
    double nearest = 1e300;
    for (int w = 0; w < r.mesh.V.rows(); ++w) nearest = std::min(nearest, (r.mesh.V.row(w).transpose() - p).norm());
    unmatched += nearest > 1e-6 * diagonal;
    ++moved;
  }
  EXPECT_GT(moved, 0);
  EXPECT_EQ(unmatched, 0);
  EXPECT_EQ(r.mesh.F.rows() % bays, 0);
  // Every shape comes back once per bay at least.
  EXPECT_LE(internal::distinct_shape_count(r.mesh, 1e-6 * diagonal), r.mesh.F.rows() / bays);
  const internal::SurfaceOracle oracle(vault, topology);
  const std::vector<double> d = oracle.distances(r.mesh.V);
  EXPECT_LT(*std::max_element(d.begin(), d.end()), 1e-9 * diagonal);  // on the design
  EXPECT_EQ(build_topology(r.mesh).boundary_loops.size(), 1u);          // the bays meet: one piece
  EXPECT_EQ(remesh_surface(vault, topology, {.edge_length = 1.0, .use_symmetry = false}).bays, 0);
}

// A developable vault (a cylinder) moves onto itself by any bay, but its lattice lifts to one shape
// laid out whole: bays would only add their cuts' strips.
TEST(RemeshSurface, a_developable_vault_is_not_laid_out_by_bays) {
  // A lopsided section (no turn maps it onto itself) drawn out along y: developable.
  Mesh vault = cylinder_patch(6.0, 2.0, 40.0, 16, 40);
  for (int v = 0; v < vault.V.rows(); ++v) vault.V(v, 2) += 0.05 * std::pow(vault.V(v, 0), 3);
  const Topology topology = build_topology(vault);
  ASSERT_GE(internal::find_bay_symmetry(vault, topology, 1e-5 * bounding_box_diagonal(vault), 32, 3.0).bays, 6);
  const RemeshResult r = remesh_surface(vault, topology, {.edge_length = 1.0});
  EXPECT_EQ(r.symmetry_order, 1);
  EXPECT_EQ(r.bays, 0);
}

// Fewer than six bays: the loop would not start from their repeated classes, and their cuts' strips
// cost more classes than the repetition saves (remesh_surface.cpp, min_bays).
TEST(RemeshSurface, a_vault_of_few_bays_is_laid_out_whole) {
  const Mesh vault = vault_in_bays(4, 6.0, 8.0, 2.0, 0.6, 1.0);
  const Topology topology = build_topology(vault);
  ASSERT_EQ(internal::find_bay_symmetry(vault, topology, 1e-5 * bounding_box_diagonal(vault), 32, 3.0).bays, 4);
  EXPECT_EQ(remesh_surface(vault, topology, {.edge_length = 1.0}).bays, 0);
}

}  // namespace
}  // namespace tessella
