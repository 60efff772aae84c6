#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/skew_energy.h"

namespace tessella {

/// How each Levenberg–Marquardt step is solved (internal::block_levenberg_marquardt: JᵀJ assembled
/// in 3×3 vertex blocks, Ceres' LM step rule). Ceres itself solves the same terms only as the tests'
/// reference (optimize/internal/fair_reference.h).
enum class FairLinearSolver {
  automatic,            ///< sparse_cholesky up to cholesky_vertex_limit free vertices, else
                        ///< conjugate_gradients
  sparse_cholesky,      ///< exact step: sparse LDLᵀ of the damped JᵀJ (Eigen; symbolic analysis
                        ///< once per call)
  conjugate_gradients,  ///< inexact step: block-Jacobi preconditioned CG on the damped JᵀJ
};

struct FairSkewOptions {
  SkewMapping mapping = SkewMapping::min;
  double alpha = 50.0;  ///< surface proximity weight α of eq. 4.10 (offsets in mean edge lengths)
  double beta = 50.0;   ///< boundary proximity weight β of eq. 4.10 (offsets in mean edge lengths)
  std::vector<int> pinned_vertices = {};  ///< vertex indices held where they are
  bool pin_corners = false;  ///< also pin boundary vertices turning by more than corner_angle_deg
  double corner_angle_deg = 30.0;  ///< turning angle between the two boundary edges at a vertex
  /// The boundary term pulls a vertex whose closest input boundary point is a corner onto it, so
  /// that corners are not dragged along an edge's line past the end of the input.
  bool hold_boundary_corners = true;
  /// Keep vertices on the input: each solve moves them in the tangent plane at their footpoint, and
  /// they are projected onto the input surface before every solve and at the end.
  bool on_surface = false;
  int max_iterations = 50;  ///< Levenberg–Marquardt iterations, in total over all solves
  int max_solves = 12;      ///< outer loop: footpoints and mappings refreshed between solves
  double solve_tolerance =
      1e-2;  ///< stop when a solve lowers the objective by less than this share
  double function_tolerance = 1e-3;  ///< a solve stops at this relative decrease per LM iteration
  double face_turn_weight = 0.1;     ///< weight γ of the face-turn barrier γ (1/cos θ − 1)
  FairLinearSolver linear_solver = FairLinearSolver::automatic;
  /// `automatic` factorises up to this many free vertices. 0 by default: block-Jacobi CG steps
  /// reach the same ratios as exact steps on the 240-vertex patches in a third of the time.
  int cholesky_vertex_limit = 0;
  int max_cg_iterations = 10;  ///< conjugate_gradients: CG iterations per LM step
  /// Surface tolerance (model units; 0: none): every free vertex ends within this distance of the
  /// input surface. During the solves a stiff band term holds offsets beyond 0.8 of it; at the end
  /// a vertex still outside is moved onto the band's edge (unless that would turn a face over).
  double surface_tolerance = 0.0;
  double band_weight = 1e4;  ///< weight of the band term, per squared mean edge length
};

/// One Levenberg–Marquardt iteration as Ceres reports it (iteration 0 of a solve is its start).
struct FairSkewStep {
  int solve = 0;
  int iteration = 0;
  double objective =
      0.0;  ///< eq. 4.10 + face-turn barrier (2 × Ceres cost); may be +∞ on a rejected step
  bool is_accepted = false;
};

struct FairSkewResult {
  Mesh surface;                ///< same topology and vertex order as the input
  double energy_before = 0.0;  ///< skew energy E_s of the input under options.mapping
  double energy_after = 0.0;   ///< the same for `surface`
  double ratio = 0.0;          ///< energy_after / energy_before (0 when before is 0)
  double max_surface_deviation =
      0.0;  ///< model units: largest vertex distance to the input surface
  double mean_surface_deviation = 0.0;  ///< model units: mean of the same over all vertices
  double diagonal = 0.0;                ///< input bounding-box diagonal (model units)
  int iterations = 0;                   ///< LM iterations over all solves
  int solves = 0;
  FairLinearSolver linear_solver = FairLinearSolver::automatic;  ///< the one used (never automatic)
  double seconds = 0.0;                                          ///< wall time of the whole call
  Eigen::VectorXd face_error_before;  ///< #F, skew_energy face errors of the input
  Eigen::VectorXd face_error_after;   ///< #F, the same for `surface`
  std::vector<int> pinned_vertices;  ///< sorted, without duplicates: the vertices that did not move
  std::vector<FairSkewStep> history;
  std::vector<std::string> warnings;
  double surface_tolerance = 0.0;      ///< options.surface_tolerance (model units; 0: none)
  /// Every vertex within surface_tolerance of the input (true when there is none).
  bool met_surface_tolerance = true;
};

/// Skew fairing, seed eq. 4.10: minimises E_s + α Σ_v |P_v (x_v − p_v)|² + β Σ_boundary
/// |(I − d dᵀ)(x_l − y_1)|² over vertex positions by Levenberg–Marquardt (analytic Jacobians, Ceres'
/// step rule, JᵀJ in 3×3 vertex blocks; the terms: optimize/internal/fair_terms.h). p_v is the
/// closest input point and P_v = n nᵀ (the seed's normal offset), or I − t tᵀ when p_v lies on the
/// input boundary (t: its direction), so that a vertex cannot leave across the boundary for free;
/// footpoints, the closest input boundary edge y_1 + λd and the `min` mappings are refreshed between
/// solves. Offsets are measured in a frame centred on the bounding box and scaled to unit mean edge
/// length, so α and β depend neither on the units nor on the resolution. A barrier 0.1 (1/cos θ − 1)
/// per face (θ: turn from its input normal; options.face_turn_weight) and a refusal of steps that
/// turn a face over keep the unsigned-area energy from folding the mesh. With a surface tolerance,
/// a band term and a final move keep every vertex within it (met_surface_tolerance says whether
/// they did). Topology is unchanged. Throws InvalidInput for a pinned index out of range, negative
/// weights or tolerance, max_iterations < 1, or a topology that does not match the mesh.
FairSkewResult fair_skew(const Mesh& mesh, const Topology& topology,
                         const FairSkewOptions& options = {});

}  // namespace tessella
