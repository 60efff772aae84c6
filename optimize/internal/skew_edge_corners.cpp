#include "optimize/internal/skew_edge_corners.h"

namespace tessella::internal {
namespace {

int apex(const Mesh& mesh, const Topology& topology, int face, int edge) {
  for (int k = 0; k < 3; ++k)
    if (topology.face_edges(face, k) == edge) return mesh.F(face, (k + 2) % 3);
  return -1;
}

}  // namespace

std::vector<SkewEdgeCorners> skew_edge_corners(const Mesh& mesh, const Topology& topology) {
  std::vector<SkewEdgeCorners> corners(topology.edge_count());
  for (int e = 0; e < topology.edge_count(); ++e) {
    SkewEdgeCorners& c = corners[e];
    c.u = topology.edges(e, 0);
    c.v = topology.edges(e, 1);
    if (topology.is_boundary_edge(e)) continue;
    c.p = apex(mesh, topology, topology.edge_faces(e, 0), e);
    c.q = apex(mesh, topology, topology.edge_faces(e, 1), e);
  }
  return corners;
}

double mean_edge_length(const Mesh& mesh, const Topology& topology) {
  if (topology.edge_count() == 0) return 0.0;
  double sum = 0.0;
  for (int e = 0; e < topology.edge_count(); ++e)
    sum += (mesh.V.row(topology.edges(e, 1)) - mesh.V.row(topology.edges(e, 0))).norm();
  return sum / topology.edge_count();
}

}  // namespace tessella::internal
