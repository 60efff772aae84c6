#include "optimize/internal/boundary_corners.h"

#include <cmath>

#include <Eigen/Core>

namespace tessella::internal {

std::vector<int> boundary_corners(const Mesh& mesh, const Topology& topology, double angle_deg) {
  std::vector<int> corners;
  const double cos_limit = std::cos(angle_deg * M_PI / 180.0);
  for (const std::vector<int>& loop : topology.boundary_loops) {
    const int n = static_cast<int>(loop.size());
    if (n < 3) continue;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d a = mesh.V.row(loop[(i + n - 1) % n]), v = mesh.V.row(loop[i]),
                            b = mesh.V.row(loop[(i + 1) % n]);
      const Eigen::Vector3d incoming = v - a, outgoing = b - v;
      const double denominator = incoming.norm() * outgoing.norm();
      if (denominator > 0.0 && incoming.dot(outgoing) / denominator < cos_limit)
        corners.push_back(loop[i]);
    }
  }
  return corners;
}

}  // namespace tessella::internal
