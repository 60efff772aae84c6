#include "core/validate_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <Eigen/Dense>

#include "core/errors.h"
#include "core/shown_number.h"
#include "core/weld_vertices.h"

namespace tessella {
namespace {

std::string face_name(int f) { return "face " + std::to_string(f); }

void check_counts_and_indices(const Mesh& mesh, const ValidationOptions& options) {
  if (mesh.F.rows() == 0) throw InvalidInput("the mesh has no faces");
  if (mesh.F.rows() > options.max_faces)
    throw InvalidInput("the mesh has " + std::to_string(mesh.F.rows()) + " faces, more than --max-faces " +
                       std::to_string(options.max_faces));
  const int vertex_count = static_cast<int>(mesh.V.rows());
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= vertex_count)
        throw InvalidInput(face_name(f) + " refers to vertex " + std::to_string(mesh.F(f, k)) +
                           " but there are " + std::to_string(vertex_count) + " vertices");
  check_coordinates(mesh);
}

void check_degenerate_faces(const Mesh& mesh) {
  // Zero area relative to the model's scale: a face whose doubled area is below 1e-12 · diagonal²
  // cannot be given a normal or a panel.
  const double diagonal = used_bounding_box_diagonal(mesh);
  const double min_double_area = 1e-12 * diagonal * diagonal;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                          c = mesh.V.row(mesh.F(f, 2));
    if (mesh.F(f, 0) == mesh.F(f, 1) || mesh.F(f, 1) == mesh.F(f, 2) || mesh.F(f, 0) == mesh.F(f, 2) ||
        (b - a).cross(c - a).norm() <= min_double_area)
      throw InvalidInput(face_name(f) + " is degenerate (zero area)");
  }
}

void check_duplicate_faces(const Mesh& mesh) {
  std::vector<std::array<int, 4>> keys(mesh.F.rows());
  for (int f = 0; f < mesh.F.rows(); ++f) {
    std::array<int, 3> v{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    std::sort(v.begin(), v.end());
    keys[f] = {v[0], v[1], v[2], f};
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size(); ++i)
    if (std::equal(keys[i].begin(), keys[i].begin() + 3, keys[i - 1].begin()))
      throw InvalidInput(face_name(keys[i][3]) + " duplicates " + face_name(keys[i - 1][3]));
}

int count_components(const Mesh& mesh, const Topology& topology) {
  const int face_count = static_cast<int>(mesh.F.rows());
  std::vector<int> component(face_count, -1);
  std::vector<int> stack;
  int count = 0;
  for (int seed = 0; seed < face_count; ++seed) {
    if (component[seed] >= 0) continue;
    component[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int g = topology.face_neighbours(f, k);
        if (g >= 0 && component[g] < 0) {
          component[g] = count;
          stack.push_back(g);
        }
      }
    }
    ++count;
  }
  return count;
}

}  // namespace

void check_coordinates(const Mesh& mesh) {
  double largest = 0.0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (!mesh.V.row(v).allFinite())
      throw InvalidInput("vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
    for (int k = 0; k < 3; ++k) {
      const double x = std::abs(mesh.V(v, k));
      if (x > kMaxCoordinate)
        throw InvalidInput("vertex " + std::to_string(v) + " has coordinate " + shown_number(mesh.V(v, k)) +
                           ", beyond the supported ±" + shown_number(kMaxCoordinate) +
                           " model units (check the file's scale and --units)");
      largest = std::max(largest, x);
    }
  }
  if (mesh.F.rows() == 0) return;
  // Squares of lengths (areas, least squares) must neither underflow nor lose the model in the
  // rounding of its distance from the origin.
  const double diagonal = used_bounding_box_diagonal(mesh);
  if (diagonal < kMinDiagonal)
    throw InvalidInput("the model's bounding-box diagonal is " + shown_number(diagonal) +
                       " model units, below the supported " + shown_number(kMinDiagonal) +
                       " (check the file's scale and --units)");
  if (diagonal < kMinDiagonalShare * largest)
    throw InvalidInput("the model (diagonal " + shown_number(diagonal) + ") lies " + shown_number(largest) +
                       " model units from the origin: too far for double precision to resolve it; "
                       "move it nearer the origin");
}

ValidatedMesh validate_mesh(const Mesh& mesh, const ValidationOptions& options) {
  check_counts_and_indices(mesh, options);
  check_degenerate_faces(mesh);
  check_duplicate_faces(mesh);
  ValidatedMesh result;
  result.topology = build_topology(mesh);

  std::vector<char> used(mesh.V.rows(), 0);
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[mesh.F(f, k)] = 1;
  const long isolated = std::count(used.begin(), used.end(), 0);
  if (isolated > 0)
    result.warnings.push_back(std::to_string(isolated) + " isolated vertices (used by no face) are kept");
  result.component_count = count_components(mesh, result.topology);
  if (result.component_count > 1)
    result.warnings.push_back("the mesh has " + std::to_string(result.component_count) +
                              " connected components");
  return result;
}

}  // namespace tessella
