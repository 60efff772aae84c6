#include "core/weld_vertices.h"

#include <cmath>
#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace tessella {
namespace {

std::vector<char> used_vertices(const Mesh& mesh) {
  std::vector<char> used(mesh.V.rows(), 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[mesh.F(f, k)] = 1;
  return used;
}

// A uniform grid of cell size `tolerance` over the kept vertices: a vertex within `tolerance` of
// p lies in p's cell or one of its 26 neighbours. Cells are keyed by their integer coordinates,
// clamped so that a model far from the origin relative to the tolerance cannot overflow.
class WeldGrid {
 public:
  explicit WeldGrid(double cell) : cell_(cell) {}

  int find(const Eigen::Vector3d& p, const Eigen::MatrixX3d& V, const std::vector<int>& kept) const {
    const Cell c = cell_of(p);
    int best = -1;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key({c.x + dx, c.y + dy, c.z + dz}));
          if (it == cells_.end()) continue;
          for (const int k : it->second)
            if ((best < 0 || k < best) && (V.row(kept[k]).transpose() - p).norm() <= cell_) best = k;
        }
    return best;
  }

  void insert(const Eigen::Vector3d& p, int k) { cells_[key(cell_of(p))].push_back(k); }

 private:
  struct Cell {
    std::int64_t x, y, z;
  };
  Cell cell_of(const Eigen::Vector3d& p) const {
    const auto index = [this](double x) {
      const double i = std::floor(x / cell_);
      constexpr double kLimit = 1e15;  // well inside int64 and exact in double
      return static_cast<std::int64_t>(i < -kLimit ? -kLimit : i > kLimit ? kLimit : i);
    };
    return {index(p.x()), index(p.y()), index(p.z())};
  }
  static std::uint64_t key(const Cell& c) {
    // Mixing of the three cell indices; collisions only cost extra distance tests.
    std::uint64_t h = static_cast<std::uint64_t>(c.x) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::uint64_t>(c.y) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(c.z) * 0x165667B19E3779F9ULL + (h << 6) + (h >> 2);
    return h;
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace

WeldResult weld_vertices(const Mesh& mesh, const WeldOptions& options) {
  const std::vector<char> used = used_vertices(mesh);
  WeldResult result;
  result.new_index.assign(mesh.V.rows(), -1);
  std::vector<int> kept;  // input index of each output vertex
  kept.reserve(mesh.V.rows());
  const bool merge = options.tolerance >= 0, exact = options.tolerance == 0;
  WeldGrid grid(options.tolerance > 0 ? options.tolerance : 1.0);
  std::map<std::array<double, 3>, int> exact_points;  // tolerance 0: equal coordinates only
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (!used[v]) {
      ++result.unreferenced_vertices;
      continue;
    }
    const Eigen::Vector3d p = mesh.V.row(v);
    int existing = -1;
    if (exact) {
      const auto [it, is_new] = exact_points.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(kept.size()));
      if (!is_new) existing = it->second;
    } else if (merge) {
      existing = grid.find(p, mesh.V, kept);
    }
    if (existing >= 0) {
      result.new_index[v] = existing;
      ++result.merged_vertices;
      continue;
    }
    result.new_index[v] = static_cast<int>(kept.size());
    if (merge && !exact) grid.insert(p, static_cast<int>(kept.size()));
    kept.push_back(static_cast<int>(v));
  }
  result.mesh.V.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) result.mesh.V.row(static_cast<Eigen::Index>(i)) = mesh.V.row(kept[i]);
  result.mesh.F.resize(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) result.mesh.F(f, k) = result.new_index[mesh.F(f, k)];
  return result;
}

double used_bounding_box_diagonal(const Mesh& mesh) {
  if (mesh.F.rows() == 0) return bounding_box_diagonal(mesh);
  const std::vector<char> used = used_vertices(mesh);
  Eigen::RowVector3d low = Eigen::RowVector3d::Constant(INFINITY), high = -low;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (used[v]) {
      low = low.cwiseMin(mesh.V.row(v));
      high = high.cwiseMax(mesh.V.row(v));
    }
  return (high - low).stableNorm();  // no underflow for a model at 1e-200
}

}  // namespace tessella
