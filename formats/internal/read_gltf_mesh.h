#pragma once
#include <limits>
#include <string>
#include <string_view>

#include "core/mesh.h"

namespace tessella::internal {

/// glTF 2.0 (.gltf text when `is_binary` is false, .glb otherwise) through tinygltf: every
/// TRIANGLES primitive of the default scene (or scene 0), node transforms composed down the
/// hierarchy and applied, vertices welded per primitive where their stored positions are equal,
/// then turned from glTF's Y-up to tessella's Z-up. Everything tinygltf leaves unchecked (GLB
/// layout, JSON depth, accessor bounds, index range, node cycles) is checked here first. Throws
/// InvalidInput "PATH: problem", also for a scene of more than `max_faces` triangles (counted from
/// the accessors, instances included, before the mesh is built).
Mesh read_gltf_mesh(const std::string& path, std::string_view bytes, bool is_binary,
                    long long max_faces = std::numeric_limits<long long>::max());

}  // namespace tessella::internal
