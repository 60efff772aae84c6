#include "core/find_open_seams.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Dense>

namespace tessella {
namespace {

double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Boundary edges binned on a uniform grid by the cells their box (grown by the gap) covers.
class EdgeGrid {
 public:
  EdgeGrid(double cell) : cell_(cell) {}
  void insert(int edge, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double grow) {
    const Eigen::Vector3d low = a.cwiseMin(b).array() - grow, high = a.cwiseMax(b).array() + grow;
    const Eigen::Vector3i c0 = cell_of(low), c1 = cell_of(high);
    for (int x = c0.x(); x <= c1.x(); ++x)
      for (int y = c0.y(); y <= c1.y(); ++y)
        for (int z = c0.z(); z <= c1.z(); ++z) cells_[key(x, y, z)].push_back(edge);
  }
  const std::vector<int>* at(const Eigen::Vector3d& p) const {
    const Eigen::Vector3i c = cell_of(p);
    const auto it = cells_.find(key(c.x(), c.y(), c.z()));
    return it == cells_.end() ? nullptr : &it->second;
  }

 private:
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const {
    return (p / cell_).array().floor().cwiseMax(-1e9).cwiseMin(1e9).cast<int>();
  }
  static std::uint64_t key(int x, int y, int z) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) * 0x9E3779B97F4A7C15ULL) ^
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) * 0xC2B2AE3D27D4EB4FULL) ^
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(z)) * 0x165667B19E3779F9ULL);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace

OpenSeams find_open_seams(const Mesh& mesh, const Topology& topology, double gap) {
  OpenSeams seams;
  std::vector<int> boundary;
  double total_length = 0.0, longest = 0.0;
  for (int e = 0; e < topology.edge_count(); ++e)
    if (topology.is_boundary_edge(e)) {
      boundary.push_back(e);
      const double length = (mesh.V.row(topology.edges(e, 0)) - mesh.V.row(topology.edges(e, 1))).norm();
      total_length += length;
      longest = std::max(longest, length);
    }
  if (boundary.size() < 2 || !(gap >= 0)) return seams;
  // Cells about one boundary edge long: each edge covers a few cells, each cell holds a few edges;
  // no edge covers more than about 18³ cells, however long it is.
  const double mean_length = total_length / static_cast<double>(boundary.size());
  EdgeGrid grid(std::max({mean_length, gap, longest / 16, 1e-300}));
  const auto end = [&](int e, int k) -> Eigen::Vector3d { return mesh.V.row(topology.edges(e, k)); };
  for (const int e : boundary) grid.insert(e, end(e, 0), end(e, 1), gap);
  for (const int e : boundary) {
    const Eigen::Vector3d a = end(e, 0), b = end(e, 1);
    const double reach = std::min(gap, 0.5 * (b - a).norm());
    const std::vector<int>* candidates = grid.at(a);
    if (!candidates) continue;
    double nearest = INFINITY;
    for (const int g : *candidates) {
      if (g == e) continue;
      const int g0 = topology.edges(g, 0), g1 = topology.edges(g, 1);
      const int e0 = topology.edges(e, 0), e1 = topology.edges(e, 1);
      if (g0 == e0 || g0 == e1 || g1 == e0 || g1 == e1) continue;
      const double d = std::max(point_segment_distance(a, end(g, 0), end(g, 1)),
                                point_segment_distance(b, end(g, 0), end(g, 1)));
      if (d <= reach) nearest = std::min(nearest, d);
    }
    if (std::isfinite(nearest)) {
      seams.edges.push_back(e);
      seams.widest_gap = std::max(seams.widest_gap, nearest);
    }
  }
  return seams;
}

}  // namespace tessella
