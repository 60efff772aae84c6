#include "optimize/internal/design_classes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "optimize/place_panels.h"

namespace tessella::internal {

int distinct_shape_count(const Mesh& mesh, double cell) {
  std::set<std::array<long long, 3>> cells;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    std::array<double, 3> length{};
    for (int k = 0; k < 3; ++k) length[k] = (mesh.V.row(mesh.F(f, (k + 1) % 3)) - mesh.V.row(mesh.F(f, k))).norm();
    std::sort(length.begin(), length.end());
    std::array<long long, 3> key{};
    for (int k = 0; k < 3; ++k) key[k] = static_cast<long long>(std::floor(length[k] / cell));
    cells.insert(key);
  }
  return static_cast<int>(cells.size());
}

int cluster_unmoved_to_tolerance(CongruenceClasses& classes, const Mesh& mesh, const Topology& topology, double epsilon,
                                 int max_classes) {
  classes.set_surface(mesh);
  classes.reset_to_one_class();
  for (;;) {
    // Settled as cluster_triangles settles its intermediate counts: 1 % of faces may still move.
    classes.run_kmeans(10, 0.01, 3);
    if (joint_deviations(place_panels(mesh, classes), topology).max <= epsilon) return classes.type_count();
    if (classes.type_count() >= max_classes) return 0;
    classes.add_class_from_face(classes.worst_face());
  }
}

}  // namespace tessella::internal
