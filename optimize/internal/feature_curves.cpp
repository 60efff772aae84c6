#include "optimize/internal/feature_curves.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace tessella::internal {
namespace {

// A vertex this close to a curve of the design (a share of the diagonal) lies on it: the remesher
// puts curve samples on the design's curves to rounding (docs/design.md §3.8).
constexpr double kOnDesignCurve = 1e-7;

Eigen::Vector3d face_normal(const Mesh& mesh, int f) {
  const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
  return (b - a).cross(c - a).normalized();
}

bool is_crease(const Mesh& mesh, const Topology& topology, int e, double cos_limit) {
  if (topology.is_boundary_edge(e)) return false;
  const Eigen::Vector3d n0 = face_normal(mesh, topology.edge_faces(e, 0)), n1 = face_normal(mesh, topology.edge_faces(e, 1));
  return n0.allFinite() && n1.allFinite() && n0.dot(n1) < cos_limit;
}

// Creases that form a line of at least `min_edges` edges: a lone steep edge is a sliver of the
// triangulation (a thin triangle at the boundary), not a fold of the design.
std::vector<char> crease_lines(const Mesh& mesh, const Topology& topology, double cos_limit, int min_edges) {
  const int edges = topology.edge_count();
  std::vector<char> is_crease_edge(edges, 0);
  std::vector<int> parent(mesh.V.rows());
  for (size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  const auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (int e = 0; e < edges; ++e) {
    if (!is_crease(mesh, topology, e, cos_limit)) continue;
    is_crease_edge[e] = 1;
    parent[root(topology.edges(e, 0))] = root(topology.edges(e, 1));
  }
  std::vector<int> line_edges(mesh.V.rows(), 0);
  for (int e = 0; e < edges; ++e)
    if (is_crease_edge[e]) ++line_edges[root(topology.edges(e, 0))];
  for (int e = 0; e < edges; ++e)
    if (is_crease_edge[e] && line_edges[root(topology.edges(e, 0))] < min_edges) is_crease_edge[e] = 0;
  return is_crease_edge;
}

// The curves of `mesh` made of its boundary and the edges `is_crease_edge` marks.
FeatureCurves curves_of(const Mesh& mesh, const Topology& topology, const std::vector<char>& is_crease_edge,
                        double corner_angle_deg) {
  FeatureCurves curves;
  const int n = static_cast<int>(mesh.V.rows());
  std::vector<std::vector<int>> neighbours(n);  // the other ends of each vertex's curve edges
  for (int e = 0; e < topology.edge_count(); ++e) {
    const bool boundary = topology.is_boundary_edge(e);
    if (!boundary && !is_crease_edge[e]) continue;
    curves.edges.push_back(e);
    if (!boundary) ++curves.creases;
    const int a = topology.edges(e, 0), b = topology.edges(e, 1);
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  const double corner_cos = std::cos(corner_angle_deg * M_PI / 180.0);
  for (int v = 0; v < n; ++v) {
    if (neighbours[v].empty()) continue;
    curves.vertices.push_back(v);
    if (neighbours[v].size() != 2) {
      curves.corners.push_back(v);
      continue;
    }
    const Eigen::Vector3d p = mesh.V.row(v);
    const Eigen::Vector3d incoming = p - mesh.V.row(neighbours[v][0]).transpose();
    const Eigen::Vector3d outgoing = mesh.V.row(neighbours[v][1]).transpose() - p;
    const double denominator = incoming.norm() * outgoing.norm();
    if (denominator > 0.0 && incoming.dot(outgoing) / denominator < corner_cos) curves.corners.push_back(v);
  }
  return curves;
}

std::vector<char> crease_edges(const Mesh& mesh, const Topology& topology, const FeatureCurveOptions& options) {
  if (options.crease_angle_deg >= 180.0) return std::vector<char>(topology.edge_count(), 0);
  return crease_lines(mesh, topology, std::cos(options.crease_angle_deg * M_PI / 180.0), options.min_crease_edges);
}

}  // namespace

FeatureCurves feature_curves(const Mesh& mesh, const Topology& topology, const FeatureCurveOptions& options) {
  return curves_of(mesh, topology, crease_edges(mesh, topology, options), options.corner_angle_deg);
}

FeatureCurves feature_curves_on(const Mesh& mesh, const Topology& topology, const FeatureCurveOptions& options,
                                const SurfaceOracle& design) {
  std::vector<char> is_crease_edge = crease_edges(mesh, topology, options);
  if (!design.has_boundary()) std::fill(is_crease_edge.begin(), is_crease_edge.end(), 0);
  const double diagonal = bounding_box_diagonal(mesh);
  const auto on_design_curve = [&](int v) {
    return design.boundary_distance(mesh.V.row(v).transpose()) <= kOnDesignCurve * diagonal;
  };
  for (int e = 0; e < topology.edge_count(); ++e)
    if (is_crease_edge[e] && !(on_design_curve(topology.edges(e, 0)) && on_design_curve(topology.edges(e, 1))))
      is_crease_edge[e] = 0;
  return curves_of(mesh, topology, is_crease_edge, options.corner_angle_deg);
}

}  // namespace tessella::internal
