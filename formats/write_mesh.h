#pragma once
#include <vector>
#include <string>

#include "core/mesh.h"

namespace tessella {

/// Writes an OBJ (ascii, full double precision: a round trip is exact). Written atomically
/// (temporary name, then rename). Throws IoError.
void write_obj(const std::string& path, const Mesh& mesh);
/// …with `comment_lines` as `# ` lines at the top (what the file is: "layout: remeshed at …").
void write_obj(const std::string& path, const Mesh& mesh, const std::vector<std::string>& comment_lines);

/// Writes a binary little-endian PLY with double vertex coordinates, optionally with a per-face
/// colour (#F × 3, 0–255). Written atomically. Throws IoError.
void write_ply(const std::string& path, const Mesh& mesh,
               const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3>& face_colours = {});

/// Chooses the writer by extension (.obj or .ply); throws InvalidInput for anything else.
void write_mesh(const std::string& path, const Mesh& mesh);
/// …with `comment_lines` at the top (OBJ `# ` lines, PLY `comment` lines).
void write_mesh(const std::string& path, const Mesh& mesh, const std::vector<std::string>& comment_lines);

}  // namespace tessella
