#include "package/write_run_output.h"

#include "package/owned_output_folder.h"

namespace tessella {

void write_run_output(const std::filesystem::path& output, const Panelization& panels, const RunRecord& info,
                      bool replace_changed) {
  write_owned_folder(
      output, FolderKind::run,
      [&](const std::filesystem::path& staging) { write_run_folder(staging.string(), {panels, info}, panel_table(panels)); },
      replace_changed);
}

}  // namespace tessella
