#pragma once
#include <string>

#include "fabricate/package.h"
#include "package/run_folder.h"

namespace tessella {

/// Reads a package folder (docs/architecture.md §5) written by write_run_folder + write_package_tables: the
/// run files through read_run_folder (with all its checks), then the package columns of
/// panels.csv, types.csv's template_dev, joints.csv, nodes.csv, members.csv and audit.json (an
/// audit.json from before its repeat figures gets them from panels.csv's types, repeat_share).
/// Package::run is rationalization.json; Package::job gets the input and units of the run; the exporters' settings are not stored in the
/// tables. Throws InvalidInput "FILE: problem" for missing files or columns, unparsable numbers,
/// unknown panel or member IDs, sequences that are not 1…#F, and indices out of range.
Package read_package(const std::string& folder);

}  // namespace tessella
