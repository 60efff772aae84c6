// The one translation unit that cuts meshes with CGAL's Polygon_mesh_processing (heavy headers).
#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Surface_mesh.h>
#include <Eigen/Geometry>

#include "core/errors.h"
#include "core/weld_vertices.h"
#include "optimize/internal/design_symmetry.h"

namespace tessella::internal {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

SurfaceMesh to_surface_mesh(const Mesh& mesh) {
  SurfaceMesh sm;
  for (int v = 0; v < mesh.V.rows(); ++v) sm.add_vertex(Kernel::Point_3(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)));
  for (int f = 0; f < mesh.F.rows(); ++f)
    sm.add_face(SurfaceMesh::Vertex_index(mesh.F(f, 0)), SurfaceMesh::Vertex_index(mesh.F(f, 1)),
                SurfaceMesh::Vertex_index(mesh.F(f, 2)));
  return sm;
}

Mesh to_mesh(SurfaceMesh& sm) {
  sm.collect_garbage();
  Mesh mesh;
  mesh.V.resize(static_cast<long>(sm.number_of_vertices()), 3);
  for (const auto v : sm.vertices()) {
    const Kernel::Point_3& p = sm.point(v);
    mesh.V.row(static_cast<long>(v.idx())) << p.x(), p.y(), p.z();
  }
  mesh.F.resize(static_cast<long>(sm.number_of_faces()), 3);
  long row = 0;
  for (const auto f : sm.faces()) {
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) mesh.F(row, k++) = static_cast<int>(v.idx());
    ++row;
  }
  return mesh;
}

// Slivers the cut leaves where it passes within rounding of a vertex: welded, and faces whose
// corners merged dropped.
Mesh without_slivers(const Mesh& cut, double weld) {
  const Mesh welded = weld_vertices(cut, {.tolerance = weld}).mesh;
  std::vector<int> kept;
  for (int f = 0; f < welded.F.rows(); ++f)
    if (welded.F(f, 0) != welded.F(f, 1) && welded.F(f, 1) != welded.F(f, 2) && welded.F(f, 2) != welded.F(f, 0)) kept.push_back(f);
  Mesh clean;
  clean.V = welded.V;
  clean.F.resize(static_cast<long>(kept.size()), 3);
  for (size_t i = 0; i < kept.size(); ++i) clean.F.row(static_cast<long>(i)) = welded.F.row(kept[i]);
  return weld_vertices(clean, {.tolerance = -1.0}).mesh;  // drops the vertices no face uses
}

}  // namespace

Mesh wedge_of_surface(const Mesh& mesh, const RotationalSymmetry& symmetry, const Eigen::Vector3d& reference, double start_rad,
                      double weld) {
  if (symmetry.order < 2) throw InvalidInput("a wedge needs a symmetry of order 2 or more");
  SurfaceMesh sm = to_surface_mesh(mesh);
  const Eigen::Vector3d axis = symmetry.axis.normalized();
  const auto direction = [&](double angle) { return Eigen::Vector3d(turn_about(axis, angle) * reference); };
  const double end_rad = start_rad + 2.0 * M_PI / symmetry.order;
  const Kernel::Point_3 centre(symmetry.centre.x(), symmetry.centre.y(), symmetry.centre.z());
  // clip keeps the negative side of each plane: ahead of the start half-plane, behind the end one.
  const Eigen::Vector3d n_start = -axis.cross(direction(start_rad)), n_end = axis.cross(direction(end_rad));
  const auto clip = [&](const Eigen::Vector3d& n) {
    PMP::clip(sm, Kernel::Plane_3(centre, Kernel::Vector_3(n.x(), n.y(), n.z())), CGAL::parameters::clip_volume(false));
  };
  clip(n_start);
  if (symmetry.order > 2) clip(n_end);  // a half-turn's half is bounded by the one plane
  return without_slivers(to_mesh(sm), weld);
}

Mesh part_below_plane(const Mesh& mesh, const Eigen::Vector3d& direction, double offset, double weld) {
  SurfaceMesh sm = to_surface_mesh(mesh);
  const Eigen::Vector3d n = direction.normalized();
  const Eigen::Vector3d on_plane = offset * n;
  // clip keeps the plane's negative side, where v·n < offset.
  PMP::clip(sm, Kernel::Plane_3(Kernel::Point_3(on_plane.x(), on_plane.y(), on_plane.z()), Kernel::Vector_3(n.x(), n.y(), n.z())),
            CGAL::parameters::clip_volume(false));
  return without_slivers(to_mesh(sm), weld);
}

}  // namespace tessella::internal
