#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace tessella {

struct FolderComparisonOptions {
  /// Numbers in CSV and JSON files agree when |a − b| ≤ relative_tolerance · max(1, |a|, |b|): the
  /// rebuild repeats the same arithmetic, so this only absorbs last-digit noise.
  double relative_tolerance = 1e-9;
  int max_differences_per_file = 10;  ///< then one line "… and N more"
};

/// Compares each of `files` (relative, '/'-separated) in `stored` with the same file in
/// `recomputed`: CSV field by field (rows matched by their first column; a missing, extra,
/// duplicated or moved row is named), JSON key by key, every other file byte for byte. Numbers
/// within the tolerance agree. Returns one line per difference, naming the file, the row (stored
/// line number and key) and the field: "joints.csv line 14 (J00013) dev_mm: stored 3.1, recomputed
/// 2.9". Empty: every file agrees. Throws IoError when a recomputed file cannot be read.
std::vector<std::string> compare_folder_files(const std::filesystem::path& stored,
                                              const std::filesystem::path& recomputed,
                                              const std::vector<std::string>& files,
                                              const FolderComparisonOptions& options = {});

}  // namespace tessella
