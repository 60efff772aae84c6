#include "formats/internal/site_origin.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace tessella::internal {

Eigen::Vector3d site_origin_m(const Package& package, double far_from_origin_m) {
  const Eigen::MatrixX3d& V = package.panelization.surface.V;
  if (V.rows() == 0) return Eigen::Vector3d::Zero();
  const double m = metres_per_unit(package.job.units);
  const Eigen::Vector3d lo = V.colwise().minCoeff().transpose() * m;
  const Eigen::Vector3d hi = V.colwise().maxCoeff().transpose() * m;
  if (std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) <= far_from_origin_m)
    return Eigen::Vector3d::Zero();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  return {std::round(centre.x()), std::round(centre.y()), std::round(centre.z())};
}

}  // namespace tessella::internal
