#include "io/atomic_output.h"

#include <fcntl.h>  // AT_FDCWD
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>  // renameat2, RENAME_EXCHANGE (glibc 2.28, _GNU_SOURCE)
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/errors.h"
#include "io/staging_registry.h"

namespace tessella {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& problem) {
  throw IoError(path.string() + ": " + problem);
}

fs::path parent_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// The folder that will hold `path` must exist, be a folder and be writable by us.
void check_parent(const fs::path& path) {
  const fs::path parent = parent_of(path);
  std::error_code error;
  const fs::file_status status = fs::status(parent, error);
  if (!fs::exists(status)) fail(path, "folder " + parent.string() + " does not exist");
  if (!fs::is_directory(status)) fail(path, parent.string() + " is not a folder");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    fail(path, "folder " + parent.string() + " is not writable (" + std::strerror(errno) + ")");
}

bool process_is_alive(long pid) {
  if (pid <= 0) return false;
  if (pid == ::getpid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

bool is_token(std::string_view text) {
  return text.size() == kStagingTokenLength &&
         std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(c) || (c >= 'a' && c <= 'f'); });
}

// Whether `folder` holds the marker of a staging folder tessella made under this very name.
bool carries_its_marker(const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(folder, error))) return false;
  std::ifstream in(folder / kStagingMarker, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return content == folder.filename().string() + "\n";
}

// Whether `folder` is what a process killed between making it and marking it leaves: empty, or
// holding only a marker cut short (a prefix of the one naming it). It holds nothing of anyone's.
bool is_unmarked_but_vacant(const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(folder, error))) return false;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (it->path().filename() != kStagingMarker || !fs::is_regular_file(fs::symlink_status(it->path(), error)))
      return false;
    std::ifstream in(it->path(), std::ios::binary);
    const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if ((folder.filename().string() + "\n").rfind(content, 0) != 0) return false;
  }
  return !error;
}

// Removes a marked staging folder so that it stays marked until only the marker is left: a process
// killed half-way leaves a folder the next run can still prove tessella's and remove.
void remove_marked(const fs::path& folder) {
  std::error_code error;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    if (it->path().filename() != kStagingMarker) entries.push_back(it->path());
  for (const fs::path& entry : entries) fs::remove_all(entry, error);
  fs::remove_all(folder, error);
}

// Removes `.NAME<marker>PID-TOKEN…` folders beside `path` that a process no longer running made:
// the name carries a pid and a token, and the folder the marker that names it (or nothing at all,
// when the kill came before the marker). Nothing else is touched — a user's `.pkg.old-2024` has no
// token, a stray file no marker.
void remove_stale(const fs::path& path, const std::string& marker) {
  const std::string prefix = "." + path.filename().string() + marker;
  std::error_code error;
  for (fs::directory_iterator it(parent_of(path), error), end; !error && it != end;
       it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    long pid = 0;
    const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
    if (ec != std::errc() || ptr == rest.data() || *ptr != '-') continue;
    const std::string_view token = std::string_view(ptr + 1, rest.data() + rest.size() - (ptr + 1)).substr(0, kStagingTokenLength);
    if (!is_token(token) || process_is_alive(pid)) continue;
    if (carries_its_marker(it->path())) {
      remove_marked(it->path());
    } else if (is_unmarked_but_vacant(it->path())) {
      std::error_code ignored;
      fs::remove(it->path() / kStagingMarker, ignored);
      fs::remove(it->path(), ignored);  // removes only a folder still empty
    }
  }
}

}  // namespace

const std::string& staging_token() {
  static const std::string token = [] {
    std::random_device device;
    char text[kStagingTokenLength + 1];
    std::snprintf(text, sizeof text, "%08x%08x", device(), device());
    return std::string(text);
  }();
  return token;
}

fs::path staging_sibling(const fs::path& path, const std::string& kind, const std::string& suffix) {
  return parent_of(path) /
         ("." + path.filename().string() + "." + kind + "-" + std::to_string(::getpid()) + "-" + staging_token() + suffix);
}

void mark_staging_folder(const fs::path& folder) {
  std::ofstream out(folder / kStagingMarker, std::ios::binary | std::ios::trunc);
  out << folder.filename().string() << "\n";
  if (!out) fail(folder, "cannot write in the folder just made");
}

namespace {

// The old output, moved aside, is marked too; failing to mark it only means a kill now would leave it.
void mark_old_folder(const fs::path& folder) {
  std::ofstream out(folder / kStagingMarker, std::ios::binary | std::ios::trunc);
  out << folder.filename().string() << "\n";
}

}  // namespace

void remove_stale_staging(const fs::path& path) {
  remove_stale(path, ".tmp-");
  remove_stale(path, ".old-");
}

namespace {

std::string temporary_name(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  return staging_sibling(path, "tmp", "-" + std::to_string(counter++)).filename().string();
}

}  // namespace

void write_file_atomically_by_name(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  if (path.filename().empty()) fail(path, "is not a file name");
  check_parent(path);
  std::error_code error;
  if (fs::is_directory(path, error)) fail(path, "is a folder");
  remove_stale(path, ".tmp-");
  const fs::path temporary = parent_of(path) / temporary_name(path);
  const StagingRegistration registration(temporary);
  struct RemoveOnExit {
    const fs::path& file;
    bool armed = true;
    ~RemoveOnExit() {
      std::error_code ignored;
      if (armed) fs::remove(file, ignored);
    }
  } cleanup{temporary};
  write(temporary);
  if (!fs::is_regular_file(temporary, error)) fail(path, "writing failed (no file was written)");
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    fail(path, std::string("cannot replace (") + std::strerror(errno) + ")");
  cleanup.armed = false;
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write,
                           bool binary) {
  write_file_atomically_by_name(path, [&](const fs::path& temporary) {
    std::ofstream out(temporary, binary ? std::ios::out | std::ios::binary | std::ios::trunc
                                        : std::ios::out | std::ios::trunc);
    if (!out) fail(path, std::string("cannot write (") + std::strerror(errno) + ")");
    write(out);
    out.flush();
    if (!out) fail(path, "writing failed (disk full?)");
    out.close();
    if (out.fail()) fail(path, "writing failed (disk full?)");
  });
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
      },
      true);
}

StagedFolder::StagedFolder(const fs::path& path) : path_(path) {
  while (path_.has_filename() == false && path_.has_parent_path() && path_ != path_.root_path())
    path_ = path_.parent_path();  // "out/" names the folder "out"
  if (path_.filename().empty() || path_.filename() == "." || path_.filename() == "..")
    fail(path, "is not a folder name that can be replaced");
  std::error_code error;
  const fs::file_status status = fs::symlink_status(path_, error);
  if (fs::exists(status) && !fs::is_directory(fs::status(path_, error)))
    fail(path_, "exists and is a file, not a folder");
  check_parent(path_);
  remove_stale_staging(path_);
  staging_ = staging_sibling(path_, "tmp");
  registration_ = std::make_unique<StagingRegistration>(staging_);
  fs::remove_all(staging_, error);
  // The user's path is named, not the hidden staging one, which the user never asked for.
  if (!fs::create_directory(staging_, error) || error)
    fail(path_, "cannot create a folder in " + parent_of(path_).string() + " (" + error.message() + ")");
  mark_staging_folder(staging_);
}

StagedFolder::~StagedFolder() {
  if (!committed_) remove_marked(staging_);
}

void StagedFolder::commit() {
  if (committed_) return;
  std::error_code error;
  // The marker goes before the folder becomes the output (a kill in between leaves a staging folder
  // without one, which later runs then leave alone: never too much is removed).
  fs::remove(staging_ / kStagingMarker, error);
  const fs::path old = staging_sibling(path_, "old");
  const StagingRegistration old_registration(old);
  std::unique_lock<std::mutex> lock = staging_commit_lock();
  const bool replacing = fs::exists(fs::symlink_status(path_, error));
  if (replacing) {
    if (!fs::is_directory(fs::status(path_, error)))
      fail(path_, "exists and is a file, not a folder");
    // One atomic exchange: the package path names the old folder, then the new one, and is never
    // missing in between. The old folder ends up under the staging name (a killed process leaves
    // it for remove_stale). Filesystems without RENAME_EXCHANGE get the two-rename path below.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      lock.unlock();
      // The old folder, now under the staging name: marked at once, so that a kill while it is
      // removed (a large package takes seconds) leaves a folder the next run may remove.
      mark_old_folder(staging_);
      remove_marked(staging_);
      return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP)
      fail(path_, std::string("cannot swap the new folder in (") + std::strerror(errno) + ")");
  }
  if (replacing) {
    fs::remove_all(old, error);
    if (std::rename(path_.c_str(), old.c_str()) != 0)
      fail(path_, std::string("cannot move the old folder aside (") + std::strerror(errno) + ")");
    mark_old_folder(old);
  }
  if (std::rename(staging_.c_str(), path_.c_str()) != 0) {
    const int saved = errno;
    if (replacing) std::rename(old.c_str(), path_.c_str());  // put the old folder back
    fail(path_, std::string("cannot move the new folder in (") + std::strerror(saved) + ")");
  }
  committed_ = true;
  lock.unlock();
  if (replacing) remove_marked(old);
}

StagedFiles::~StagedFiles() {
  if (committed_) return;
  std::error_code ignored;
  for (const Entry& entry : entries_) fs::remove(entry.staged, ignored);
}

fs::path StagedFiles::stage(const fs::path& path) {
  if (path.filename().empty()) fail(path, "is not a file name");
  check_parent(path);
  std::error_code error;
  if (fs::is_directory(path, error)) fail(path, "is a folder");
  remove_stale_staging(path);
  const std::string tag = "-set" + std::to_string(entries_.size());
  Entry entry;
  entry.path = path;
  entry.staged = parent_of(path) / (temporary_name(path) + tag + path.extension().string());
  entry.backup = staging_sibling(path, "old", tag);
  entries_.push_back(entry);
  registrations_.push_back(std::make_unique<StagingRegistration>(entry.staged));
  registrations_.push_back(std::make_unique<StagingRegistration>(entry.backup));
  // Made here, so that a folder we cannot write in is reported with the user's path, not with the
  // hidden name a writer would fail on.
  std::ofstream probe(entry.staged, std::ios::out | std::ios::trunc);
  if (!probe) fail(path, "cannot write in " + parent_of(path).string() + " (" + std::strerror(errno) + ")");
  return entry.staged;
}

void StagedFiles::commit() {
  if (committed_) return;
  std::error_code error;
  for (const Entry& entry : entries_)
    if (!fs::is_regular_file(entry.staged, error)) fail(entry.path, "was staged but not written");
  // Keep a hard link to each file about to be replaced, so that a failed rename can put it back.
  std::unique_lock<std::mutex> lock = staging_commit_lock();
  std::vector<char> has_backup(entries_.size(), 0);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    fs::remove(entries_[i].backup, error);
    has_backup[i] = ::link(entries_[i].path.c_str(), entries_[i].backup.c_str()) == 0;
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (std::rename(entries_[i].staged.c_str(), entries_[i].path.c_str()) == 0) continue;
    const int saved = errno;
    for (std::size_t j = 0; j < i; ++j) {  // undo: the set stays as it was
      if (has_backup[j])
        std::rename(entries_[j].backup.c_str(), entries_[j].path.c_str());
      else
        fs::remove(entries_[j].path, error);
    }
    for (std::size_t j = 0; j < entries_.size(); ++j)
      if (has_backup[j]) fs::remove(entries_[j].backup, error);
    fail(entries_[i].path, std::string("cannot replace (") + std::strerror(saved) + ")");
  }
  committed_ = true;
  lock.unlock();
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (has_backup[i]) fs::remove(entries_[i].backup, error);
}

}  // namespace tessella
