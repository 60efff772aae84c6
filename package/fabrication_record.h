#pragma once
#include <filesystem>

#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "fabricate/package.h"
#include "package/write_package.h"

namespace tessella {

inline constexpr const char* kFabricationRecordName = "fabrication.json";

/// What a package was made with beyond its run files (fabrication.json, docs/design.md §4): the
/// options of build_package (with the job: title block, joint, kerf, sheet, date, tool version), of
/// the sheet layouts and of the exporters. With the run files they determine every other file of
/// the package byte for byte, which is how `tessella audit` rebuilds it.
struct FabricationRecord {
  PackageOptions build;  ///< build.job is the package's JobInfo
  CuttingPlanOptions cutting;
  KeyPlanOptions key_plan;
  ExportSettings exports;
};

/// Writes `record` as one JSON object (numbers round-trip exactly) to `path`, atomically.
void write_fabrication_record(const std::filesystem::path& path, const FabricationRecord& record);

/// Reads fabrication.json back. Throws InvalidInput "PATH: problem" for a missing file, a missing or
/// mistyped field, or an unknown unit, DXF version or sheet size; IoError when it cannot be read.
FabricationRecord read_fabrication_record(const std::filesystem::path& path);

}  // namespace tessella
