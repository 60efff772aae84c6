#pragma once
#include <string>
#include <vector>

#include "fabricate/package.h"

namespace tessella {

/// What `tessella audit PKG [--tolerance T]` (docs/design.md §4) and the Python
/// binding's audit() check.
struct AuditPackageOptions {
  std::string package_folder;
  std::string tolerance = {};  ///< empty: the absolute ε stored in the package's audit.json
};

struct PackageAudit {
  AuditSummary summary;               ///< recomputed from the files
  std::vector<Joint> joints;          ///< recomputed, in joints.csv order
  LengthUnit units = LengthUnit::m;
  std::vector<std::string> differences;  ///< one line per file, row and field that disagree with the rebuild
  int files_compared = 0;                ///< files of the rebuilt package compared with the stored ones
};

/// Rebuilds the package from its base files alone (docs/design.md §4): the run files surface.obj,
/// panels.csv (face, type, corners), types.csv and rationalization.json, and the options recorded
/// in fabrication.json, through make_package and write_package_contents into a scratch folder in
/// the system's temporary folder (removed however the audit ends). Then
/// compares every rebuilt file with the stored one (compare_folder_files: CSV by field, JSON by
/// key, the rest by bytes), checks fabrication.json's run figures against rationalization.json, and
/// checks tessella-manifest.json (it lists exactly the rebuilt files, with the stored files'
/// SHA-256). `summary` is the rebuilt audit, or with `tolerance` the joint audit at that ε. A
/// package without fabrication.json (written before it existed) gets the recheck of joints.csv and
/// audit.json from panels.csv only, and one difference saying the rest cannot be verified. Throws
/// InvalidInput / IoError for a missing or malformed base file (exit 2).
PackageAudit audit_package(const AuditPackageOptions& options);

}  // namespace tessella
