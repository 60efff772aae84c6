#include "package/package_manifest.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "package/internal/strict_json.h"
#include "io/file_sha256.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kFormatName = "tessella-folder";

const char* kind_name(FolderKind kind) { return kind == FolderKind::run ? "run" : "package"; }

bool is_sha256_hex(const std::string& text) {
  return text.size() == 64 && std::all_of(text.begin(), text.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

// A listed path must stay inside the folder: relative, no empty, "." or ".." parts.
bool is_inside_path(const std::string& text) {
  if (text.empty() || text.front() == '/' || text.back() == '/') return false;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('/', start), text.size());
    const std::string part = text.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return text.find('\0') == std::string::npos && text.find('\\') == std::string::npos;
}

Json read_json_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path.string() + ": read error");
  return internal::parse_json_strictly(bytes, path.string());
}

ManifestEntry read_entry(const fs::path& path, const Json& item) {
  if (!item.is_object() || !item.contains("path") || !item["path"].is_string() || !item.contains("sha256") ||
      !item["sha256"].is_string() || !item.contains("bytes") || !item["bytes"].is_number_unsigned())
    throw InvalidInput(path.string() + ": a 'files' entry lacks path, sha256 or bytes");
  ManifestEntry entry{item["path"].get<std::string>(), item["sha256"].get<std::string>(),
                      item["bytes"].get<std::uintmax_t>()};
  if (!is_inside_path(entry.path))
    throw InvalidInput(path.string() + ": lists '" + entry.path + "', which is not a path inside the folder");
  if (!is_sha256_hex(entry.sha256))
    throw InvalidInput(path.string() + ": the sha256 of " + entry.path + " is not 64 lower-case hex digits");
  return entry;
}

}  // namespace

FolderManifest make_folder_manifest(const fs::path& folder, FolderKind kind) {
  FolderManifest manifest;
  manifest.tool_version = TESSELLA_VERSION;
  manifest.kind = kind;
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (!it->is_regular_file(error) || it->is_symlink(error)) continue;
    const std::string relative = it->path().lexically_relative(folder).generic_string();
    if (relative == kManifestFileName || relative == kStagingMarker) continue;  // the marker leaves at commit
    manifest.files.push_back({relative, file_sha256(it->path().string()), it->file_size(error)});
  }
  if (error) throw IoError(folder.string() + ": cannot list the folder (" + error.message() + ")");
  std::sort(manifest.files.begin(), manifest.files.end(),
            [](const ManifestEntry& a, const ManifestEntry& b) { return a.path < b.path; });
  return manifest;
}

std::string folder_manifest_json(const FolderManifest& manifest) {
  Json json;
  json["format"] = kFormatName;
  json["format_version"] = manifest.format_version;
  json["kind"] = kind_name(manifest.kind);
  json["tool_version"] = manifest.tool_version;
  Json files = Json::array();
  for (const ManifestEntry& entry : manifest.files)
    files.push_back({{"path", entry.path}, {"sha256", entry.sha256}, {"bytes", entry.bytes}});
  json["files"] = std::move(files);
  return json.dump(1) + "\n";
}

FolderManifest write_folder_manifest(const fs::path& folder, FolderKind kind) {
  FolderManifest manifest = make_folder_manifest(folder, kind);
  write_file_atomically(folder / kManifestFileName, folder_manifest_json(manifest));
  return manifest;
}

std::optional<FolderManifest> read_folder_manifest(const fs::path& folder) {
  const fs::path path = folder / kManifestFileName;
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path, error))) return std::nullopt;
  if (!fs::is_regular_file(fs::symlink_status(path, error)))
    throw InvalidInput(path.string() + ": is not a regular file, so not a tessella manifest");
  const Json json = read_json_file(path);
  if (!json.is_object() || json.value("format", "") != std::string(kFormatName))
    throw InvalidInput(path.string() + ": not a tessella manifest (no \"format\": \"" + kFormatName + "\")");
  FolderManifest manifest;
  if (!json.contains("format_version") || !json["format_version"].is_number_integer() ||
      json["format_version"].get<int>() != 1)
    throw InvalidInput(path.string() + ": format_version is not 1 (written by a newer tessella?)");
  const std::string kind = json.value("kind", "");
  if (kind != "run" && kind != "package") throw InvalidInput(path.string() + ": kind is neither run nor package");
  manifest.kind = kind == "run" ? FolderKind::run : FolderKind::package;
  if (!json.contains("tool_version") || !json["tool_version"].is_string())
    throw InvalidInput(path.string() + ": missing tool_version");
  manifest.tool_version = json["tool_version"].get<std::string>();
  if (!json.contains("files") || !json["files"].is_array()) throw InvalidInput(path.string() + ": missing 'files'");
  std::set<std::string> seen;
  for (const Json& item : json["files"]) {
    manifest.files.push_back(read_entry(path, item));
    if (!seen.insert(manifest.files.back().path).second)
      throw InvalidInput(path.string() + ": lists " + manifest.files.back().path + " twice");
  }
  return manifest;
}

ListedFileState listed_file_state(const fs::path& folder, const ManifestEntry& entry) {
  const fs::path file = folder / entry.path;
  std::error_code error;
  const fs::file_status status = fs::symlink_status(file, error);
  if (!fs::exists(status)) return ListedFileState::absent;
  if (!fs::is_regular_file(status)) return ListedFileState::not_a_file;
  if (fs::file_size(file, error) != entry.bytes || file_sha256(file.string()) != entry.sha256)
    return ListedFileState::other_bytes;
  return ListedFileState::matches;
}

std::vector<std::string> verify_folder_manifest(const fs::path& folder, const FolderManifest& manifest) {
  std::vector<std::string> differences;
  const std::string at = std::string(kManifestFileName) + ": ";
  for (const ManifestEntry& entry : manifest.files) {
    const ListedFileState state = listed_file_state(folder, entry);
    if (state == ListedFileState::absent || state == ListedFileState::not_a_file)
      differences.push_back(at + entry.path + " is missing");
    else if (state == ListedFileState::other_bytes)
      differences.push_back(at + "the SHA-256 of " + entry.path + " differs from the file");
  }
  return differences;
}

}  // namespace tessella
