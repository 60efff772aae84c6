#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/make_mesh_3.h>

#include "examples/internal/shape_builders.h"

namespace tessella::examples_internal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Domain = CGAL::Labeled_mesh_domain_3<Kernel>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;

// Three tori of major radius 3 m and tube radius 1.1 m in a row, 5.4 m apart, so that each tube
// runs into its neighbour's; a smooth minimum (blend width 0.6 m) fuses them into one closed
// surface of genus 3 and rounds the junctions.
constexpr double major_m = 3.0, tube_m = 1.1, spacing_m = 5.4, blend_m = 0.6;

double torus_distance(double x, double y, double z) {
  const double ring = std::hypot(x, y) - major_m;
  return std::hypot(ring, z) - tube_m;
}

double smooth_min(double a, double b) {
  // Polynomial smooth minimum: equal to min(a, b) once |a − b| ≥ blend_m, C¹ everywhere.
  const double h = std::max(blend_m - std::abs(a - b), 0.0) / blend_m;
  return std::min(a, b) - 0.25 * blend_m * h * h;
}

double triple_torus(double x, double y, double z) {
  return smooth_min(smooth_min(torus_distance(x + spacing_m, y, z), torus_distance(x, y, z)),
                    torus_distance(x - spacing_m, y, z));
}

double triple_torus_at(const Point& p) { return triple_torus(p.x(), p.y(), p.z()); }

Eigen::Vector3d gradient(const Eigen::Vector3d& p) {
  constexpr double step_m = 1e-5;
  Eigen::Vector3d g;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d forward = p, backward = p;
    forward(axis) += step_m;
    backward(axis) -= step_m;
    g(axis) = (triple_torus(forward.x(), forward.y(), forward.z()) - triple_torus(backward.x(), backward.y(), backward.z())) /
              (2.0 * step_m);
  }
  return g;
}

}  // namespace

Mesh make_genus3() {
  // Mesh_3 is deterministic for a given generator (its handles carry time stamps, so no ordering
  // depends on memory addresses); the generator seeds the initial points on the surface.
  CGAL::Random generator(3);
  namespace p = CGAL::parameters;
  // The bounding sphere (squared radius) holds the whole solid, 19.2 m × 8.2 m × 2.2 m.
  const Domain domain = Domain::create_implicit_mesh_domain(
      p::function = &triple_torus_at, p::bounding_object = Kernel::Sphere_3(CGAL::ORIGIN, 11.0 * 11.0),
      p::relative_error_bound = 1e-7, p::p_rng = &generator);
  // Facets of at least 30°, at most 0.6 m across, within 51 mm of the surface: about 2,490 faces,
  // the size of the seed's genus example (Fig. 24, 2,492 faces).
  const Criteria criteria(p::facet_angle = 30.0, p::facet_size = 0.6, p::facet_distance = 0.051);
  const Complex complex = CGAL::make_mesh_3<Complex>(domain, criteria, p::no_perturb(), p::no_exude(), p::manifold());

  // Number vertices in the order the facets are met; orient every facet along the gradient of the
  // implicit function, which points out of the solid.
  std::map<Triangulation::Vertex_handle, int> index;
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> faces;
  for (auto facet = complex.facets_in_complex_begin(); facet != complex.facets_in_complex_end(); ++facet) {
    const auto cell = facet->first;
    const int opposite = facet->second;
    std::array<int, 3> f;
    for (int k = 0; k < 3; ++k) {
      const auto vertex = cell->vertex((opposite + 1 + k) % 4);
      const auto [slot, is_new] = index.emplace(vertex, static_cast<int>(positions.size()));
      if (is_new) positions.emplace_back(vertex->point().x(), vertex->point().y(), vertex->point().z());
      f[k] = slot->second;
    }
    const Eigen::Vector3d a = positions[f[0]], b = positions[f[1]], c = positions[f[2]];
    if ((b - a).cross(c - a).dot(gradient((a + b + c) / 3.0)) < 0.0) std::swap(f[1], f[2]);
    faces.push_back(f);
  }

  Mesh mesh;
  mesh.V.resize(static_cast<int>(positions.size()), 3);
  for (int v = 0; v < static_cast<int>(positions.size()); ++v) mesh.V.row(v) = positions[v];
  mesh.V.col(2).array() -= mesh.V.col(2).minCoeff();  // stand on the ground plane
  mesh.F.resize(static_cast<int>(faces.size()), 3);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) mesh.F.row(f) << faces[f][0], faces[f][1], faces[f][2];
  return mesh;
}

}  // namespace tessella::examples_internal
