#pragma once
#include <string>

#include "core/mesh.h"
#include "fabricate/package.h"

namespace CLI {
class App;
}

namespace tessella {

/// `tessella fabricate RUN … -o PKG` (docs/design.md (first design §7)). Lengths as text with a unit ("12mm").
/// Options shared with `tessella run` are added to a command by add_fabrication_flags.
struct FabricateOptions {
  std::string run_folder;
  std::string output;
  std::string joint = "12mm";
  std::string kerf = "3mm";
  std::string sheet = "3210x6000mm";
  std::string project = "tessella";
  std::string glass_thickness = "10mm";
  std::string dxf_version = "r2000";   ///< r2000 or r12
  bool gpu_instancing = false;
  bool ifc = true;                      ///< write assembly.ifc (`--no-ifc` skips it)
  std::string member_section = "60x120mm";  ///< WIDTHxDEPTH of the members in assembly.ifc
  std::string member_tolerance = "1mm";
  std::string tolerance;                ///< empty: the run's own (rationalization.json)
  std::string joint_min;                ///< glass-to-glass joint width allowed; empty: half the joint
  std::string joint_max;                ///< …and at most; empty: one and a half times the joint
  // Drawing set and title blocks; empty text: from the project file, or blank.
  std::string sheet_size = "A1";        ///< A0, A1, A2 or A3 (landscape) for drawings/set.pdf
  std::string project_file;             ///< JSON with title-block facts (read_project_file)
  std::string client, revision, drawn_by, checked_by, drawing_prefix, glass_makeup;
  std::string date;                     ///< YYYY-MM-DD; else the file's, SOURCE_DATE_EPOCH's or today's (UTC)
  std::string sheet_trim = "0mm";       ///< clear border along stock-sheet edges
  int zone_size = 100;                  ///< panels per installation zone
  int threads = 0;                      ///< TBB worker threads, 0: all cores; outputs do not depend on it
  bool quiet = false;
};

struct FabricateResult {
  Package package;
  bool pass = true;  ///< the joint audit passed; the CLI exits 1 otherwise
  int open_seam_edges = 0;  ///< the run's input had open seams: joints no audit sees (warned)
};

/// Reads and validates the run folder, builds the package (build_package) and writes the package
/// folder of docs/design.md (first design §6), staged and swapped in whole: the run files (types renumbered T01 … as
/// in §5), the tables and the exports (formats/write_package). The package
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
void add_drawing_set_flags(CLI::App& command, FabricateOptions& options);

}  // namespace tessella
