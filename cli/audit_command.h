#pragma once
#include <string>
#include <vector>

#include "fabricate/package.h"

namespace tessella {

/// `tessella audit PKG [--tolerance T]` (docs/design.md (first design §7)).
struct AuditCommandOptions {
  std::string package_folder;
  std::string tolerance = {};  ///< empty: the absolute ε stored in the package's audit.json
};

struct AuditCommandResult {
  AuditSummary summary;               ///< recomputed from the files
  std::vector<Joint> joints;          ///< recomputed, in joints.csv order
  LengthUnit units = LengthUnit::m;
  std::vector<std::string> differences;  ///< where joints.csv / audit.json disagree with the recomputation
};

/// Recomputes the joint audit from the package files alone: read_package, then audit_joints on the
/// corners, IDs and sequence of panels.csv over the topology of surface.obj, with the run's
/// diagonal and surface deviation. The stored joints.csv and audit.json are compared with the
/// result (exactly: the same inputs give the same numbers) and each disagreement listed. Throws
/// InvalidInput / IoError for a missing or malformed package (exit 2).
AuditCommandResult run_audit(const AuditCommandOptions& options);

}  // namespace tessella
