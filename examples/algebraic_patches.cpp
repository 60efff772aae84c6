#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "core/errors.h"
#include "examples/examples.h"
#include "examples/internal/shape_builders.h"

namespace tessella::examples_internal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;

constexpr double half_side_m = 5.0;   // the patches cover a 10 m × 10 m square
constexpr int interior_points = 200;  // seed Chapter IV §H: 200 interior and 40 boundary vertices
constexpr int boundary_points = 40;

// The plan points of seed §H: 40 boundary points evenly spaced around the square (10 per side,
// corners included) and 200 interior points drawn uniformly at random, as the seed samples them
// (no clearance: the Delaunay triangulation keeps the needles and slivers such sampling makes, which
// is what the seed's skew fairing starts from). Interior points stay inside 99.9 % of the half side
// so that none lands on a side.
std::vector<Eigen::Vector2d> plan_points(unsigned seed) {
  std::vector<Eigen::Vector2d> points;
  const int per_side = boundary_points / 4;
  const std::array<Eigen::Vector2d, 4> corners = {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1),
                                                  Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)};
  for (int side = 0; side < 4; ++side)
    for (int t = 0; t < per_side; ++t) {
      const double s = static_cast<double>(t) / per_side;
      points.push_back(half_side_m * ((1.0 - s) * corners[side] + s * corners[(side + 1) % 4]));
    }
  const double reach_m = 0.999 * half_side_m;
  std::mt19937_64 generator(seed);
  while (static_cast<int>(points.size()) < boundary_points + interior_points) {
    const double x = reach_m * (2.0 * uniform01(generator) - 1.0);
    const double y = reach_m * (2.0 * uniform01(generator) - 1.0);
    points.emplace_back(x, y);
  }
  return points;
}

// Delaunay triangulation of the plan points lifted to z = height(u, v), u = x/a, v = y/a ∈ [−1, 1];
// the heights are offset so that every patch stands on z = 0.
// CGAL's finite faces are counter-clockwise in the plan, so the lifted faces point up.
constexpr unsigned example_seed = 20110901;  // the built-in examples' draw

template <typename Height>
Mesh lifted_delaunay(Height height, unsigned seed = example_seed) {
  const std::vector<Eigen::Vector2d> points = plan_points(seed);
  Delaunay triangulation;
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    triangulation.insert(Kernel::Point_2(points[i].x(), points[i].y()))->info() = i;

  std::vector<std::array<int, 3>> faces;
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face) {
    std::array<int, 3> f = {face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info()};
    // Start each face at its smallest index (keeping its orientation) and sort, so the face order
    // does not depend on CGAL's internal storage.
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    faces.push_back(f);
  }
  std::sort(faces.begin(), faces.end());

  Mesh mesh;
  mesh.V.resize(static_cast<int>(points.size()), 3);
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    mesh.V.row(i) << points[i].x(), points[i].y(), height(points[i].x() / half_side_m, points[i].y() / half_side_m);
  mesh.F.resize(static_cast<int>(faces.size()), 3);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) mesh.F.row(f) << faces[f][0], faces[f][1], faces[f][2];
  return mesh;
}


double bump_height(double u, double v) { return 3.0 * std::exp(-4.0 * (u * u + v * v)); }
double saddle_height(double u, double v) { return 2.0 + 2.0 * (u * u - v * v); }
double wavy_height(double u, double v) { return 1.0 + std::sin(std::numbers::pi * u) * std::cos(std::numbers::pi * v); }
double paraboloid_height(double u, double v) { return 2.5 * (u * u + v * v); }

}  // namespace

Mesh make_bump() { return lifted_delaunay(bump_height); }
Mesh make_saddle() { return lifted_delaunay(saddle_height); }
Mesh make_wavy() { return lifted_delaunay(wavy_height); }
Mesh make_paraboloid() { return lifted_delaunay(paraboloid_height); }

Mesh algebraic_patch_draw(const std::string& name, unsigned seed) {
  if (name == "bump") return lifted_delaunay(bump_height, seed);
  if (name == "saddle") return lifted_delaunay(saddle_height, seed);
  if (name == "wavy") return lifted_delaunay(wavy_height, seed);
  if (name == "paraboloid") return lifted_delaunay(paraboloid_height, seed);
  throw InvalidInput("algebraic_patch_draw: no patch called '" + name + "' (bump, saddle, wavy, paraboloid)");
}

}  // namespace tessella::examples_internal

namespace tessella {

Mesh algebraic_patch_draw(const std::string& name, unsigned seed) {
  return examples_internal::algebraic_patch_draw(name, seed);
}

}  // namespace tessella
