#pragma once
#include <Eigen/Core>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella::internal {

/// A turn that maps the design onto itself (docs/design.md §3.8): a dome, a shell of n lobes.
struct RotationalSymmetry {
  int order = 1;                                     ///< n: the design is its own image turned by 360°/n; 1: none
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< a point on the axis (the surface's area centroid)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit
  double deviation = 0.0;  ///< the largest distance of a turned vertex to the design (model units)
};

/// The highest order n ≤ max_order (n ≥ 2) for which every vertex turned by 360°/n about one of
/// the surface's principal axes through its area centroid lies within `tolerance` of the design,
/// and every boundary vertex within it of the design's boundary; order 1 when there is none.
RotationalSymmetry find_rotational_symmetry(const Mesh& mesh, const Topology& topology, double tolerance, int max_order);

/// Whether the plane through `centre` with unit `normal` mirrors the design onto itself: every
/// vertex reflected in it within `tolerance` of the design (boundary vertices of its boundary).
bool is_mirror_plane(const Mesh& mesh, const Topology& topology, const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                     double tolerance);

/// A translation that maps the design onto itself bay by bay (docs/design.md §3.8): a vault or a
/// canopy of n equal bays along a principal axis, ended by two planes across it.
struct BaySymmetry {
  int bays = 0;  ///< n ≥ 2: the design is n copies of one bay; 0: none
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit, along the bays
  double start = 0.0;   ///< where the design begins along `direction` (the least v·direction)
  double length = 0.0;  ///< one bay's length along `direction`
  double deviation = 0.0;  ///< the largest distance of a moved vertex to the design (model units)
};

/// The most bays n (2 ≤ n ≤ max_bays, each at least `min_length` long) for which, along one of
/// the surface's principal axes, every vertex moved on by one bay (those not past the last bay)
/// lies within `tolerance` of the design, and every boundary vertex off the first end within it of
/// the design's boundary; bays 0 when there are none.
BaySymmetry find_bay_symmetry(const Mesh& mesh, const Topology& topology, double tolerance, int max_bays,
                              double min_length);

/// The part of `mesh` below the plane v·direction = `offset` (unit `direction`), cut along it
/// (CGAL Polygon_mesh_processing::clip): the first bay of a BaySymmetry. Cut slivers shorter than
/// `weld` are welded away.
Mesh part_below_plane(const Mesh& mesh, const Eigen::Vector3d& direction, double offset, double weld);

/// The turn by `angle_rad` about `axis` (unit), as a matrix.
Eigen::Matrix3d turn_about(const Eigen::Vector3d& axis, double angle_rad);

/// The part of `mesh` between the half-planes through the axis at azimuths `start_rad` and
/// `start_rad` + 2π/order (measured from `reference`, a unit vector normal to the axis), cut
/// along them (CGAL Polygon_mesh_processing::clip): a fundamental domain of the symmetry. Cut
/// slivers shorter than `weld` are welded away. order ≥ 2.
Mesh wedge_of_surface(const Mesh& mesh, const RotationalSymmetry& symmetry, const Eigen::Vector3d& reference, double start_rad,
                      double weld);

}  // namespace tessella::internal
