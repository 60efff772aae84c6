#pragma once
#include <filesystem>
#include <functional>

namespace tessella::internal {

/// For libraries that write to a file name themselves (dxflib): calls `write` with a temporary
/// path in the folder of `path` and renames it over `path` only when `write` returned, so an
/// existing file is never half-overwritten. Throws IoError naming `path` when its folder is
/// missing or not writable, `path` is a folder, or the rename fails; the temporary file is
/// removed when `write` throws (the exception passes on).
void write_through_temp_path(const std::filesystem::path& path,
                             const std::function<void(const std::filesystem::path& temp)>& write);

}  // namespace tessella::internal
