#include "optimize/place_panels.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace tessella {

namespace {

// The placement of place_panels, for classes however they were found: `type_of_face` (−1: custom)
// and each classed face's fit of its canonical.
Panelization place(const Mesh& surface, const std::vector<CanonicalTriangle>& types,
                   const std::vector<int>& type_of_face, const std::function<TriangleFit(int)>& fit_of_face) {
  const int face_count = static_cast<int>(surface.F.rows());
  Panelization p;
  p.surface = surface;
  p.types = types;
  p.type_of_face = type_of_face;
  p.panel_corners.resize(face_count, 9);
  p.is_back.assign(face_count, 0);
  for (int f = 0; f < face_count; ++f) {
    if (p.type_of_face[f] >= 0) continue;
    p.type_of_face[f] = static_cast<int>(p.types.size());
    p.types.push_back(canonicalize(face_corners(surface, f)));
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, face_count, 1024), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f < r.end(); ++f) {
      if (type_of_face[f] < 0) {
        for (int k = 0; k < 3; ++k) p.panel_corners.block<1, 3>(f, 3 * k) = surface.V.row(surface.F(f, k));
        continue;
      }
      const TriangleFit fit = fit_of_face(f);
      const Eigen::Matrix3d c = canonical_corners(p.types[p.type_of_face[f]]);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d placed = fit.rotation * c.row(fit.correspondence[k]).transpose() + fit.translation;
        p.panel_corners.block<1, 3>(f, 3 * k) = placed.transpose();
      }
      p.is_back[f] = fit.is_turned_over ? 1 : 0;
    }
  });
  // A class that k-means left without members is no panel type: drop it, keep the order.
  std::vector<int> members(p.types.size(), 0);
  for (int type : p.type_of_face) ++members[type];
  std::vector<int> renumbered(p.types.size(), -1);
  std::vector<CanonicalTriangle> used;
  for (size_t t = 0; t < p.types.size(); ++t)
    if (members[t] > 0) renumbered[t] = static_cast<int>(used.size()), used.push_back(p.types[t]);
  if (used.size() != p.types.size()) {
    p.types = std::move(used);
    for (int& type : p.type_of_face) type = renumbered[type];
  }
  return p;
}

}  // namespace

Panelization place_panels(const Mesh& surface, const CongruenceClasses& classes) {
  return place(surface, classes.types(), classes.type_of_face(), [&](int f) { return classes.fit_of_face(f); });
}

Panelization place_panels(const Mesh& surface, const ClusterResult& clusters) {
  return place(surface, clusters.types, clusters.type_of_face, [&](int f) { return clusters.fits[f]; });
}

JointDeviations joint_deviations(const Panelization& panels, const Topology& topology) {
  const Mesh& mesh = panels.surface;
  JointDeviations result;
  result.of_edge.assign(topology.edge_count(), 0.0);
  auto corner_of = [&](int f, int vertex) -> Eigen::Vector3d {
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) == vertex) return panels.panel_corners.block<1, 3>(f, 3 * k).transpose();
    return Eigen::Vector3d::Zero();
  };
  // Per edge in parallel; the sum and the maximum in edge order, so thread counts agree.
  tbb::parallel_for(tbb::blocked_range<int>(0, topology.edge_count(), 2048), [&](const tbb::blocked_range<int>& r) {
    for (int e = r.begin(); e < r.end(); ++e) {
      if (topology.is_boundary_edge(e)) continue;
      const int a = topology.edge_faces(e, 0), b = topology.edge_faces(e, 1);
      const int u = topology.edges(e, 0), v = topology.edges(e, 1);
      result.of_edge[e] =
          std::max((corner_of(a, u) - corner_of(b, u)).norm(), (corner_of(a, v) - corner_of(b, v)).norm());
    }
  });
  double sum = 0.0;
  int interior = 0;
  for (int e = 0; e < topology.edge_count(); ++e) {
    if (topology.is_boundary_edge(e)) continue;
    const double dev = result.of_edge[e];
    sum += dev;
    ++interior;
    if (dev > result.max || result.worst_edge < 0) {
      result.max = std::max(result.max, dev);
      result.worst_edge = e;
    }
  }
  result.mean = interior > 0 ? sum / interior : 0.0;
  return result;
}

CornerDeviations corner_deviation_statistics(const std::vector<double>& distances) {
  CornerDeviations result;
  double sum = 0.0, sum2 = 0.0;
  for (double d : distances) {
    result.max = std::max(result.max, d);
    sum += d;
    sum2 += d * d;
  }
  if (!distances.empty()) {
    result.mean = sum / static_cast<double>(distances.size());
    result.rms = std::sqrt(sum2 / static_cast<double>(distances.size()));
  }
  return result;
}

CornerDeviations corner_deviations(const Panelization& panels) {
  const Mesh& mesh = panels.surface;
  std::vector<double> distances;
  distances.reserve(3 * mesh.F.rows());
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      distances.push_back((panels.panel_corners.block<1, 3>(f, 3 * k) - mesh.V.row(mesh.F(f, k))).norm());
  return corner_deviation_statistics(distances);
}

}  // namespace tessella
