#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace tessella {

struct FolderComparisonOptions {
  /// Numbers in CSV and JSON files agree when |a − b| ≤ absolute_tolerance (in the file's own unit:
  /// m, mm, degrees) + 8 units in the last place of the larger: the rebuild repeats the same
  /// arithmetic, so this only absorbs the last digit, and never grows with a coordinate's size.
  double absolute_tolerance = 1e-9;
  int max_differences_per_file = 10;  ///< then one line "… and N more"
};

/// Compares each of `files` (relative, '/'-separated) in `stored` with the same file in
/// `recomputed`: CSV field by field (rows matched by their first column where it is the rebuilt
/// table's key, a missing, extra, duplicated or moved row named; else row by row with the row count
/// checked), JSON key by key, every other file byte for byte. Numbers
/// within the tolerance agree. Returns one line per difference, naming the file, the row (stored
/// line number and key) and the field: "joints.csv line 14 (J00013) dev_mm: stored 3.1, recomputed
/// 2.9". Empty: every file agrees. Throws IoError when a recomputed file cannot be read.
std::vector<std::string> compare_folder_files(const std::filesystem::path& stored,
                                              const std::filesystem::path& recomputed,
                                              const std::vector<std::string>& files,
                                              const FolderComparisonOptions& options = {});

}  // namespace tessella
