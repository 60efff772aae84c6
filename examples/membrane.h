#pragma once
#include <Eigen/Core>

#include "core/mesh.h"

namespace tessella {

struct MembraneOptions {
  int rings = 16;                    ///< net resolution: 5 · rings² triangles (16 → 1,280, seed Fig. 16)
  double cable_force_ratio = 2.0;    ///< boundary-cable force density / (membrane force density · rings)
};

struct MembraneResult {
  Mesh mesh;                         ///< metres, Z up, faces oriented upward
  Eigen::MatrixX2i edges;            ///< every edge of the net (the bars of the force density method)
  Eigen::VectorXd force_density;     ///< per edge: 1 in the membrane, cable_force_ratio · rings on the boundary
  Eigen::VectorXi support_vertices;  ///< the five fixed points, in order around the boundary
};

/// Form-finds a five-point tensile membrane by the linear force density method (Schek 1974): a
/// pentagonal net (five sectors, each a triangle subdivided `rings` times) is held at its five
/// corners, three low anchors and two high masts on a 12 m circle, and every other node is solved
/// from Σ_j q_ij (x_j − x_i) = 0 with a sparse LDLT factorisation. The boundary edges act as cables
/// whose force density grows with `rings`, so the cable sag, and the shape, do not depend on the
/// resolution; triangle sizes vary as in any form-found net. Throws InvalidInput for rings outside
/// 2..1000 or a cable_force_ratio that is not positive.
MembraneResult form_find_membrane(const MembraneOptions& options = {});

/// The form-found membrane at the resolution nearest to `approx_triangles` (rings = round(√(n/5)),
/// within 10 % of n from n = 1,000 up). Throws InvalidInput for n outside 20..5,000,000.
Mesh make_membrane(int approx_triangles);

}  // namespace tessella
