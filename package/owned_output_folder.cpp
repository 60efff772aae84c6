#include "package/owned_output_folder.h"

#include <regex>
#include <set>
#include <string>

#include "core/errors.h"
#include "io/atomic_output.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

// "out/" names the folder "out".
fs::path folder_path(const fs::path& path) {
  return !path.has_filename() && path.has_parent_path() ? path.parent_path() : path;
}

}  // namespace

bool has_tessella_output_name(const std::string& relative) {
  static const std::set<std::string> top = {
      "rationalization.json", "panels.csv", "types.csv",     "surface.obj",  "surface_dev.csv",
      "joints.csv",           "nodes.csv",  "members.csv",   "audit.json",   "assembly.glb",
      "assembly.ifc",         "schedule.xlsx", "report.html", "drawings",    "cutting"};
  static const std::regex nested(R"((drawings/(T\d+\.(svg|dxf)|set\.pdf))|(cutting/((T\d+-sheet\d+|S\d+)\.(svg|dxf)|plan\.csv)))");
  return top.count(relative) > 0 || std::regex_match(relative, nested);
}

namespace {

// Entries of `folder` that its manifest does not list, outermost first: a folder that holds no
// listed file is one entry (carried over whole).
std::vector<fs::path> unlisted_entries(const fs::path& folder, const FolderManifest& manifest) {
  std::set<std::string> listed = {kManifestFileName}, listed_folders;
  for (const ManifestEntry& entry : manifest.files) {
    listed.insert(entry.path);
    for (fs::path p = fs::path(entry.path).parent_path(); !p.empty(); p = p.parent_path())
      listed_folders.insert(p.generic_string());
  }
  std::vector<fs::path> entries;
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string relative = it->path().lexically_relative(folder).generic_string();
    const bool is_folder = it->is_directory(error) && !it->is_symlink(error);
    if (is_folder && listed_folders.count(relative)) continue;
    if (is_folder) it.disable_recursion_pending();
    if (!is_folder && listed.count(relative)) continue;
    entries.emplace_back(relative);
  }
  if (error) throw IoError(folder.string() + ": cannot list the folder (" + error.message() + ")");
  return entries;
}

// Hard links share the bytes and cost nothing; a filesystem without them gets copies.
void carry_over(const fs::path& from, const fs::path& to) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(from, error);
  fs::create_directories(to.parent_path(), error);
  if (fs::is_symlink(status)) {
    fs::copy_symlink(from, to, error);
  } else if (fs::is_directory(status)) {
    fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links | fs::copy_options::copy_symlinks,
             error);
    if (error) {
      fs::remove_all(to, error);
      fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::copy_symlinks, error);
    }
  } else if (fs::is_regular_file(status)) {
    fs::create_hard_link(from, to, error);
    if (error) fs::copy_file(from, to, error);
  } else {
    throw IoError(from.string() + ": is neither a file, a folder nor a link, so it cannot be kept; move it away");
  }
  if (error) throw IoError(from.string() + ": cannot be kept in the new folder (" + error.message() + ")");
}

}  // namespace

fs::path first_foreign_entry_of_pre_manifest_folder(const fs::path& folder) {
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const fs::path relative = it->path().lexically_relative(folder);
    if (!has_tessella_output_name(relative.generic_string())) return relative;
    if (it->is_symlink(error)) return relative;  // tessella never wrote a link
  }
  if (error) throw IoError(folder.string() + ": cannot list the folder (" + error.message() + ")");
  return {};
}

namespace {

// The first file the manifest lists whose bytes are no longer those tessella wrote: a user's edit,
// or a manifest written by hand over the user's own files. A listed file that is gone is not one.
std::string first_changed_file(const fs::path& folder, const FolderManifest& manifest) {
  for (const ManifestEntry& entry : manifest.files) {
    const ListedFileState state = listed_file_state(folder, entry);
    if (state != ListedFileState::matches && state != ListedFileState::absent) return entry.path;
  }
  return "";
}

}  // namespace

OutputFolderState check_replaceable_folder(const fs::path& given, bool replace_changed) {
  const fs::path path = folder_path(given);
  const std::string name = given.string();
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) return OutputFolderState::absent;
  if (!fs::is_directory(status)) throw InvalidInput(name + ": output path is a file, not a folder");
  if (fs::is_empty(path, error)) return OutputFolderState::empty;
  if (const std::optional<FolderManifest> manifest = read_folder_manifest(path)) {
    const std::string changed = replace_changed ? "" : first_changed_file(path, *manifest);
    if (!changed.empty())
      throw InvalidInput((path / changed).string() + ": changed since tessella wrote it (its SHA-256 differs from " +
                         kManifestFileName + "); move it away, or pass --force to replace it");
    return OutputFolderState::ours;
  }
  const bool has_run_file = fs::is_regular_file(path / "rationalization.json", error);
  const fs::path foreign = first_foreign_entry_of_pre_manifest_folder(path);
  if (has_run_file && foreign.empty()) return OutputFolderState::ours_before_manifest;
  std::string example;
  if (!foreign.empty()) example = "; it holds " + foreign.generic_string() + ", which tessella does not write";
  throw InvalidInput(name + ": output folder exists and is not a tessella run or package folder (no " +
                     kManifestFileName + example + "); give a new or empty folder");
}

bool folder_owns_file(const fs::path& given_folder, const fs::path& file) {
  const fs::path folder = folder_path(given_folder);
  std::error_code error;
  if (!fs::is_directory(folder, error)) return false;
  const fs::path canonical_folder = fs::weakly_canonical(folder, error);
  const fs::path canonical_file = fs::weakly_canonical(file, error);
  if (error) return false;
  const fs::path relative = canonical_file.lexically_relative(canonical_folder);
  if (relative.empty() || *relative.begin() == "..") return false;
  const std::optional<FolderManifest> manifest = read_folder_manifest(folder);
  if (!manifest) return true;  // a folder from before the manifest is replaced whole
  for (const ManifestEntry& entry : manifest->files)
    if (entry.path == relative.generic_string()) return true;
  return false;
}

void write_owned_folder(const fs::path& given, FolderKind kind, const std::function<void(const fs::path&)>& write,
                        bool replace_changed) {
  const fs::path output = folder_path(given);
  const OutputFolderState state = check_replaceable_folder(given, replace_changed);
  StagedFolder staged(output);
  write(staged.staging());
  write_folder_manifest(staged.staging(), kind);
  if (state == OutputFolderState::ours) {
    const std::optional<FolderManifest> old = read_folder_manifest(output);
    for (const fs::path& entry : unlisted_entries(output, *old)) {
      const fs::path target = staged.staging() / entry;
      std::error_code error;
      if (fs::exists(fs::symlink_status(target, error)))
        throw InvalidInput((output / entry).string() + ": was not written by tessella, but the new folder has a " +
                           "file of that name; move it away and run again");
      carry_over(output / entry, target);
    }
  }
  staged.commit();
}

}  // namespace tessella
