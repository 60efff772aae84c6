#include "formats/internal/draw_temp_path.h"

#include <unistd.h>

#include <atomic>
#include <string>

#include "core/errors.h"

namespace tessella::internal {

void write_through_temp_path(const std::filesystem::path& path,
                             const std::function<void(const std::filesystem::path& temp)>& write) {
  namespace fs = std::filesystem;
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw IoError(path.string() + ": folder does not exist");
  if (fs::is_directory(path, ec)) throw IoError(path.string() + ": is a folder, not a file");
  // Unique per process and call, so parallel writers in one folder never share a temporary.
  static std::atomic<unsigned> counter{0};
  const fs::path temp = folder / ("." + path.filename().string() + ".tmp-" +
                                  std::to_string(::getpid()) + "-" + std::to_string(counter++));
  try {
    write(temp);
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw IoError(path.string() + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace tessella::internal
