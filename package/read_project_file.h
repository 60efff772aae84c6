#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fabricate/package.h"
#include "io/iso_date.h"

namespace tessella {

/// The title-block facts of a project file (`--project-file project.json`): a JSON object whose
/// keys are all optional — the strings project, client, drawing_prefix, revision, date (ISO
/// "YYYY-MM-DD"), status ("FOR CONSTRUCTION"), drawn_by, checked_by, glass_makeup, and
/// `revisions`, the revision history oldest first: a list of objects {revision, date,
/// description}, each key a string and required. Unknown keys are refused so that a typo does not
/// silently leave a field blank.
struct ProjectFile {
  std::optional<std::string> project, client, drawing_prefix, revision, date, status, drawn_by, checked_by,
      glass_makeup;
  std::vector<Revision> revisions;
};

/// A project file holds a few lines of title-block text; anything larger is not one.
inline constexpr std::uintmax_t kMaxProjectFileBytes = 256 * 1024;

/// Reads and checks a project file. Throws IoError when it cannot be read, InvalidInput naming
/// the file and key when it is missing, not a regular file (a FIFO, /dev/zero), larger than
/// kMaxProjectFileBytes, not a JSON object, a value is not a string, a key is unknown, a
/// revision is not an object of the three strings, or a date is not a valid YYYY-MM-DD.
ProjectFile read_project_file(const std::filesystem::path& path);

}  // namespace tessella
