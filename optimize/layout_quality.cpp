#include "optimize/layout_quality.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "optimize/internal/surface_oracle.h"

namespace tessella {
namespace {

double angle_deg(const Eigen::Vector3d& at, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d u = p - at, w = q - at;
  return std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / M_PI;
}

// Where a flat panel is farthest from a curved design between its nodes: its centroid and edge
// midpoints (the nodes themselves are sampled too, for layouts whose nodes left the surface).
Eigen::MatrixX3d sag_probes(const Mesh& layout) {
  Eigen::MatrixX3d probes(layout.V.rows() + 4 * layout.F.rows(), 3);
  probes.topRows(layout.V.rows()) = layout.V;
  for (int f = 0; f < layout.F.rows(); ++f) {
    const Eigen::Matrix3d c = face_corners(layout, f);
    const long row = layout.V.rows() + 4 * f;
    probes.row(row) = c.colwise().mean();
    for (int k = 0; k < 3; ++k) probes.row(row + 1 + k) = 0.5 * (c.row(k) + c.row((k + 1) % 3));
  }
  return probes;
}

}  // namespace

LayoutQuality layout_quality(const Mesh& layout, const Topology& layout_topology, const Mesh& design,
                             const Topology& design_topology, const std::vector<char>* is_strip_face) {
  LayoutQuality q;
  q.faces = static_cast<int>(layout.F.rows());
  q.vertices = static_cast<int>(layout.V.rows());
  q.min_angle_inside_deg = q.min_angle_strip_deg = 180.0;
  q.edge_min = q.area_min = std::numeric_limits<double>::infinity();
  double edge_sum = 0.0;
  for (int f = 0; f < layout.F.rows(); ++f) {
    const Eigen::Matrix3d c = face_corners(layout, f);
    bool strip = false;
    if (is_strip_face) strip = (*is_strip_face)[f];
    else
      for (int k = 0; k < 3; ++k) strip = strip || layout_topology.is_boundary_vertex(layout.F(f, k));
    q.strip_faces += strip;
    for (int k = 0; k < 3; ++k) {
      const double angle = angle_deg(c.row(k), c.row((k + 1) % 3), c.row((k + 2) % 3));
      double& min_angle = strip ? q.min_angle_strip_deg : q.min_angle_inside_deg;
      min_angle = std::min(min_angle, angle);
      q.max_angle_deg = std::max(q.max_angle_deg, angle);
      const double edge = (c.row(k) - c.row((k + 1) % 3)).norm();
      q.edge_min = std::min(q.edge_min, edge), q.edge_max = std::max(q.edge_max, edge);
      edge_sum += edge;
    }
    const double area = 0.5 * (c.row(1) - c.row(0)).cross(c.row(2) - c.row(0)).norm();
    q.area_min = std::min(q.area_min, area), q.area_max = std::max(q.area_max, area);
  }
  if (q.faces > 0) q.edge_mean = edge_sum / (3.0 * q.faces);
  else q.edge_min = q.area_min = 0.0;
  const internal::SurfaceOracle oracle(design, design_topology);
  const std::vector<double> sag = oracle.distances(sag_probes(layout));
  q.surface_dev_max = sag.empty() ? 0.0 : *std::max_element(sag.begin(), sag.end());
  for (int v = 0; v < layout.V.rows(); ++v)
    if (layout_topology.is_boundary_vertex(v))
      q.boundary_dev_max = std::max(q.boundary_dev_max, oracle.boundary_distance(layout.V.row(v).transpose()));
  return q;
}

double mean_edge_length(const Mesh& mesh, const Topology& topology) {
  if (topology.edge_count() == 0) return 0.0;
  double sum = 0.0;
  for (int e = 0; e < topology.edge_count(); ++e) sum += (mesh.V.row(topology.edges(e, 0)) - mesh.V.row(topology.edges(e, 1))).norm();
  return sum / topology.edge_count();
}

double max_distance_to_surface(const Eigen::MatrixX3d& points, const Mesh& design, const Topology& design_topology) {
  if (points.rows() == 0) return 0.0;
  const std::vector<double> d = internal::SurfaceOracle(design, design_topology).distances(points);
  return *std::max_element(d.begin(), d.end());
}

}  // namespace tessella
