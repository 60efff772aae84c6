#include "package/load_input.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "core/errors.h"
#include "core/shown_number.h"
#include "core/find_open_seams.h"
#include "core/validate_mesh.h"
#include "core/weld_vertices.h"
#include "io/file_sha256.h"
#include "formats/read_mesh.h"

namespace tessella {
namespace {

// Recorded now, reported by the caller once the input is accepted: a refused input gets one line, the error.
void warn(LoadedInput& input, const std::string& warning) { input.warnings.push_back("warning: " + warning); }

// Merges coincident vertices of any format (an OBJ triangle soup gave 0 joints and a PASS) and
// drops vertices no face uses, so that stray points do not set the diagonal (issue 20).
void weld_input(LoadedInput& input, const Mesh& read, const LoadInputOptions& options) {
  double tolerance = -1.0;  // off
  if (options.weld != "off")
    tolerance = parse_tolerance_option("--weld", options.weld, input.units).absolute(used_bounding_box_diagonal(read));
  WeldResult welded = weld_vertices(read, {.tolerance = tolerance});
  input.mesh = std::move(welded.mesh);
  input.vertex_of_file_vertex = std::move(welded.new_index);
  input.welded_vertices = welded.merged_vertices;
  input.unreferenced_vertices = welded.unreferenced_vertices;
  if (welded.merged_vertices > 0)
    input.warnings.push_back("welded " + std::to_string(welded.merged_vertices) + " coincident vertices (within " +
                             shown_number(tolerance, 3) + " " + options.units + ", --weld " + options.weld + ")");
  if (welded.unreferenced_vertices > 0)
    warn(input,
         std::to_string(welded.unreferenced_vertices) + " vertices used by no face are dropped; the bounding box " +
             "and relative tolerances are of the " + std::to_string(input.mesh.V.rows()) + " used ones");
}

}  // namespace

LoadedInput prepare_input(const Mesh& read, const std::string& path, const LoadInputOptions& options) {
  LoadedInput input;
  input.path = path;
  input.units = parse_length_unit(options.units);
  try {
    check_coordinates(read);  // before welding: the message names the file's own vertex
  } catch (const InvalidInput& error) {
    throw InvalidInput(path + ": " + error.what());
  }
  weld_input(input, read, options);
  std::string after_weld;
  if (input.welded_vertices > 0)
    after_weld = " (after welding " + std::to_string(input.welded_vertices) +
                 " vertices, which renumbers them; --weld off keeps them apart)";
  try {
    ValidatedMesh validated = validate_mesh(input.mesh, {.max_faces = options.max_faces});
    input.topology = std::move(validated.topology);
    for (const std::string& warning : validated.warnings) warn(input, warning);
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    // Edges are named by vertex numbers, which welding and dropping unused vertices changed.
    if (after_weld.empty() && input.unreferenced_vertices > 0 && message.find("edge (") != std::string::npos)
      after_weld = " (vertex numbers count only the vertices faces use)";
    throw InvalidInput(path + ": " + message + after_weld);
  }
  const double gap = options.seam_gap_mm / (1000.0 * metres_per_unit(input.units));
  const OpenSeams seams = find_open_seams(input.mesh, input.topology, gap);
  input.open_seam_edges = seams.edge_count();
  input.open_seam_gap = seams.widest_gap;
  if (seams.edge_count() > 0)
    warn(input,
         std::to_string(seams.edge_count()) + " boundary edges lie along another boundary edge within " +
             shown_number(options.seam_gap_mm, 3) + " mm (widest gap " + shown_number(seams.widest_gap * 1000.0 * metres_per_unit(input.units), 3) +
             " mm): an open seam, whose joints are not checked; close it in the model or weld it (--weld 1mm)");
  return input;
}

LoadedInput load_input(const std::string& path, const LoadInputOptions& options) {
  const LengthUnit units = parse_length_unit(options.units);
  // glTF is metres by definition (glTF 2.0 §3.1). An explicit other unit contradicts the file:
  // honouring it would make the package disagree with every glTF viewer, ignoring it would drop
  // an option the user gave, so it is refused.
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if ((extension == ".gltf" || extension == ".glb") && units != LengthUnit::m)
    throw InvalidInput(path + ": glTF is in metres by definition; --units " + options.units +
                       " does not apply (omit --units, or convert the file)");
  LoadedInput input =
      prepare_input(read_mesh(path, {.triangulate = options.triangulate, .max_faces = options.max_faces}), path, options);
  input.sha256 = file_sha256(path);
  return input;
}

RunRecord make_run_info(const LoadedInput& input, const std::string& options_json, const Tolerance& tolerance) {
  RunRecord info;
  info.options_json = options_json;
  info.input_path = input.path;
  info.input_sha256 = input.sha256;
  info.input_faces = static_cast<int>(input.mesh.F.rows());
  info.input_diagonal = used_bounding_box_diagonal(input.mesh);
  info.units = input.units;
  info.tolerance = tolerance;
  info.welded_vertices = input.welded_vertices;
  info.unreferenced_vertices = input.unreferenced_vertices;
  info.open_seam_edges = input.open_seam_edges;
  info.open_seam_gap = input.open_seam_gap;
  info.input_warnings = input.warnings;
  return info;
}

}  // namespace tessella
