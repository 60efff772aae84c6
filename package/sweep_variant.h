#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "package/rationalize_run.h"
#include "package/run_folder.h"
#include "package/sweep_grid.h"

namespace tessella {

/// What one variant of a sweep gave (docs/design.md §9.2): its verdict and figures, lengths in
/// millimetres. sweep.json keeps one per variant.
struct VariantOutcome {
  std::string name = {};
  std::string status = {};   ///< "met", "not met", "failed", or "stopped" (progress.stop_requested: nothing written)
  std::string message = {};  ///< failed: the one-line error; not met: what fell short
  bool has_figures = false;  ///< false for a failed variant
  int panels = 0;
  int types = 0;             ///< the panel types to make: classes and custom panels
  int unique_panels = 0;     ///< panels whose type has one panel (custom panels among them)
  double repeat_share = 0.0; ///< share of panels whose type repeats
  double tolerance_mm = 0.0, max_joint_dev_mm = 0.0;
  double surface_tolerance_mm = 0.0;  ///< 0: none
  double surface_dev_max_mm = 0.0;
  int iterations = 0;
  double seconds = 0.0;
  std::optional<double> glass_m2 = {};   ///< with a joint: the cut glass area of the nested plan
  std::optional<int> stock_sheets = {};
  std::optional<double> yield_pct = {};
};

/// The run folder of `variant`: SWEEP/NAME.
std::filesystem::path variant_folder(const std::filesystem::path& sweep_folder, const SweepVariant& variant);

/// Runs variant `index` of `grid` (what `tessella sweep` and Python's tessella.sweep run in each
/// worker): reads the input, rationalizes it with the variant's settings (rationalize_input),
/// writes its run folder (write_run_output: staged and swapped in whole, so a kill leaves either
/// the whole folder or none) and returns its outcome. A bad input or setting, a refused remesh or
/// a cutting plan that cannot be made is a failed outcome carrying the message, not an exception;
/// IoError (the sweep folder cannot be written) is thrown.
/// `replace_changed` (--force): a run file of the variant's old folder that changed since tessella
/// wrote it is replaced; otherwise such a folder is refused (InvalidInput), as check_sweep_output
/// refuses it before the sweep.
VariantOutcome run_sweep_variant(const SweepGrid& grid, int index, const std::filesystem::path& sweep_folder,
                                 const RunProgress& progress = {}, bool replace_changed = false);

/// Before any run: `sweep_folder` is a folder or absent with an existing parent, and every
/// variant's folder there is tessella's to replace (check_replaceable_folder with
/// `replace_changed`). Throws InvalidInput naming the path; nothing is touched.
void check_sweep_output(const SweepGrid& grid, const std::filesystem::path& sweep_folder, bool replace_changed);

/// The outcome of `variant`'s run folder if it is whole (every file its manifest lists has the
/// listed bytes) and was run for this variant (the same input bytes and the same options):
/// what a resumed sweep keeps. nullopt otherwise (absent, killed, tampered, another grid's).
/// `input_sha256`: the input's, hashed once by the caller for every variant.
std::optional<VariantOutcome> finished_sweep_variant(const SweepGrid& grid, int index,
                                                     const std::filesystem::path& sweep_folder,
                                                     const std::string& input_sha256);

/// A failed variant's outcome.
VariantOutcome failed_variant(const SweepVariant& variant, const std::string& message);

/// One outcome as a JSON object (keys in a fixed order; numbers round-trip) and back: what a
/// worker returns to the sweep and sweep.json lists. Throws InvalidInput for a missing key.
std::string variant_outcome_json(const VariantOutcome& outcome);
VariantOutcome variant_outcome_from_json(const std::string& text);

}  // namespace tessella
