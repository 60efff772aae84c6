#pragma once
#include <Eigen/Core>

#include "fabricate/package.h"

namespace tessella::internal {

/// The project (site) origin of the assembly models, metres in the source axes: whole metres near
/// the middle of the surface's bounding box when the model lies farther than `far_from_origin_m`
/// from the origin (site or survey coordinates), else zero. Placing elements relative to it keeps
/// float32 vertex data and viewers at sub-millimetre precision; the GLB and the IFC share it.
Eigen::Vector3d site_origin_m(const Package& package, double far_from_origin_m);

}  // namespace tessella::internal
