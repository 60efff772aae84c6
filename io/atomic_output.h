#pragma once
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "io/staging_registry.h"

namespace tessella {

/// Writes a file through `write` into a temporary name in the same folder and renames it over
/// `path` only when complete, so an existing file is never half-overwritten. Throws IoError naming
/// the path when the folder is missing or not writable, `path` is a folder, or writing fails.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write, bool binary = false);

/// The same for content already in memory.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The same for writers that can only write to a file name (libxlsxwriter, dxflib): `write`
/// gets a temporary name in the same folder, which is renamed over `path` once `write` returns,
/// or removed when it throws.
void write_file_atomically_by_name(const std::filesystem::path& path,
                                   const std::function<void(const std::filesystem::path& temporary)>& write);

/// Staging names carry the process's id and a token drawn at random once per process (16 hex
/// digits), so that no name a user gives a backup (`.pkg.old-2024`, `.roof.obj.old-31337`) is ever
/// taken for one of tessella's.
inline constexpr std::size_t kStagingTokenLength = 16;
const std::string& staging_token();

/// `.NAME.KIND-PID-TOKENSUFFIX` beside `path` (KIND "tmp" or "old").
std::filesystem::path staging_sibling(const std::filesystem::path& path, const std::string& kind,
                                      const std::string& suffix = "");

/// The record that proves a staging folder tessella's: a file of this name inside it holding the
/// folder's own name. It is removed before the folder becomes an output, and manifests skip it.
inline constexpr const char* kStagingMarker = ".tessella-staging";
/// Writes the marker into `folder`, a staging folder just made. Throws IoError.
void mark_staging_folder(const std::filesystem::path& folder);

/// Removes the staging folders beside `path` (`.NAME.tmp-PID-TOKEN…`, `.NAME.old-PID-TOKEN…`) that
/// processes no longer running left (killed, or the machine went down), and only those its marker
/// proves tessella's; those of live processes, a user's look-alikes and loose files are left alone.
void remove_stale_staging(const std::filesystem::path& path);

/// Assembles an output folder under a marked temporary sibling (`.NAME.tmp-PID-TOKEN`) and swaps it in on
/// commit(); an existing folder is replaced whole only then, in one atomic exchange (Linux
/// renameat2 RENAME_EXCHANGE; two renames where the filesystem lacks it), so the path never goes
/// missing. Destroyed without commit(), it removes
/// what it staged. The constructor throws IoError when `path` exists and is a file, or its parent is
/// missing or not writable. Stale staging folders of dead processes are removed on construction.
class StagedFolder {
 public:
  explicit StagedFolder(const std::filesystem::path& path);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write the folder's files until commit().
  const std::filesystem::path& staging() const { return staging_; }
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path staging_;
  bool committed_ = false;
  std::unique_ptr<StagingRegistration> registration_;  ///< staging_, removed on a signal
};

/// A set of files that appear together or not at all (`tessella fair`'s mesh and error files):
/// stage(PATH) names a temporary sibling (`.NAME.tmp-PID-TOKEN-N-set…`, PATH's extension kept, so writers
/// that go by extension still work) to write to; commit() renames every one over its PATH, and
/// should a rename fail, puts back the files already replaced. Destroyed without commit(), it
/// removes what it staged (a killed process leaves its loose files: no record proves them ours).
/// stage() throws IoError like write_file_atomically.
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  std::filesystem::path stage(const std::filesystem::path& path);
  void commit();

 private:
  struct Entry {
    std::filesystem::path path, staged, backup;
  };
  std::vector<Entry> entries_;
  std::vector<std::unique_ptr<StagingRegistration>> registrations_;  ///< staged and backup names
  bool committed_ = false;
};

}  // namespace tessella
