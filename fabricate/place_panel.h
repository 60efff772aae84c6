#pragma once
#include <array>

#include <Eigen/Core>

#include "optimize/canonical_triangle.h"

namespace tessella {

/// Where one panel sits: model = rotation · drawing + translation.
struct PanelPlacement {
  std::array<int, 3> drawing_corner{0, 1, 2};  ///< corner k of the panel is corner drawing_corner[k] of its type
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< drawing frame → model, det +1
  Eigen::Vector4d quaternion_wxyz = Eigen::Vector4d(1, 0, 0, 0);  ///< unit, w ≥ 0
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< right-hand normal of corners 0,1,2 (the face's orientation)
  double fit_rms = 0.0;  ///< RMS distance of the placed drawing corners to `corners`, model units
};

/// The rigid motion taking the type's drawing frame (its canonical triangle at z = 0, front face
/// +z) onto a placed panel, by Kabsch/Arun over the three corner correspondences of the panel's
/// hand: cyclic ones for a front panel (the drawing's +z is the face's outward side), the three
/// reflections for a back panel (turned over: +z points inward). The correspondence with the least
/// residual wins (ties: the first of 0,1,2 / 1,2,0 / 2,0,1, resp. 0,2,1 / 2,1,0 / 1,0,2), so it is
/// recovered from geometry even for isosceles types. `corners` rows are the placed corners.
PanelPlacement place_panel(const Eigen::Matrix3d& corners, const CanonicalTriangle& type, bool is_back);

}  // namespace tessella
