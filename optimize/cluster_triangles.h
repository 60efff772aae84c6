#pragma once
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/mesh.h"
#include "optimize/canonical_triangle.h"
#include "optimize/triangle_distance.h"

namespace tessella {

/// The working state of adaptive k-means over a mesh's triangles (docs/design.md §3.1): canonicals,
/// the class of each face and its distance. Kept between calls because the rationalize loop
/// re-clusters the moving surface every iteration. Deterministic: ties go to the lower class
/// index and the lower face index; parallel loops (TBB) write per-face slots only.
class CongruenceClasses {
 public:
  explicit CongruenceClasses(bool allow_mirror = true);
  ~CongruenceClasses();
  CongruenceClasses(CongruenceClasses&&) noexcept;
  CongruenceClasses& operator=(CongruenceClasses&&) noexcept;

  /// Takes the faces' current shapes (positions may change between calls; F must not).
  /// `refresh_distances` false leaves distance_of_face() stale until the next assign() or refit(),
  /// for callers that assign at once (assign recomputes every distance).
  void set_surface(const Mesh& surface, bool refresh_distances = true);
  /// Starts over with one class, the Procrustes mean of all faces.
  void reset_to_one_class();
  /// Adds a class with face f's own shape (distance 0 for f).
  void add_class_from_face(int f);
  /// Removes class k: its members go to their nearest remaining class and later classes shift down
  /// by one. Needs at least two classes.
  void remove_class(int k);
  /// Per class k: the worst fit its removal would leave. Each member of k goes to its nearest other
  /// class, the classes that take members are refitted by `procrustes_steps` steps, and the largest
  /// distance of a face in them is k's misfit (0 for an empty class). The loop ranks merge
  /// candidates by it: ε bounds the worst joint, not the summed distance (docs/design.md §3.2).
  /// Needs at least two classes.
  std::vector<double> removal_misfits(int procrustes_steps) const;
  /// An independent copy of the whole state (to try a change and go back).
  CongruenceClasses copy() const;
  /// Faces excluded from the classes (custom panels): assigned nothing, ignored by refits.
  void set_custom_faces(const std::vector<char>& is_custom);

  /// Each face to its nearest class. Returns how many faces changed class.
  int assign();
  /// Each class's canonical refitted to its members (a few Procrustes steps from the current one).
  void refit(int procrustes_iterations = 100);
  /// assign + refit (of the classes whose members changed) until at most `settled_share` of the
  /// faces change class in a round, or max_iterations; then a refit of every class by up to
  /// `polish_steps` Procrustes steps. Returns the rounds run. The summed distance never rises.
  int run_kmeans(int max_iterations, double settled_share = 0.0, int polish_steps = 20);

  /// Adaptive k-means up to `types` classes: while fewer, seed the face with the largest distance and
  /// run k-means to convergence. Returns the summed distance after each class count (index k−1).
  std::vector<double> grow_to(int types, int max_kmeans_iterations, double settled_share = 1e-3);

  int type_count() const;
  const std::vector<CanonicalTriangle>& types() const;
  const std::vector<int>& type_of_face() const;  ///< −1 for custom faces
  const std::vector<double>& distance_of_face() const;  ///< D(face, its canonical), 0 for custom
  double total_distance() const;
  /// The face with the largest distance (lowest index on ties).
  int worst_face() const;
  /// The best placement of face f's canonical onto f (for custom faces, the identity onto itself).
  TriangleFit fit_of_face(int f) const;

 private:
  void refit_classes(int procrustes_iterations, bool only_changed);
  struct State;
  std::unique_ptr<State> state_;
};

struct ClusterOptions {
  int types = 1;                 ///< classes to reach (1 ≤ types ≤ #F)
  bool allow_mirror = true;
  int max_kmeans_iterations = 50;
};

struct ClusterResult {
  std::vector<CanonicalTriangle> types;
  std::vector<int> type_of_face;
  std::vector<TriangleFit> fits;              ///< per face: canonical → face
  double total_distance = 0.0;                ///< Σ_f D(face, canonical), model units²
  std::vector<double> total_distance_by_types;  ///< after converging with k classes, k = 1…types
};

/// Clusters the faces of `mesh` into `options.types` congruence classes without moving them
/// (seed §III.B): deterministic adaptive k-means from one class, each new class seeded by the
/// worst-fitting triangle. Throws InvalidInput when types < 1 or types > #F.
ClusterResult cluster_triangles(const Mesh& mesh, const ClusterOptions& options = {});

}  // namespace tessella
