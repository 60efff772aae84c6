#pragma once
#include <Eigen/Geometry>
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "optimize/panelization.h"

namespace tessella::testing {

/// Hand-built panelizations for the fabrication tests: exact by construction, so joint deviations
/// are known in closed form.

/// A flat (z = 0) parallelogram patch of rows × cols rhombi of side `edge`, each split into two
/// equilateral triangles, faces counter-clockwise from +z: one type, every panel on its face, zero
/// deviation.
Panelization flat_equilateral_grid(int rows, int cols, double edge = 1.0);

/// A flat staircase: strip r (y from Σ heights below it) holds quads_per_strip[r] quads of
/// width `width` and height strip_height[r], each split into two congruent right triangles. One
/// type per distinct height (in order of first appearance), panels exactly on their faces.
Panelization flat_staircase(const std::vector<int>& quads_per_strip, const std::vector<double>& strip_height,
                            double width = 1.0);

/// The unit square (0,0)-(1,1) at z = 0 split along its diagonal 0–2 into faces A = (0,1,2) and
/// B = (0,2,3): one right-isosceles type, both panels front.
Panelization two_panel_square();

/// The unit vector in the plane z = 0 across the diagonal of two_panel_square, from A to B.
Eigen::Vector3d two_panel_across();

/// A regular octahedron (closed, 8 equilateral faces of edge √2, outward): one type.
Panelization octahedron_panelization();

/// Every face its own type (the face's canonical triangle), panels exactly on their faces.
Panelization one_type_per_face(const Mesh& mesh);

/// Makes face f a custom panel as rationalize leaves one (place_panels): a type of its own with the
/// face's own shape, appended to the types, the panel exactly on its face and front out.
void make_custom_panel(Panelization& p, int face);

/// Moves panel f rigidly by `shift` (it stays congruent to its type).
void shift_panel(Panelization& p, int face, const Eigen::Vector3d& shift);

/// Moves every panel by a random small rigid motion (rotation about its centroid up to
/// `angle_rad`, translation up to `distance` per axis), fixed seed: panels stay congruent.
void jiggle_panels(Panelization& p, double distance, double angle_rad, unsigned seed);

}  // namespace tessella::testing
