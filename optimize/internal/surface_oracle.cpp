#include "optimize/internal/surface_oracle.h"

#include <algorithm>
#include <array>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <Eigen/Dense>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace tessella::internal {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Segment = Kernel::Segment_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using SegmentIterator = std::vector<Segment>::const_iterator;
using TrianglePrimitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using SegmentPrimitive = CGAL::AABB_segment_primitive<Kernel, SegmentIterator>;
using TriangleTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, TrianglePrimitive>>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, SegmentPrimitive>>;

Point to_point(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct SurfaceOracle::Trees {
  std::vector<Triangle> triangles;
  std::vector<Segment> segments;
  std::vector<Eigen::Vector3d> segment_directions;
  std::vector<std::array<int, 2>> segment_vertices;
  Eigen::MatrixX3i F;
  Eigen::MatrixX3d vertex_normals;
  TriangleTree triangle_tree;
  SegmentTree segment_tree;
};

SurfaceOracle::SurfaceOracle(const Mesh& reference, const Topology& topology, const std::vector<int>* curve_edges)
    : trees_(std::make_unique<Trees>()) {
  Trees& t = *trees_;
  t.F = reference.F;
  t.vertex_normals.setZero(reference.V.rows(), 3);
  t.triangles.reserve(reference.F.rows());
  for (int f = 0; f < reference.F.rows(); ++f) {
    const Eigen::Vector3d a = reference.V.row(reference.F(f, 0)), b = reference.V.row(reference.F(f, 1)),
                          c = reference.V.row(reference.F(f, 2));
    t.triangles.emplace_back(to_point(a), to_point(b), to_point(c));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);  // |·| = 2 × area: area weighting
    for (int k = 0; k < 3; ++k) t.vertex_normals.row(reference.F(f, k)) += area_normal.transpose();
  }
  for (int v = 0; v < t.vertex_normals.rows(); ++v) {
    const double n = t.vertex_normals.row(v).norm();
    if (n > 0) t.vertex_normals.row(v) /= n;
  }
  // Callers pass hints (the rationalize loop: last iteration's answers), so the trees need no
  // KD-tree of sample points for a first guess: less memory and setup.
  t.triangle_tree.do_not_accelerate_distance_queries();
  t.triangle_tree.insert(t.triangles.begin(), t.triangles.end());
  t.triangle_tree.build();
  std::vector<int> boundary_edges;
  if (curve_edges == nullptr) {
    for (int e = 0; e < topology.edge_count(); ++e)
      if (topology.is_boundary_edge(e)) boundary_edges.push_back(e);
    curve_edges = &boundary_edges;
  }
  for (const int e : *curve_edges) {
    const Eigen::Vector3d a = reference.V.row(topology.edges(e, 0)), b = reference.V.row(topology.edges(e, 1));
    t.segments.emplace_back(to_point(a), to_point(b));
    t.segment_directions.push_back((b - a).normalized());
    t.segment_vertices.push_back({topology.edges(e, 0), topology.edges(e, 1)});
  }
  if (!t.segments.empty()) {
    t.segment_tree.insert(t.segments.begin(), t.segments.end());
    t.segment_tree.build();
    t.segment_tree.accelerate_distance_queries();
  }
}

SurfaceOracle::~SurfaceOracle() = default;

SurfaceOracle::SurfacePoint SurfaceOracle::closest_point(const Eigen::Vector3d& query) const {
  return closest_point(query, 0);
}

SurfaceOracle::SurfacePoint SurfaceOracle::closest_point(const Eigen::Vector3d& query, int hint_face,
                                                         const Eigen::Vector3d* hint_point) const {
  const Trees& t = *trees_;
  const TriangleIterator hint = t.triangles.begin() + hint_face;
  const Point start = hint_point ? to_point(*hint_point) : CGAL::centroid(*hint);
  const auto [point, primitive] = t.triangle_tree.closest_point_and_primitive(to_point(query), {start, hint});
  const int f = static_cast<int>(primitive - t.triangles.begin());
  const Eigen::Vector3d p = to_eigen(point);
  const Eigen::Vector3d a = to_eigen(t.triangles[f].vertex(0)), b = to_eigen(t.triangles[f].vertex(1)),
                        c = to_eigen(t.triangles[f].vertex(2));
  // Barycentric weights of the foot point, for a normal that varies smoothly across faces.
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  Eigen::Vector3d weights(1.0 / 3, 1.0 / 3, 1.0 / 3);
  if (area2 > 0) {
    weights(0) = (c - b).cross(p - b).dot(n) / area2;
    weights(1) = (a - c).cross(p - c).dot(n) / area2;
    weights(2) = 1.0 - weights(0) - weights(1);
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) normal += weights(k) * t.vertex_normals.row(t.F(f, k)).transpose();
  if (normal.squaredNorm() < 1e-24) normal = n;
  return {p, normal.normalized(), f};
}

bool SurfaceOracle::has_boundary() const { return !trees_->segments.empty(); }

SurfaceOracle::BoundaryPoint SurfaceOracle::closest_boundary_point(const Eigen::Vector3d& query) const {
  const Trees& t = *trees_;
  // No hint here: a boundary vertex is equidistant from its two edges, and which one wins (its
  // direction enters β's term) follows the KD-tree's first guess; the tree is small.
  const auto [point, primitive] = t.segment_tree.closest_point_and_primitive(to_point(query));
  const int s = static_cast<int>(primitive - t.segments.begin());
  const Eigen::Vector3d p = to_eigen(point), a = to_eigen(t.segments[s].source()),
                        b = to_eigen(t.segments[s].target());
  const double length2 = (b - a).squaredNorm();
  const double lambda = length2 > 0 ? (p - a).dot(b - a) / length2 : 0.0;
  const int vertex = lambda < 1e-9 ? t.segment_vertices[s][0] : lambda > 1.0 - 1e-9 ? t.segment_vertices[s][1] : -1;
  return {p, t.segment_directions[s], vertex};
}

double SurfaceOracle::boundary_distance(const Eigen::Vector3d& query) const {
  if (!has_boundary()) return 0.0;
  return (closest_boundary_point(query).point - query).norm();
}

std::vector<double> SurfaceOracle::distances(const Eigen::MatrixX3d& points, const std::vector<int>* hint_faces) const {
  std::vector<double> result(points.rows());
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(points.rows()), 256),
                    [&](const tbb::blocked_range<int>& r) {
                      for (int i = r.begin(); i < r.end(); ++i) {
                        const Eigen::Vector3d q = points.row(i).transpose();
                        result[i] = (closest_point(q, hint_faces ? (*hint_faces)[i] : 0).point - q).norm();
                      }
                    });
  return result;
}

}  // namespace tessella::internal
