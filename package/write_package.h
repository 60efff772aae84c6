#pragma once
#include <cstdint>
#include <filesystem>

#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "fabricate/package.h"
#include "package/run_folder.h"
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
  TypeSheets type_sheets = TypeSheets::packed;  ///< drawing set: several types per sheet, or one
};

/// The sheet layouts the drawings are written from, computed by fabricate before writing
/// (cutting_plan with the sheet trim, key_plan on the drawing area of the sheet size).
struct PackageLayouts {
  CuttingPlan cutting_plan;
  KeyPlan key_plan;
  CuttingPlanOptions cutting_options;  ///< what cutting_plan was computed with (fabrication.json)
  KeyPlanOptions key_options;          ///< what key_plan was computed with (fabrication.json)
};

/// cutting_plan and key_plan of `package` with these options, kept beside them.
PackageLayouts package_layouts(const Package& package, const CuttingPlanOptions& cutting, const KeyPlanOptions& key);

/// Writes the package's drawings/ (set.pdf and per type SVG + DXF), cutting/, assembly.glb,
/// assembly.ifc (unless settings.ifc is false), schedule.xlsx and report.html into `folder`,
/// schedule.xlsx beside the others on TBB's threads (each writer owns its files, so the bytes do
/// not depend on the thread count). Throws what the writers throw.
void write_package_exports(const std::filesystem::path& folder, const Package& package,
                           const PackageLayouts& layouts, const ExportSettings& settings);

/// Writes a whole package folder (docs/design.md §4) into `folder`, which must exist and be
/// empty: the run files of package.run with its panelization (write_run_folder), the tables
/// (write_package_tables), the exports (write_package_exports) and fabrication.json, the options
/// that with the run files determine every other file (write_fabrication_record).
void write_package_contents(const std::filesystem::path& folder, const Package& package,
                            const PackageLayouts& layouts, const ExportSettings& settings);

/// write_package_contents staged beside `output`, with its tessella-manifest.json, and swapped in
/// whole only when complete (write_owned_folder): an existing package is replaced at once or kept,
/// and files a user added to it are carried over. Throws InvalidInput when `output` is a folder
/// that is not tessella's, IoError naming `output` when it cannot be written, and what the writers
/// throw (nothing is left then).
/// `replace_changed` (--force): replace files of an existing package that changed since it was written.
void write_package(const std::filesystem::path& output, const Package& package,
                   const PackageLayouts& layouts, const ExportSettings& settings, bool replace_changed = false);

}  // namespace tessella
