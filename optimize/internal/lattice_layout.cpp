#include "optimize/internal/lattice_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <set>
#include <utility>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Dense>

#include "core/errors.h"

namespace tessella::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using FaceInfo = CGAL::Triangulation_face_base_with_info_2<int, K>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<K, FaceInfo>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;

using SegmentKernel = CGAL::Simple_cartesian<double>;
using Segment = SegmentKernel::Segment_3;
using SegmentTree =
    CGAL::AABB_tree<CGAL::AABB_traits<SegmentKernel, CGAL::AABB_segment_primitive<SegmentKernel, std::vector<Segment>::const_iterator>>>;

struct Node {
  Eigen::Vector2d uv;
  Eigen::Vector3d xyz;
  int input_vertex = -1;
};

// The design point over flat point p: barycentric coordinates in the flat face that holds it.
bool lift(const Mesh& design, const Mesh& flat, const SurfaceOracle& flat_oracle, const Eigen::Vector2d& p,
          double inside_tolerance, Eigen::Vector3d& xyz) {
  const SurfaceOracle::SurfacePoint foot = flat_oracle.closest_point(Eigen::Vector3d(p.x(), p.y(), 0.0));
  if ((foot.point.head<2>() - p).norm() > inside_tolerance) return false;
  const int f = foot.face;
  const Eigen::Vector2d a = flat.V.row(flat.F(f, 0)).head<2>(), b = flat.V.row(flat.F(f, 1)).head<2>(),
                        c = flat.V.row(flat.F(f, 2)).head<2>();
  Eigen::Matrix2d m;
  m.col(0) = b - a, m.col(1) = c - a;
  const Eigen::Vector2d st = m.colPivHouseholderQr().solve(foot.point.head<2>() - a);
  xyz = (1.0 - st.x() - st.y()) * design.V.row(design.F(f, 0)).transpose() +
        st.x() * design.V.row(design.F(f, 1)).transpose() + st.y() * design.V.row(design.F(f, 2)).transpose();
  return true;
}

// The curves' input edges in the flattening, each with its line, the arc length (3D) at its start
// and its 3D length.
struct CurveEdges {
  std::vector<Segment> segments;
  std::vector<int> line;
  std::vector<double> start_at, length;
};

CurveEdges curve_edges(const Mesh& design, const Eigen::MatrixX2d& uv, const std::vector<FeaturePolyline>& lines) {
  CurveEdges edges;
  for (size_t l = 0; l < lines.size(); ++l) {
    double at = 0.0;
    for (size_t k = 1; k < lines[l].vertices.size(); ++k) {
      const int a = lines[l].vertices[k - 1], b = lines[l].vertices[k];
      const Eigen::Vector2d p = uv.row(a), q = uv.row(b);
      edges.segments.emplace_back(SegmentKernel::Point_3(p.x(), p.y(), 0.0), SegmentKernel::Point_3(q.x(), q.y(), 0.0));
      edges.line.push_back(static_cast<int>(l));
      edges.start_at.push_back(at);
      edges.length.push_back((design.V.row(b) - design.V.row(a)).norm());
      at += edges.length.back();
    }
  }
  return edges;
}

// Lattice nodes farther than `snap` × spacing from every curve and inside the design are kept;
// nodes nearer (inside or out) ask for a curve sample at their closest point instead.
void place_lattice_nodes(const Mesh& design, const Mesh& flat, const SurfaceOracle& flat_oracle, const CurveEdges& edges,
                         const LatticeFrame& frame, double snap, std::vector<Node>& nodes, std::vector<WantedSample>& wanted) {
  SegmentTree tree(edges.segments.begin(), edges.segments.end());
  tree.accelerate_distance_queries();
  const double h = frame.spacing;
  const Eigen::Vector2d a = h * Eigen::Vector2d(std::cos(frame.direction_rad), std::sin(frame.direction_rad));
  const Eigen::Vector2d b = h * Eigen::Vector2d(std::cos(frame.direction_rad + M_PI / 3), std::sin(frame.direction_rad + M_PI / 3));
  Eigen::Matrix2d basis;
  basis.col(0) = a, basis.col(1) = b;
  const Eigen::Matrix2d to_lattice = basis.inverse();
  const Eigen::Vector2d low = flat.V.leftCols<2>().colwise().minCoeff().transpose().array() - h;
  const Eigen::Vector2d high = flat.V.leftCols<2>().colwise().maxCoeff().transpose().array() + h;
  Eigen::Vector2d ij_low = Eigen::Vector2d::Constant(1e300), ij_high = Eigen::Vector2d::Constant(-1e300);
  for (const Eigen::Vector2d& corner : std::array<Eigen::Vector2d, 4>{low, high, Eigen::Vector2d(low.x(), high.y()), Eigen::Vector2d(high.x(), low.y())}) {
    const Eigen::Vector2d ij = to_lattice * (corner - frame.origin);
    ij_low = ij_low.cwiseMin(ij), ij_high = ij_high.cwiseMax(ij);
  }
  for (long j = std::lround(std::floor(ij_low.y())) - 1; j <= std::lround(std::ceil(ij_high.y())) + 1; ++j)
    for (long i = std::lround(std::floor(ij_low.x())) - 1; i <= std::lround(std::ceil(ij_high.x())) + 1; ++i) {
      const Eigen::Vector2d p = frame.origin + (i + frame.offset.x()) * a + (j + frame.offset.y()) * b;
      if ((p.array() < low.array()).any() || (p.array() > high.array()).any()) continue;
      if (!edges.segments.empty()) {
        const auto [closest, segment] = tree.closest_point_and_primitive(SegmentKernel::Point_3(p.x(), p.y(), 0.0));
        const Eigen::Vector2d foot(closest.x(), closest.y());
        const double distance = (foot - p).norm();
        if (distance < snap * h) {
          const size_t e = static_cast<size_t>(segment - edges.segments.begin());
          const Eigen::Vector2d start(edges.segments[e].source().x(), edges.segments[e].source().y());
          const double flat_length = std::sqrt(edges.segments[e].squared_length());
          const double t = flat_length > 0.0 ? std::clamp((foot - start).norm() / flat_length, 0.0, 1.0) : 0.0;
          wanted.push_back({edges.line[e], edges.start_at[e] + t * edges.length[e], distance});
          continue;
        }
      }
      Node node{p, {}, -1};
      if (lift(design, flat, flat_oracle, p, 1e-9 * h, node.xyz)) nodes.push_back(node);
    }
}

// Faces inside the boundary: crossing a boundary segment toggles inside and outside, a crease does
// not (0-1 breadth-first search from the infinite face over the nesting depth).
void mark_inside(Cdt& cdt, const std::set<std::pair<int, int>>& crease_segments) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::deque<Cdt::Face_handle> queue{cdt.infinite_face()};
  cdt.infinite_face()->info() = 0;
  std::vector<std::pair<Cdt::Face_handle, int>> settled;
  while (!queue.empty()) {
    const Cdt::Face_handle f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle n = f->neighbor(i);
      int step = 0;
      if (f->is_constrained(i)) {
        const int u = f->vertex(Cdt::cw(i))->info(), w = f->vertex(Cdt::ccw(i))->info();
        step = crease_segments.count({std::min(u, w), std::max(u, w)}) ? 0 : 1;
      }
      const int level = f->info() + step;
      if (n->info() != -1 && n->info() <= level) continue;
      n->info() = level;
      if (step == 0) queue.push_front(n);
      else queue.push_back(n);
    }
  }
}

}  // namespace

LatticeLayout lay_out_lattice(const Mesh& design, const Mesh& flat, const SurfaceOracle& flat_oracle,
                              const std::vector<FeaturePolyline>& lines, const std::vector<LinkedLines>& links,
                              const LatticeFrame& frame, double edge_length, double snap) {
  const Eigen::MatrixX2d uv = flat.V.leftCols<2>();
  std::vector<Node> lattice;
  std::vector<WantedSample> wanted;
  place_lattice_nodes(design, flat, flat_oracle, curve_edges(design, uv, lines), frame, snap, lattice, wanted);
  // Curve samples where the lattice's nearest nodes were: half an edge apart at least, gaps over
  // one and a half edges split (3D lengths).
  const FeatureSamples samples =
      sample_polylines(design, uv, lines, wanted, links, edge_length, 0.5 * edge_length, 1.5 * edge_length);
  std::vector<Node> nodes;
  for (size_t s = 0; s < samples.xyz.size(); ++s) nodes.push_back({samples.uv[s], samples.xyz[s], samples.input_vertex[s]});
  const int sample_count = static_cast<int>(nodes.size());
  nodes.insert(nodes.end(), lattice.begin(), lattice.end());

  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handle(nodes.size());
  Cdt::Face_handle hint;
  for (size_t n = 0; n < nodes.size(); ++n) {
    const size_t before = cdt.number_of_vertices();
    handle[n] = cdt.insert(K::Point_2(nodes[n].uv.x(), nodes[n].uv.y()), hint);
    if (cdt.number_of_vertices() > before) handle[n]->info() = static_cast<int>(n);  // a repeated point keeps the first node
    hint = handle[n]->face();
  }
  std::set<std::pair<int, int>> crease_segments;
  try {
    for (size_t s = 0; s < samples.segments.size(); ++s) {
      const auto [u, w] = samples.segments[s];
      if (handle[u] == handle[w]) continue;
      cdt.insert_constraint(handle[u], handle[w]);
      const int a = handle[u]->info(), b = handle[w]->info();
      if (!samples.segment_is_boundary[s]) crease_segments.insert({std::min(a, b), std::max(a, b)});
    }
  } catch (const std::exception&) {
    throw InvalidInput("the design's boundary or creases cross themselves in the flattening: no layout can follow them");
  }
  mark_inside(cdt, crease_segments);

  std::vector<std::array<int, 3>> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() % 2 == 1) {
      std::array<int, 3> face{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
      std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());  // same turn, lowest first
      faces.push_back(face);
    }
  std::vector<int> index(nodes.size(), -1);
  for (const auto& f : faces)
    for (const int n : f) index[n] = 0;
  LatticeLayout layout;
  int count = 0;
  for (size_t n = 0; n < nodes.size(); ++n)
    if (index[n] == 0) index[n] = count++;
  layout.mesh.V.resize(count, 3);
  layout.uv.resize(count, 2);
  layout.is_curve_vertex.assign(count, 0);
  layout.input_vertex.assign(count, -1);
  for (size_t n = 0; n < nodes.size(); ++n) {
    if (index[n] < 0) continue;
    layout.mesh.V.row(index[n]) = nodes[n].xyz.transpose();
    layout.uv.row(index[n]) = nodes[n].uv.transpose();
    layout.is_curve_vertex[index[n]] = static_cast<int>(n) < sample_count;
    layout.input_vertex[index[n]] = nodes[n].input_vertex;
  }
  std::sort(faces.begin(), faces.end());  // the triangulation's face order is not part of the contract
  layout.mesh.F.resize(static_cast<long>(faces.size()), 3);
  const double lattice_area = std::sqrt(3.0) / 4.0 * frame.spacing * frame.spacing;
  for (size_t f = 0; f < faces.size(); ++f) {
    bool is_lattice = true;
    for (int k = 0; k < 3; ++k) {
      layout.mesh.F(f, k) = index[faces[f][k]];
      is_lattice = is_lattice && faces[f][k] >= sample_count;
    }
    const Eigen::Vector2d a = nodes[faces[f][0]].uv, b = nodes[faces[f][1]].uv, c = nodes[faces[f][2]].uv;
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    layout.is_lattice_face.push_back(is_lattice && std::abs(area - lattice_area) < 1e-6 * lattice_area);
  }
  return layout;
}

}  // namespace tessella::internal
