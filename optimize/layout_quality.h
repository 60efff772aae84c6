#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella {

/// What a layout looks like to a fabricator, measured the same way for any layout.
struct LayoutQuality {
  int faces = 0, vertices = 0, strip_faces = 0;
  double min_angle_inside_deg = 0.0;   ///< faces not in the strip
  double min_angle_strip_deg = 0.0;    ///< faces in the strip (boundary and crease strip); 180 when none
  double max_angle_deg = 0.0;
  double edge_min = 0.0, edge_mean = 0.0, edge_max = 0.0;  ///< model units
  double area_min = 0.0, area_max = 0.0;                   ///< model units²
  double surface_dev_max = 0.0;   ///< layout (nodes, edge midpoints, centroids) to the design surface
  double boundary_dev_max = 0.0;  ///< layout boundary nodes to the design's boundary curve
};

/// The figures of LayoutQuality for `layout` against `design`. `is_strip_face` (optional, #F):
/// which faces form the strip; without it, the faces touching the layout's boundary.
LayoutQuality layout_quality(const Mesh& layout, const Topology& layout_topology, const Mesh& design,
                             const Topology& design_topology, const std::vector<char>* is_strip_face = nullptr);

/// The mean length of the mesh's edges, model units (0 without edges).
double mean_edge_length(const Mesh& mesh, const Topology& topology);

/// The largest distance from `points` (#P × 3) to the design surface, model units (0 for none).
double max_distance_to_surface(const Eigen::MatrixX3d& points, const Mesh& design, const Topology& design_topology);

}  // namespace tessella
