#pragma once
#include <filesystem>

#include "package/run_folder.h"
#include "optimize/panelization.h"

namespace tessella {

/// Writes the run folder (docs/architecture.md §4) of `panels` and `info` at `output`
/// through write_owned_folder: staged, with its tessella-manifest.json, files a user added kept,
/// swapped in whole. `tessella rationalize`, `cluster` and the Python binding's write_run_folder
/// write run folders with it. Throws InvalidInput when `output` is not tessella's to replace.
/// `replace_changed` (--force): replace files of an existing run folder that changed since it was written.
void write_run_output(const std::filesystem::path& output, const Panelization& panels, const RunRecord& info,
                      bool replace_changed = false);

}  // namespace tessella
