#pragma once
#include <string>

#include "fabricate/package.h"
#include "package/fabrication_record.h"
#include "package/run_folder.h"

namespace tessella {

/// A fabrication as its user states it: the flags of `tessella fabricate` (docs/design.md
/// §5) as data, lengths as text with a unit ("12mm"). The CLI and the Python binding both
/// fill it and turn it into a FabricationRecord with the functions below, so that the same run and
/// settings give byte-identical package folders whichever wrote them.
struct FabricationSettings {
  std::string joint = "12mm";
  std::string kerf = "3mm";
  std::string sheet = "3210x6000mm";  ///< stock sizes WIDTHxHEIGHT, comma-separated, jumbo first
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
  std::string type_sheets = "packed";   ///< packed (several types per sheet) or one (a sheet per type)
  std::string project_file;             ///< JSON with title-block facts (read_project_file)
  std::string client, revision, drawn_by, checked_by, drawing_prefix, glass_makeup;
  std::string status;                   ///< issue status ("FOR CONSTRUCTION"); else the project file's, else PRELIMINARY
  std::string date;                     ///< YYYY-MM-DD; else the file's, SOURCE_DATE_EPOCH's or today's (UTC)
  std::string sheet_trim = "20mm";      ///< trim kept clear along stock-sheet edges (float edges are cut off)
  int zone_size = 100;                  ///< panels per installation zone
};

/// The settings parsed and checked, before any run is read.
struct FabricationPlan {
  JobInfo job;                      ///< lengths, sheet and title block; the run fills input and units
  double member_tolerance_mm = 1.0;
  double joint_min_mm = -1.0, joint_max_mm = -1.0;  ///< -1: from the joint width
  double sheet_trim_mm = 0.0;
  ExportSettings exports;           ///< DXF flavour, instancing, IFC, member section, time stamp, sheet size
};

/// Parses and checks every setting: lengths (non-negative; glass thickness and joint_max
/// positive), the sheet list (WIDTHxHEIGHT[,WIDTHxHEIGHT…]) and member section WIDTHxDEPTH, DXF
/// version, sheet size, type sheets, zone size, title-block text (one line each; the revision and
/// status fall back to the project file's, the revision then to the last of its revisions), the
/// project file, the issue date (the setting, else the
/// project file's, else SOURCE_DATE_EPOCH's, else today's in UTC) and SOURCE_DATE_EPOCH. Throws
/// InvalidInput with the CLI's messages, which name its flags (`--joint '…': …`). The tolerance is
/// parsed by fabrication_record, in the run's units.
FabricationPlan plan_fabrication(const FabricationSettings& settings);

/// Everything `run`'s package is made with (make_package): ε from settings.tolerance or else the
/// run's, the run's diagonal, surface deviations and surface tolerance, the mirror allowance of
/// its options, the job of `plan` with the input's file name, SHA-256 and units, the cutting plan
/// with the sheet trim and the key plan on the drawing area of the sheet size. Throws InvalidInput
/// for a bad tolerance.
FabricationRecord fabrication_record(const RunFolder& run, const FabricationSettings& settings,
                                     const FabricationPlan& plan);

/// Whether a run's options JSON (rationalization.json) lets panels be turned over: false when it
/// says allow_mirror false (or no_mirror true); true when it says nothing.
bool run_allows_mirror(const std::string& options_json);

}  // namespace tessella
