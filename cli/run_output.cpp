#include "cli/run_output.h"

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
  info.input_diagonal = bounding_box_diagonal(input.mesh);
  info.units = input.units;
  info.tolerance = tolerance;
  return info;
}

}  // namespace tessella
