#include "optimize/skew_energy.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "optimize/internal/skew_edge.h"
#include "optimize/internal/skew_edge_corners.h"

namespace tessella {

SkewEnergyResult skew_energy(const Mesh& mesh, const Topology& topology,
                             const SkewEnergyOptions& options) {
  const int edge_count = topology.edge_count();
  const int face_count = static_cast<int>(mesh.F.rows());
  if (topology.face_edges.rows() != face_count || topology.edge_faces.rows() != edge_count)
    throw InvalidInput("skew_energy: topology does not match the mesh (" +
                       std::to_string(face_count) + " faces)");
  const std::vector<internal::SkewEdgeCorners> corners =
      internal::skew_edge_corners(mesh, topology);

  double length = options.parallelogram_length;
  if (options.mapping == SkewMapping::parallelogram && !(length > 0.0)) {
    length = internal::mean_edge_length(mesh, topology);
    if (!(length > 0.0)) throw InvalidInput("skew_energy: mesh has no edge of positive length");
  }

  SkewEnergyResult result;
  result.edge_error.setZero(edge_count);
  result.edge_uses_rotation.setConstant(edge_count, false);
  tbb::parallel_for(
      tbb::blocked_range<int>(0, edge_count, 512), [&](const tbb::blocked_range<int>& range) {
        for (int e = range.begin(); e < range.end(); ++e) {
          const internal::SkewEdgeCorners& c = corners[e];
          if (c.p < 0) continue;
          const Eigen::Vector3d u = mesh.V.row(c.u), v = mesh.V.row(c.v), p = mesh.V.row(c.p),
                                q = mesh.V.row(c.q);
          if (options.mapping == SkewMapping::min) {
            const double reflection =
                internal::skew_edge_error(SkewMapping::reflection, u, v, p, q, 0.0);
            const double rotation =
                internal::skew_edge_error(SkewMapping::rotation, u, v, p, q, 0.0);
            result.edge_error(e) = std::min(reflection, rotation);
            result.edge_uses_rotation(e) = rotation < reflection;
          } else {
            result.edge_error(e) = internal::skew_edge_error(options.mapping, u, v, p, q, length);
            result.edge_uses_rotation(e) = options.mapping == SkewMapping::rotation;
          }
        }
      });

  // Sums in index order, so that the totals do not depend on the thread schedule.
  result.face_error.setZero(face_count);
  for (int e = 0; e < edge_count; ++e) {
    if (corners[e].p < 0) continue;
    if (!std::isfinite(result.edge_error(e)))
      throw InvalidInput("skew_energy: a face next to edge (" + std::to_string(corners[e].u) +
                         ", " + std::to_string(corners[e].v) + ") has zero area");
    result.total += result.edge_error(e);
    result.face_error(topology.edge_faces(e, 0)) += result.edge_error(e);
    result.face_error(topology.edge_faces(e, 1)) += result.edge_error(e);
  }
  return result;
}

}  // namespace tessella
