#pragma once
#include <limits>
#include <string>

#include "core/mesh.h"

namespace tessella {

struct ReadMeshOptions {
  bool triangulate =
      false;  ///< accept polygons and triangulate them (triangulate_polygon); otherwise they are an error
  /// Refuse files with more faces (triangles after triangulation), checked from header counts
  /// (PLY, OFF, binary STL, glTF accessors) before anything is allocated, or by stopping once the
  /// count passes it (OBJ, ascii STL): a 10⁹-face header fails at once, in little memory.
  long long max_faces = std::numeric_limits<long long>::max();
};

/// Reads OBJ (our parser, double precision: write_obj round-trips exactly), PLY (ascii/binary),
/// OFF (ascii) and STL (ascii/binary) through OpenMesh (positions at float precision; STL corners
/// merged by position), and glTF/GLB through tinygltf (every triangle primitive of the default
/// scene, node transforms applied, vertices welded per primitive, Y-up turned Z-up), chosen by the
/// file's extension. Vertices and faces keep the file's order; with `triangulate` a polygon becomes
/// the triangles of its ear clipping in its best-fit plane, in its place (a polygon that has none,
/// such as a bow tie, is refused naming the face). Throws IoError (missing, a folder, unreadable) or
/// InvalidInput (empty, unknown extension, UTF-16, unparsable, truncated, counts that disagree with
/// the data, indices out of range, degenerate STL facets, polygons without `triangulate`), with a
/// one-line message that starts with the path. Never prints (OpenMesh's output is muted). Vertices
/// are not welded here: the commands weld every format after reading (core/weld_vertices.h).
Mesh read_mesh(const std::string& path, const ReadMeshOptions& options = {});

}  // namespace tessella
