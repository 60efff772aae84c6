#pragma once
#include <string>

#include "cli/common.h"
#include "formats/run_folder.h"
#include "optimize/panelization.h"

namespace tessella {

/// Writes a run folder (docs/design.md (first design §6)) for `panels` at `output`, staged and swapped in whole.
void write_run_output(const std::string& output, const Panelization& panels, const RunInfo& info);

/// RunInfo fields common to every command that makes a run folder.
RunInfo make_run_info(const LoadedInput& input, const std::string& options_json, const Tolerance& tolerance);

}  // namespace tessella
