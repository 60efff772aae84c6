#include "cli/run_output.h"

#include "core/weld_vertices.h"
#include "formats/owned_output_folder.h"

namespace tessella {

void write_run_output(const std::string& output, const Panelization& panels, const RunInfo& info) {
  write_owned_folder(output, FolderKind::run, [&](const std::filesystem::path& staging) {
    write_run_folder(staging.string(), {panels, info});
  });
}

RunInfo make_run_info(const LoadedInput& input, const std::string& options_json, const Tolerance& tolerance) {
  RunInfo info;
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
