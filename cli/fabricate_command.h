#pragma once
#include <string>

#include "core/mesh.h"
#include "fabricate/package.h"
#include "package/fabrication_settings.h"

namespace CLI {
class App;
}

namespace tessella {

/// `tessella fabricate RUN … -o PKG` (docs/architecture.md §2). Lengths as text with a unit ("12mm").
/// Options shared with `tessella run` are added to a command by add_fabrication_flags.
/// The settings live in the library (package/fabrication_settings.h) so that the Python binding
/// builds and writes a package exactly as this command does.
struct FabricateOptions : FabricationSettings {
  std::string run_folder;
  std::string output;
  int threads = 0;                      ///< TBB worker threads, 0: all cores; outputs do not depend on it
  bool quiet = false;
  bool force = false;                   ///< replace package files that changed since tessella wrote them
};

struct FabricateResult {
  Package package;
  bool pass = true;  ///< the joint audit passed; the CLI exits 1 otherwise
};

/// Reads and validates the run folder, builds the package (build_package) and writes the package
/// folder of docs/architecture.md §5, staged and swapped in whole: the run files (types renumbered T01 … as
/// in docs/design.md §8.1), the tables and the exports (formats/write_package). The package
/// is written and marked FAIL in audit.json when the audit fails. Options are checked and the run
/// read before anything is created. Throws InvalidInput / IoError (exit 2, nothing written).
FabricateResult run_fabricate(const FabricateOptions& options);

/// The checks of run_fabricate that need no run folder (lengths, sheet, DXF version, output
/// path), so that `tessella run` rejects bad fabrication options before rationalizing. Throws
/// InvalidInput.
void check_fabricate_options(const FabricateOptions& options);

/// Refuses (InvalidInput naming `input_path`, the face and the likely fix: --units, --sheet,
/// --joint) an input with a face that, cut with the joint inset, fits the stock sheet in no
/// edge-aligned placement: `tessella run` checks this right after reading the mesh, before the
/// long work, instead of failing in the cutting plan at the end.
void check_input_fits_sheet(const FabricateOptions& options, const Mesh& mesh, LengthUnit units,
                            const std::string& input_path);

/// The line `fabricate` and `run` print when the run's input had open seams.
std::string open_seam_warning(int edges);

/// The drawing-set and title-block flags (--sheet-size, --project-file, --client, --revision,
/// --drawn-by, --checked-by, --drawing-prefix, --date, --glass-makeup, --sheet-trim, --zone-size).
/// The package flags `fabricate` and `run` share: joint and its range, kerf, sheet, glass, DXF,
/// glb, IFC, members and the drawing set's title block.
void add_package_flags(CLI::App& command, FabricateOptions& options);
void add_drawing_set_flags(CLI::App& command, FabricateOptions& options);

}  // namespace tessella
