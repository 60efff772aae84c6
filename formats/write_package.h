#pragma once
#include <cstdint>
#include <filesystem>

#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "fabricate/package.h"
#include "formats/run_folder.h"
#include "formats/write_drawing_set_pdf.h"
#include "formats/write_drawings.h"

namespace tessella {

/// Settings of the exporters that are not part of the package data.
struct ExportSettings {
  DxfVersion dxf_version = DxfVersion::r2000;
  bool gpu_instancing = false;
  bool ifc = true;                  ///< write assembly.ifc
  double member_width_mm = 60.0, member_depth_mm = 120.0;
  std::int64_t timestamp_unix = 0;  ///< assembly.ifc's FILE_NAME time stamp (SOURCE_DATE_EPOCH)
  SheetSize sheet_size = SheetSize::a1;
};

/// The sheet layouts the drawings are written from, computed by fabricate before writing
/// (cutting_plan with the sheet trim, key_plan on the drawing area of the sheet size).
struct PackageLayouts {
  CuttingPlan cutting_plan;
  KeyPlan key_plan;
};

/// Writes the package's drawings/ (set.pdf and per type SVG + DXF), cutting/, assembly.glb,
/// assembly.ifc (unless settings.ifc is false), schedule.xlsx and report.html into `folder`,
/// schedule.xlsx beside the others on TBB's threads (each writer owns its files, so the bytes do
/// not depend on the thread count). Throws what the writers throw.
void write_package_exports(const std::filesystem::path& folder, const Package& package,
                           const PackageLayouts& layouts, const ExportSettings& settings);

/// Writes a whole package folder (docs/design.md §6) into `folder`, which must exist and be
/// empty: the run files of `run` with the package's panelization (write_run_folder), the tables
/// (write_package_tables) and the exports (write_package_exports).
void write_package_contents(const std::filesystem::path& folder, const Package& package, const RunInfo& run,
                            const PackageLayouts& layouts, const ExportSettings& settings);

/// write_package_contents staged beside `output` and swapped in whole only when complete
/// (StagedFolder): an existing package is replaced at once or kept. Throws IoError naming
/// `output` when it cannot be written, and what the writers throw (nothing is left then).
void write_package(const std::filesystem::path& output, const Package& package, const RunInfo& run,
                   const PackageLayouts& layouts, const ExportSettings& settings);

}  // namespace tessella
