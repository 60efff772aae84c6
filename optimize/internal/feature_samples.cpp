#include "optimize/internal/feature_samples.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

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

  // The point at arc length s along the line (`at`: arc length at each vertex).
  int sample_at(const std::vector<int>& line, const std::vector<double>& at, double s) {
    size_t k = 1;
    while (k + 1 < line.size() && at[k] < s) ++k;
    const double span = at[k] - at[k - 1];
    const double t = span > 0.0 ? std::clamp((s - at[k - 1]) / span, 0.0, 1.0) : 0.0;
    return edge_sample(line[k - 1], line[k], t);
  }

  void sample(const FeaturePolyline& polyline, std::vector<double> wanted_at, double edge_length, double max_gap) {
    const std::vector<int>& line = polyline.vertices;
    const bool closed = line.front() == line.back();
    std::vector<double> at{0.0};
    for (size_t k = 1; k < line.size(); ++k) at.push_back(at.back() + (mesh.V.row(line[k]) - mesh.V.row(line[k - 1])).norm());
    const double length = at.back();
    std::vector<double> stops{0.0};
    std::sort(wanted_at.begin(), wanted_at.end());
    for (const double w : wanted_at) stops.push_back(w);
    stops.push_back(length);
    std::vector<double> positions;
    for (size_t i = 1; i < stops.size(); ++i) {
      const double gap = stops[i] - stops[i - 1];
      int pieces = 1;
      if (wanted_at.empty()) pieces = std::max(closed ? 3 : 1, static_cast<int>(std::lround(gap / edge_length)));
      else if (gap > max_gap) pieces = std::max(2, static_cast<int>(std::lround(gap / edge_length)));
      for (int p = 1; p < pieces; ++p) positions.push_back(stops[i - 1] + gap * p / pieces);
      if (i + 1 < stops.size()) positions.push_back(stops[i]);
    }
    std::vector<int> ids{vertex_sample(line.front())};
    for (const double s : positions) ids.push_back(sample_at(line, at, s));
    ids.push_back(vertex_sample(line.back()));
    for (size_t i = 1; i < ids.size(); ++i) {
      out.segments.push_back({ids[i - 1], ids[i]});
      out.segment_is_boundary.push_back(polyline.is_boundary);
    }
  }
};

double line_length(const Mesh& mesh, const FeaturePolyline& line) {
  double length = 0.0;
  for (size_t k = 1; k < line.vertices.size(); ++k) length += (mesh.V.row(line.vertices[k]) - mesh.V.row(line.vertices[k - 1])).norm();
  return length;
}

// Per line, the wanted positions kept: nearest curves first, none within min_gap of an end or of
// a position kept before. A linked line takes its partner's positions (and gives it its wanted
// ones), so that the two are sampled alike.
std::vector<std::vector<double>> kept_positions(const Mesh& mesh, const std::vector<FeaturePolyline>& lines,
                                                std::vector<WantedSample> wanted, const std::vector<LinkedLines>& links,
                                                double min_gap) {
  std::vector<double> length(lines.size());
  for (size_t l = 0; l < lines.size(); ++l) length[l] = line_length(mesh, lines[l]);
  std::vector<int> partner(lines.size(), -1);
  std::vector<char> reversed(lines.size(), 0);
  for (const LinkedLines& link : links) partner[link.follower] = link.leader, reversed[link.follower] = link.reversed;
  for (WantedSample& w : wanted)
    if (partner[w.line] >= 0) {
      w.at = reversed[w.line] ? length[w.line] - w.at : w.at;
      w.line = partner[w.line];
    }
  std::sort(wanted.begin(), wanted.end(), [](const WantedSample& a, const WantedSample& b) {
    return std::tie(a.distance, a.line, a.at) < std::tie(b.distance, b.line, b.at);
  });
  std::vector<std::vector<double>> kept(lines.size());
  for (const WantedSample& w : wanted) {
    if (w.at < min_gap || w.at > length[w.line] - min_gap) continue;
    const bool clear = std::all_of(kept[w.line].begin(), kept[w.line].end(), [&](double k) { return std::abs(k - w.at) >= min_gap; });
    if (clear) kept[w.line].push_back(w.at);
  }
  for (size_t l = 0; l < lines.size(); ++l)
    if (partner[l] >= 0) {
      const double scale = length[partner[l]] > 0.0 ? length[l] / length[partner[l]] : 1.0;
      for (const double at : kept[partner[l]]) kept[l].push_back(reversed[l] ? length[l] - at * scale : at * scale);
    }
  return kept;
}

}  // namespace

std::vector<FeaturePolyline> feature_polylines(const Mesh& mesh, const Topology& topology, const FeatureCurves& curves) {
  const CurveGraph g = curve_graph(mesh, topology, curves);
  std::vector<char> used(topology.edge_count(), 0);
  std::vector<FeaturePolyline> lines;
  const auto add = [&](int start, const std::pair<int, int>& step) {
    lines.push_back({walk(g, start, step, used), static_cast<bool>(g.is_boundary_edge[step.second])});
  };
  for (const int c : curves.corners)
    for (const auto& step : g.around[c])
      if (!used[step.second]) add(c, step);
  for (const int v : curves.vertices)  // closed loops without a corner: start at their lowest vertex
    for (const auto& step : g.around[v])
      if (!used[step.second]) add(v, step);
  return lines;
}

FeatureSamples sample_polylines(const Mesh& mesh, const Eigen::MatrixX2d& uv, const std::vector<FeaturePolyline>& lines,
                                const std::vector<WantedSample>& wanted, const std::vector<LinkedLines>& links,
                                double edge_length, double min_gap, double max_gap) {
  const std::vector<std::vector<double>> kept = kept_positions(mesh, lines, wanted, links, min_gap);
  FeatureSamples samples;
  Sampler sampler{mesh, uv, samples, {}};
  for (size_t l = 0; l < lines.size(); ++l) sampler.sample(lines[l], kept[l], edge_length, max_gap);
  return samples;
}

}  // namespace tessella::internal
