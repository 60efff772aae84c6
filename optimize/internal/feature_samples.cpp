#include "optimize/internal/feature_samples.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tessella::internal {
namespace {

struct CurveGraph {
  std::vector<std::vector<std::pair<int, int>>> around;  // per vertex: (neighbour, edge)
  std::vector<char> is_corner, is_boundary_edge;
};

CurveGraph curve_graph(const Mesh& mesh, const Topology& topology, const FeatureCurves& curves) {
  CurveGraph g;
  g.around.resize(mesh.V.rows());
  g.is_corner.assign(mesh.V.rows(), 0);
  g.is_boundary_edge.assign(topology.edge_count(), 0);
  for (const int e : curves.edges) {
    const int a = topology.edges(e, 0), b = topology.edges(e, 1);
    g.around[a].push_back({b, e});
    g.around[b].push_back({a, e});
    g.is_boundary_edge[e] = topology.is_boundary_edge(e);
  }
  for (const int v : curves.corners) g.is_corner[v] = 1;
  for (auto& list : g.around) std::sort(list.begin(), list.end());
  return g;
}

// Walks from `start` along edge `first` until a corner (or back at `start`), marking edges used.
std::vector<int> walk(const CurveGraph& g, int start, std::pair<int, int> first, std::vector<char>& used) {
  std::vector<int> line{start};
  std::pair<int, int> step = first;
  for (;;) {
    used[step.second] = 1;
    const int v = step.first;
    line.push_back(v);
    if (v == start || g.is_corner[v]) break;
    // Inside a polyline a vertex has two curve edges: leave by the one not yet walked.
    const auto chosen = std::find_if(g.around[v].begin(), g.around[v].end(), [&](const auto& n) { return !used[n.second]; });
    if (chosen == g.around[v].end()) break;
    step = *chosen;
  }
  return line;
}

struct Sampler {
  const Mesh& mesh;
  const Eigen::MatrixX2d& uv;
  FeatureSamples& out;
  std::map<int, int> sample_of_vertex;

  int vertex_sample(int v) {
    const auto [it, added] = sample_of_vertex.try_emplace(v, static_cast<int>(out.xyz.size()));
    if (added) {
      out.xyz.push_back(mesh.V.row(v).transpose());
      out.uv.push_back(uv.row(v).transpose());
      out.input_vertex.push_back(v);
    }
    return it->second;
  }

  int edge_sample(int a, int b, double t) {
    out.xyz.push_back((1.0 - t) * mesh.V.row(a).transpose() + t * mesh.V.row(b).transpose());
    out.uv.push_back((1.0 - t) * uv.row(a).transpose() + t * uv.row(b).transpose());
    out.input_vertex.push_back(-1);
    return static_cast<int>(out.xyz.size()) - 1;
  }

  void sample(const std::vector<int>& line, bool is_boundary, double edge_length) {
    const bool closed = line.front() == line.back();
    std::vector<double> at{0.0};
    for (size_t k = 1; k < line.size(); ++k) at.push_back(at.back() + (mesh.V.row(line[k]) - mesh.V.row(line[k - 1])).norm());
    const double length = at.back();
    const int pieces = std::max(closed ? 3 : 1, static_cast<int>(std::lround(length / edge_length)));
    std::vector<int> ids{vertex_sample(line.front())};
    size_t k = 1;
    for (int i = 1; i < pieces; ++i) {
      const double s = length * i / pieces;
      while (k + 1 < line.size() && at[k] < s) ++k;
      const double span = at[k] - at[k - 1];
      const double t = span > 0.0 ? std::clamp((s - at[k - 1]) / span, 0.0, 1.0) : 0.0;
      ids.push_back(edge_sample(line[k - 1], line[k], t));
    }
    ids.push_back(vertex_sample(line.back()));
    for (size_t i = 1; i < ids.size(); ++i) {
      out.segments.push_back({ids[i - 1], ids[i]});
      out.segment_is_boundary.push_back(is_boundary);
    }
  }
};

}  // namespace

FeatureSamples sample_feature_curves(const Mesh& mesh, const Topology& topology, const FeatureCurves& curves,
                                     const Eigen::MatrixX2d& uv, double edge_length) {
  const CurveGraph g = curve_graph(mesh, topology, curves);
  std::vector<char> used(topology.edge_count(), 0);
  std::vector<std::vector<int>> lines;
  for (const int c : curves.corners)
    for (const auto& step : g.around[c])
      if (!used[step.second]) lines.push_back(walk(g, c, step, used));
  for (const int v : curves.vertices)  // closed loops without a corner: start at their lowest vertex
    for (const auto& step : g.around[v])
      if (!used[step.second]) lines.push_back(walk(g, v, step, used));
  FeatureSamples samples;
  Sampler sampler{mesh, uv, samples, {}};
  for (const auto& line : lines) {
    const int first_edge = std::find_if(g.around[line[0]].begin(), g.around[line[0]].end(),
                                        [&](const auto& n) { return n.first == line[1]; })->second;
    sampler.sample(line, g.is_boundary_edge[first_edge], edge_length);
  }
  return samples;
}

}  // namespace tessella::internal
