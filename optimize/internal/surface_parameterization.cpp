#include "optimize/internal/surface_parameterization.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include "core/errors.h"

namespace tessella::internal {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;
namespace SMP = CGAL::Surface_mesh_parameterization;

// A plan whose faces' areas shrink by more than this ratio between its 5th and 95th percentile
// stretches the lattice too unevenly to be worth laying out (steep shells).
constexpr double max_plan_stretch = 2.0;
// Below this isometric distortion a flattening is an isometry to rounding (a plane, a developed
// cylinder): its lattice lifts to one shape, which no other flattening can improve on.
constexpr double isometric_distortion_floor = 1e-9;

// Genus 0 with b ≥ 1 boundary loops: V − E + F = 2 − b. One component is checked by the caller
// through the count of faces CGAL reaches from the border.
void require_flattenable(const Mesh& mesh, const Topology& topology) {
  const int loops = static_cast<int>(topology.boundary_loops.size());
  if (loops == 0)
    throw InvalidInput("the surface is closed: a layout can be laid only on a surface with a boundary (a roof, a facade)");
  const long euler = static_cast<long>(mesh.V.rows()) - topology.edge_count() + static_cast<long>(mesh.F.rows());
  if (euler != 2 - loops)
    throw InvalidInput("the surface has handles (Euler characteristic " + std::to_string(euler) + " with " +
                       std::to_string(loops) + " boundary loops): a layout needs a disk, or a disk with holes");
}

SurfaceMesh to_surface_mesh(const Mesh& mesh) {
  SurfaceMesh sm;
  for (int v = 0; v < mesh.V.rows(); ++v) sm.add_vertex(Kernel::Point_3(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)));
  for (int f = 0; f < mesh.F.rows(); ++f)
    if (sm.add_face(VertexIndex(mesh.F(f, 0)), VertexIndex(mesh.F(f, 1)), VertexIndex(mesh.F(f, 2))) ==
        SurfaceMesh::null_face())
      throw InvalidInput("face " + std::to_string(f) + " cannot be added to a manifold surface: a layout needs a manifold disk");
  return sm;
}

// The longest boundary loop's halfedge: CGAL flattens the component reached from it.
SurfaceMesh::Halfedge_index longest_border(const SurfaceMesh& sm) {
  std::vector<SurfaceMesh::Halfedge_index> borders;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(sm, std::back_inserter(borders));
  SurfaceMesh::Halfedge_index best;
  double best_length = -1.0;
  for (const auto start : borders) {
    double length = 0.0;
    for (const auto h : CGAL::halfedges_around_face(start, sm))
      length += std::sqrt(CGAL::squared_distance(sm.point(sm.source(h)), sm.point(sm.target(h))));
    if (length > best_length) best_length = length, best = start;
  }
  return best;
}

double signed_area(const Eigen::MatrixX2d& uv, const Eigen::MatrixX3i& F, int f) {
  const Eigen::Vector2d a = uv.row(F(f, 0)), b = uv.row(F(f, 1)), c = uv.row(F(f, 2));
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

double surface_area(const Mesh& mesh, int f) {
  const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

// Scales the flattening to the surface's area and turns it so that faces keep their sense.
void normalise(const Mesh& mesh, SurfaceParameterization& p) {
  double flat = 0.0, area = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f) flat += signed_area(p.uv, mesh.F, f), area += surface_area(mesh, f);
  if (flat < 0.0) p.uv.col(1) *= -1.0, flat = -flat;
  if (!(flat > 0.0)) throw InvalidInput("the flattening of the surface has no area");
  p.scale = std::sqrt(area / flat);
  p.uv *= p.scale;
  std::vector<double> ratios;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const double a = signed_area(p.uv, mesh.F, f);
    if (a <= 0.0) ++p.flipped_faces;
    else ratios.push_back(surface_area(mesh, f) / a);
  }
  if (ratios.empty()) return;
  std::sort(ratios.begin(), ratios.end());
  p.area_ratio_p05 = ratios[ratios.size() * 5 / 100];
  p.area_ratio_p95 = ratios[std::min(ratios.size() - 1, ratios.size() * 95 / 100)];
}

// Area-weighted mean of (σ₁ − 1)² + (σ₂ − 1)² over the faces, σ the singular values of the map from
// each face to its flat image: 0 for an isometry, what a lattice's lifted triangles vary with.
double isometric_distortion(const Mesh& mesh, const Eigen::MatrixX2d& uv) {
  double sum = 0.0, area = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d e1 = (b - a).normalized(), n = (b - a).cross(c - a);
    if (!(n.norm() > 0.0)) continue;
    const Eigen::Vector3d e2 = n.normalized().cross(e1);
    Eigen::Matrix2d local, flat;
    local << (b - a).dot(e1), (c - a).dot(e1), 0.0, (c - a).dot(e2);
    flat.col(0) = (uv.row(mesh.F(f, 1)) - uv.row(mesh.F(f, 0))).transpose();
    flat.col(1) = (uv.row(mesh.F(f, 2)) - uv.row(mesh.F(f, 0))).transpose();
    const Eigen::Vector2d sigma = Eigen::JacobiSVD<Eigen::Matrix2d>(flat * local.inverse()).singularValues();
    const double face_area = 0.5 * n.norm();
    sum += face_area * ((sigma.array() - 1.0).square().sum());
    area += face_area;
  }
  return area > 0.0 ? sum / area : 0.0;
}

template <class Parameterizer>
SurfaceParameterization flatten_with(const Mesh& mesh, const Parameterizer& parameterizer) {
  SurfaceMesh sm = to_surface_mesh(mesh);
  auto uv_map = sm.add_property_map<VertexIndex, Kernel::Point_2>("v:uv", Kernel::Point_2(0, 0)).first;
  const SMP::Error_code status = SMP::parameterize(sm, parameterizer, longest_border(sm), uv_map);
  if (status != SMP::OK)
    throw InvalidInput(std::string("the surface could not be flattened: ") + SMP::get_error_message(status));
  SurfaceParameterization p;
  p.uv.resize(mesh.V.rows(), 2);
  for (int v = 0; v < mesh.V.rows(); ++v) {
    const Kernel::Point_2& q = uv_map[VertexIndex(v)];
    p.uv(v, 0) = q.x(), p.uv(v, 1) = q.y();
  }
  if (!p.uv.allFinite()) throw InvalidInput("the flattening of the surface is not finite (a degenerate face?)");
  normalise(mesh, p);
  p.distortion = isometric_distortion(mesh, p.uv);
  return p;
}

}  // namespace

SurfaceParameterization parameterize_surface(const Mesh& mesh, const Topology& topology, int iterations) {
  require_flattenable(mesh, topology);
  // The free-border conformal map (LSCM) is exact wherever the surface develops (a plane, a
  // cylinder: zero distortion, so the lattice lifts to one shape); ARAP trades angles for
  // lengths where it does not. CGAL's ARAP starts from its own map, not from LSCM's, so both are
  // computed and the one with the least isometric distortion is kept.
  SurfaceParameterization conformal = flatten_with(mesh, SMP::LSCM_parameterizer_3<SurfaceMesh>());
  using Arap = SMP::ARAP_parameterizer_3<SurfaceMesh>;
  // λ large: the shape term dominates (ARAP rather than its angle-preserving limit); the border is free.
  SurfaceParameterization rigid =
      flatten_with(mesh, Arap(Arap::Border_parameterizer(), Arap::Solver_traits(), 1000.0, static_cast<unsigned>(iterations), 1e-8));
  conformal.method = "conformal (LSCM)";
  rigid.method = "as-rigid-as-possible (ARAP)";
  const bool rigid_is_better = rigid.flipped_faces <= conformal.flipped_faces && rigid.distortion < conformal.distortion;
  return rigid_is_better ? rigid : conformal;
}

SurfaceParameterization plan_projection(const Mesh& mesh) {
  // The plane of least squares through the vertices: for a roof, its plan.
  const Eigen::RowVector3d centre = mesh.V.colwise().mean();
  const Eigen::MatrixX3d centred = mesh.V.rowwise() - centre;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(centred.transpose() * centred);
  const Eigen::Vector3d e1 = solver.eigenvectors().col(2), e2 = solver.eigenvectors().col(1);
  SurfaceParameterization p;
  p.uv.resize(mesh.V.rows(), 2);
  p.uv.col(0) = centred * e1;
  p.uv.col(1) = centred * e2;
  normalise(mesh, p);
  p.distortion = isometric_distortion(mesh, p.uv);
  p.method = "plan (projection on the best-fit plane)";
  return p;
}

std::vector<SurfaceParameterization> surface_flattenings(const Mesh& mesh, const Topology& topology, int iterations) {
  std::vector<SurfaceParameterization> flattenings{parameterize_surface(mesh, topology, iterations)};
  if (flattenings.front().distortion < isometric_distortion_floor) return flattenings;  // exact: nothing can beat it
  // A plan keeps only two of the metric's three degrees of freedom varying (the slope), so its
  // lattice's shapes form a smaller family than a map that spreads distortion everywhere; it is
  // worth a try wherever it is a flattening at all (no face turned over, the stretch bounded).
  SurfaceParameterization plan = plan_projection(mesh);
  if (plan.flipped_faces == 0 && plan.area_ratio_p95 < max_plan_stretch * plan.area_ratio_p05) flattenings.push_back(std::move(plan));
  return flattenings;
}

}  // namespace tessella::internal
