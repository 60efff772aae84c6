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

/// Removes the hidden siblings of `path` (`.NAME.tmp-PID…`, `.NAME.old-PID…`) left by processes that
/// no longer run (killed, or the machine went down); those of live processes are left alone.
void remove_stale_staging(const std::filesystem::path& path);

/// Assembles an output folder under a temporary sibling name (`.NAME.tmp-PID`) and swaps it in on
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
/// stage(PATH) names a temporary sibling (`.NAME.tmp-PID-set…`, PATH's extension kept, so writers
/// that go by extension still work) to write to; commit() renames every one over its PATH, and
/// should a rename fail, puts back the files already replaced. Destroyed without commit(), it
/// removes what it staged. stage() throws IoError like write_file_atomically; stale staged files of
/// dead processes are removed.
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
