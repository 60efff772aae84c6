#pragma once
#include "fabricate/package.h"
#include "package/fabrication_record.h"
#include "package/run_folder.h"
#include "package/write_package.h"

namespace tessella {

/// A package and its sheet layouts, ready for write_package.
struct MadePackage {
  Package package;
  PackageLayouts layouts;
};

/// The package of `run` made with `record`, exactly as `tessella fabricate` makes it: build_package
/// with record.build, the run's history, sweep, per-vertex surface deviations and layout record, and the sheet
/// layouts with record.cutting and record.key_plan. `tessella audit` (audit_package) rebuilds a
/// package with it, and the Python binding's fabricate makes one. Throws what build_package throws.
MadePackage make_package(const RunFolder& run, const FabricationRecord& record);

}  // namespace tessella
