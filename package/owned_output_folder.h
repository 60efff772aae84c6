#pragma once
#include <filesystem>
#include <functional>

#include "package/package_manifest.h"

namespace tessella {

/// What an output path holds before tessella writes a run or package folder there.
enum class OutputFolderState {
  absent,                ///< nothing there (or only the parent exists)
  empty,                 ///< an empty folder
  ours,                  ///< a folder with a valid tessella-manifest.json
  ours_before_manifest,  ///< a folder written before the manifest existed (is_pre_manifest_folder)
};

/// Whether tessella may replace `path` by a run or package folder (docs/design.md §4): it is absent,
/// an empty folder, a folder with a valid tessella-manifest.json whose listed files are still the
/// bytes it lists, or a folder written before the manifest existed. Anything else (a file, a folder
/// of other files, a manifest that is not ours) throws InvalidInput, one line naming `path` and,
/// for a folder, one of the files that are not tessella's; nothing is touched. A listed file that
/// changed since (a user's edit, or a hand-written manifest over the user's own files) throws
/// naming the file and --force, unless `replace_changed`.
OutputFolderState check_replaceable_folder(const std::filesystem::path& path, bool replace_changed = false);

/// Whether `relative` ('/'-separated, inside a run or package folder) has the name of a file or
/// folder tessella writes there: the run and package files, drawings/, cutting/, drawings/T001.svg,
/// drawings/set.pdf, cutting/S01.dxf (and cutting/T001-sheet01.dxf, the per-type sheets of older
/// packages), cutting/plan.csv.
bool has_tessella_output_name(const std::string& relative);

/// A folder from before the manifest is recognised by its names alone: it holds
/// rationalization.json, and every entry is one tessella writes (surface.obj, panels.csv, …,
/// drawings/T001.svg, drawings/set.pdf, cutting/T001-sheet01.dxf, cutting/plan.csv). Returns the
/// first entry (relative path) that is not, or an empty path when all are.
std::filesystem::path first_foreign_entry_of_pre_manifest_folder(const std::filesystem::path& folder);

/// Whether `file` is one of the files of the tessella folder `folder` (listed in its manifest, or any
/// file of a folder from before the manifest): rewriting `folder` would replace it.
bool folder_owns_file(const std::filesystem::path& folder, const std::filesystem::path& file);

/// Stages a folder of `kind` beside `output` (StagedFolder), lets `write` fill it, writes its
/// tessella-manifest.json over what `write` wrote, carries over from the folder being replaced every
/// entry its manifest does not list (files a user added: NOTES.txt, photos/, drawings/markup.pdf;
/// hard links where the filesystem allows, else copies), and swaps the result in. Throws
/// InvalidInput when `output` is not replaceable (check_replaceable_folder) or a user's entry has the
/// name of a file the new folder writes (nothing is changed then), IoError when writing fails.
void write_owned_folder(const std::filesystem::path& output, FolderKind kind,
                        const std::function<void(const std::filesystem::path& staging)>& write,
                        bool replace_changed = false);

}  // namespace tessella
