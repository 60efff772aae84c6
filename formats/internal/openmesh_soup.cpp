// PLY, OFF and STL through OpenMesh's reader modules. We import into a recording BaseImporter
// rather than a PolyMesh: OpenMesh's ImporterT drops faces with repeated or invalid corners and
// duplicates the vertices of non-manifold faces, which would change the file's vertex and face
// order and hide exactly the defects validate_mesh reports. The recorder keeps every face as the
// reader hands it over, polygons included.
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/IO/reader/OFFReader.hh>
#include <OpenMesh/Core/IO/reader/PLYReader.hh>
#include <OpenMesh/Core/IO/reader/STLReader.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>

#include "io/mesh_file_text.h"
#include "formats/internal/mesh_prescan.h"
#include "formats/internal/polygon_soup.h"

namespace tessella::internal {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;
using OpenMesh::VertexHandle;
using StatusInfo = OpenMesh::Attributes::StatusInfo;

class RecordingImporter : public OpenMesh::IO::BaseImporter {
 public:
  explicit RecordingImporter(PolygonSoup& soup) : soup_(soup) {}

  VertexHandle add_vertex(const Vec3f& p) override { return add_vertex(Vec3d(p[0], p[1], p[2])); }
  VertexHandle add_vertex(const Vec3d& p) override {
    soup_.xyz.insert(soup_.xyz.end(), {p[0], p[1], p[2]});
    return VertexHandle(soup_.vertex_count() - 1);
  }
  VertexHandle add_vertex() override { return add_vertex(Vec3d(0.0, 0.0, 0.0)); }
  void set_point(VertexHandle vh, const Vec3f& p) override {
    if (vh.idx() < 0 || vh.idx() >= soup_.vertex_count()) return;
    for (int k = 0; k < 3; ++k) soup_.xyz[3 * vh.idx() + k] = p[k];
  }
  FaceHandle add_face(const VHandles& corners) override {
    for (const VertexHandle& vh : corners) soup_.corners.push_back(vh.idx());
    soup_.face_start.push_back(static_cast<int>(soup_.corners.size()));
    return FaceHandle(soup_.face_count() - 1);
  }
  size_t n_vertices() const override { return soup_.vertex_count(); }
  size_t n_faces() const override { return soup_.face_count(); }
  size_t n_edges() const override { return 0; }

  // Everything else a reader may offer (normals, colours, texture coordinates, topology for the
  // OM format) is not part of a Mesh.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  PolygonSoup& soup_;
};

// OpenMesh's reader modules are singletons with per-file state, and they report problems on
// omerr/omlog and, in places, straight on std::cerr. A library must not print: while a reader
// runs, its streams are muted and the standard streams point at a discarded buffer. The lock
// also serialises the singletons.
class MutedOpenMesh {
 public:
  MutedOpenMesh() : lock_(mutex()) {
    was_enabled_[0] = omerr().is_enabled();
    was_enabled_[1] = omlog().is_enabled();
    was_enabled_[2] = omout().is_enabled();
    omerr().disable();
    omlog().disable();
    omout().disable();
    saved_[0] = std::cerr.rdbuf(&discarded_);
    saved_[1] = std::clog.rdbuf(&discarded_);
    saved_[2] = std::cout.rdbuf(&discarded_);
  }
  ~MutedOpenMesh() {
    std::cerr.rdbuf(saved_[0]);
    std::clog.rdbuf(saved_[1]);
    std::cout.rdbuf(saved_[2]);
    if (was_enabled_[0]) omerr().enable();
    if (was_enabled_[1]) omlog().enable();
    if (was_enabled_[2]) omout().enable();
  }
  MutedOpenMesh(const MutedOpenMesh&) = delete;
  MutedOpenMesh& operator=(const MutedOpenMesh&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::stringbuf discarded_;
  std::streambuf* saved_[3] = {};
  bool was_enabled_[3] = {};
};

void check_counts(const std::string& path, const PolygonSoup& soup, long long vertices,
                  long long faces) {
  if (soup.vertex_count() != vertices || soup.face_count() != faces)
    throw_bad_file(path, "OpenMesh read " + std::to_string(soup.vertex_count()) + " vertices and " +
                             std::to_string(soup.face_count()) + " faces where the file declares " +
                             std::to_string(vertices) + " and " + std::to_string(faces));
}

}  // namespace

PolygonSoup read_ply_soup(const std::string& path, std::string_view bytes, long long max_faces) {
  const PlyScan scan = scan_ply(path, bytes, max_faces);
  PolygonSoup soup;
  RecordingImporter importer(soup);
  OpenMesh::IO::Options options;  // nothing but positions and faces
  bool ok = false;
  {
    MutedOpenMesh muted;
    ok = OpenMesh::IO::PLYReader().read(path, importer, options);
  }
  if (!ok) throw_bad_file(path, "OpenMesh could not read this PLY file");
  check_counts(path, soup, scan.vertex_count, scan.face_count);
  return soup;
}

PolygonSoup read_off_soup(const std::string& path, std::string_view bytes, long long max_faces) {
  const OffScan scan = scan_off(path, bytes, max_faces);
  PolygonSoup soup;
  RecordingImporter importer(soup);
  OpenMesh::IO::Options options;
  bool ok = false;
  {
    MutedOpenMesh muted;
    // can_u_read parses the magic line into the reader's per-file options, which read() uses.
    std::istringstream stream{std::string(bytes)};
    auto& reader = OpenMesh::IO::OFFReader();
    ok = reader.can_u_read(path) && reader.read(stream, importer, options);
  }
  if (!ok) throw_bad_file(path, "OpenMesh could not read this OFF file");
  check_counts(path, soup, scan.vertex_count, scan.face_count);
  return soup;
}

PolygonSoup read_stl_soup(const std::string& path, std::string_view bytes, long long max_faces) {
  const StlScan scan = scan_stl(path, bytes, max_faces);
  if (!scan.degenerate_facets.empty())
    throw_bad_file(path, "facet " + std::to_string(scan.degenerate_facets.front()) +
                             " is degenerate (two corners coincide)");
  PolygonSoup soup;
  RecordingImporter importer(soup);
  OpenMesh::IO::Options options;
  if (scan.is_binary) options += OpenMesh::IO::Options::Binary;
  bool ok = false;
  {
    MutedOpenMesh muted;
    std::istringstream stream{std::string(bytes), std::ios::in | std::ios::binary};
    ok = OpenMesh::IO::STLReader().read(stream, importer, options);
  }
  if (!ok) throw_bad_file(path, "OpenMesh could not read this STL file");
  if (soup.face_count() != scan.facet_count)
    throw_bad_file(path, "OpenMesh read " + std::to_string(soup.face_count()) + " of " +
                             std::to_string(scan.facet_count) + " facets");
  return soup;
}

}  // namespace tessella::internal
