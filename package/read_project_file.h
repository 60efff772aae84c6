#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "io/iso_date.h"

namespace tessella {

/// The title-block facts of a project file (`--project-file project.json`): a JSON object whose
/// keys are all optional strings — project, client, drawing_prefix, revision, date (ISO
/// "YYYY-MM-DD"), drawn_by, checked_by, glass_makeup. Unknown keys are refused so that a typo does
/// not silently leave a field blank.
struct ProjectFile {
  std::optional<std::string> project, client, drawing_prefix, revision, date, drawn_by, checked_by,
      glass_makeup;
};

/// Reads and checks a project file. Throws IoError when it cannot be read, InvalidInput naming
/// the file and key when it is not a JSON object, a value is not a string, a key is unknown, or
/// the date is not a valid YYYY-MM-DD.
ProjectFile read_project_file(const std::filesystem::path& path);

}  // namespace tessella
