#pragma once
#include <filesystem>
#include <mutex>

namespace tessella {

/// Keeps a hidden staging path (`.NAME.tmp-PID…`, a folder or a file) on the process's list from
/// construction to destruction (or release()), so that a termination signal can remove what is not
/// finished (remove_staging_for_exit). Register a path before creating it. Thread-safe.
class StagingRegistration {
 public:
  StagingRegistration() = default;
  explicit StagingRegistration(const std::filesystem::path& path);
  ~StagingRegistration() { release(); }
  StagingRegistration(const StagingRegistration&) = delete;
  StagingRegistration& operator=(const StagingRegistration&) = delete;

  /// Takes the path off the list (it was committed or removed).
  void release();

 private:
  long id_ = 0;  ///< 0: none
};

/// Held around the renames of a commit, so that the removal on a signal never sees half of one
/// (the old folder moved aside, the new one not yet in).
std::unique_lock<std::mutex> staging_commit_lock();

/// For the signal thread only, just before the process ends: removes every listed path (a second
/// pass catches a folder that a writer thread made again meanwhile) and keeps the list locked, so
/// that no staging or commit starts afterwards.
void remove_staging_for_exit();

}  // namespace tessella
