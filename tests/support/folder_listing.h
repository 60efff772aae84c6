#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace tessella::testing {

/// The names of the entries directly in `dir` (hidden ones included), sorted: what a test expects
/// a folder to hold after a write, with no temporary left beside the result.
inline std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace tessella::testing
