#pragma once
#include <string>

#include "core/mesh.h"

namespace tessella {

struct ReadMeshOptions {
  bool triangulate = false;  ///< accept polygons and fan-triangulate them; otherwise they are an error
};

/// Reads OBJ, PLY (ascii/binary), OFF, STL (ascii/binary) through OpenMesh and glTF/GLB through
/// tinygltf (every triangle primitive of the default scene, node transforms applied), chosen by the
/// file's extension. Vertices and faces keep the file's order. Throws IoError (missing, unreadable)
/// or InvalidInput (empty, unknown extension, unparsable, polygons without `triangulate`), with a
/// one-line message that starts with the path.
Mesh read_mesh(const std::string& path, const ReadMeshOptions& options = {});

}  // namespace tessella
