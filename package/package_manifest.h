#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tessella {

/// The marker file of every run and package folder tessella writes (docs/design.md §4).
inline constexpr const char* kManifestFileName = "tessella-manifest.json";

enum class FolderKind { run, package };

struct ManifestEntry {
  std::string path;    ///< relative, '/'-separated, e.g. "drawings/T001.svg"
  std::string sha256;  ///< 64 lower-case hex digits
  std::uintmax_t bytes = 0;
};

/// What tessella-manifest.json states: the folder is tessella's, of this kind, and these files
/// (every file it wrote, the manifest itself left out) are its own.
struct FolderManifest {
  int format_version = 1;
  std::string tool_version;
  FolderKind kind = FolderKind::package;
  std::vector<ManifestEntry> files;  ///< sorted by path
};

/// Lists every regular file under `folder` (recursively, the manifest itself left out) with its
/// SHA-256 and size, sorted by path, as written by tool version TESSELLA_VERSION. Throws IoError.
FolderManifest make_folder_manifest(const std::filesystem::path& folder, FolderKind kind);

/// tessella-manifest.json's text for `manifest`: one JSON object, deterministic bytes (no time).
std::string folder_manifest_json(const FolderManifest& manifest);

/// make_folder_manifest, written into `folder` as tessella-manifest.json. Returns what it wrote.
FolderManifest write_folder_manifest(const std::filesystem::path& folder, FolderKind kind);

/// Reads `folder`/tessella-manifest.json; nullopt when the folder has none. Throws InvalidInput
/// "PATH: problem" when it is not a manifest of ours: not JSON, another format, a path that is
/// absolute, empty, has `.`/`..` parts or repeats, or a checksum that is not 64 hex digits.
std::optional<FolderManifest> read_folder_manifest(const std::filesystem::path& folder);

/// What stands at a file the manifest lists: the bytes it lists, nothing, something that is not a
/// regular file, or other bytes (the size is compared first, the SHA-256 only when it agrees).
enum class ListedFileState { matches, absent, not_a_file, other_bytes };
ListedFileState listed_file_state(const std::filesystem::path& folder, const ManifestEntry& entry);

/// The files of `folder` that disagree with `manifest`, one line each ("tessella-manifest.json:
/// drawings/T001.svg is missing" / "…: the SHA-256 of X differs from the file"). Empty: all agree.
std::vector<std::string> verify_folder_manifest(const std::filesystem::path& folder, const FolderManifest& manifest);

}  // namespace tessella
