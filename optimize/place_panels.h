#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/cluster_triangles.h"
#include "optimize/panelization.h"

namespace tessella {

/// Places every face's class canonical onto it by its optimal rigid motion (docs/design.md §3.2, Ĉ_i
/// without the fairness rotation). Custom faces (type −1 in `classes`) become types of their own,
/// appended after the classes, each placed exactly on its face. Classes without members are left
/// out (types renumbered in order): every type holds at least one panel.
Panelization place_panels(const Mesh& surface, const CongruenceClasses& classes);
/// The same for the result of cluster_triangles().
Panelization place_panels(const Mesh& surface, const ClusterResult& clusters);

/// Joint deviations of a panelization (docs/design.md §2): for each interior edge (u,v) shared by
/// panels A and B, max(|A_u − B_u|, |A_v − B_v|), model units. Boundary edges get 0.
struct JointDeviations {
  std::vector<double> of_edge;  ///< #E
  double max = 0.0;
  double mean = 0.0;            ///< over interior edges
  int worst_edge = -1;
};
JointDeviations joint_deviations(const Panelization& panels, const Topology& topology);

/// Corner deviations: distance from each placed corner to the surface vertex it stands for.
struct CornerDeviations {
  double max = 0.0, mean = 0.0, rms = 0.0;  ///< model units
};
CornerDeviations corner_deviations(const Panelization& panels);
/// The same statistics of any list of corner distances (zeros for an empty list), so that every
/// stage that reports corner deviations computes them alike.
CornerDeviations corner_deviation_statistics(const std::vector<double>& distances);

}  // namespace tessella
