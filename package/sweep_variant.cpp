#include "package/sweep_variant.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "fabricate/build_package.h"
#include "fabricate/cutting_plan.h"
#include "fabricate/panel_table.h"
#include "fabricate/repeat_share.h"
#include "package/fabrication_settings.h"
#include "package/owned_output_folder.h"
#include "package/package_manifest.h"
#include "package/write_run_output.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

std::string millimetres(double mm) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g mm", mm);
  return text;
}

// Why a run that did not meet its tolerances fell short, in one line.
std::string shortfall(const VariantOutcome& o, const RunRecord& record) {
  std::string why;
  if (!record.met_joint_tolerance)
    why = "max joint dev " + millimetres(o.max_joint_dev_mm) + " > ε " + millimetres(o.tolerance_mm);
  if (!record.met_surface_tolerance)
    why += (why.empty() ? "" : "; ") + std::string("surface dev max ") + millimetres(o.surface_dev_max_mm) +
           " > " + millimetres(o.surface_tolerance_mm);
  return why;
}

// The nested glass order of the run at the variant's joint width, with fabricate's defaults.
void add_glass_figures(const RunFolder& run, const std::string& joint, VariantOutcome& outcome) {
  FabricationSettings settings;
  settings.joint = joint;
  const FabricationPlan plan = plan_fabrication(settings);
  const FabricationRecord record = fabrication_record(run, settings, plan);
  const CuttingPlan cutting = cutting_plan(build_package(run.panelization, record.build), record.cutting);
  outcome.glass_m2 = cutting.glass_area_mm2 * 1e-6;
  outcome.stock_sheets = static_cast<int>(cutting.sheets.size());
  outcome.yield_pct = cutting.yield_pct;
}

// The outcome of a variant whose run folder is `run`.
VariantOutcome run_outcome(const SweepVariant& variant, const RunFolder& run) {
  const RunRecord& r = run.info;
  const double mm = metres_per_unit(r.units) * 1000.0;
  const Panelization& p = run.panelization;
  const RepeatShare repeat = repeat_share(p.type_of_face, static_cast<int>(p.types.size()));
  VariantOutcome o{.name = variant.name, .status = r.met_tolerance ? "met" : "not met", .has_figures = true};
  o.panels = static_cast<int>(p.type_of_face.size());
  o.types = static_cast<int>(p.types.size());
  o.unique_panels = repeat.unique_panels;
  o.repeat_share = repeat.repeat_share;
  o.tolerance_mm = r.tolerance.absolute(r.input_diagonal) * mm;
  o.max_joint_dev_mm = r.max_joint_dev * mm;
  o.surface_tolerance_mm = r.surface_tolerance.absolute(r.input_diagonal) * mm;
  o.surface_dev_max_mm = r.surface_dev_max * mm;
  o.iterations = r.iterations;
  o.seconds = r.seconds_total;
  if (!r.met_tolerance) o.message = shortfall(o, r);
  if (!variant.joint.empty()) add_glass_figures(run, variant.joint, o);
  return o;
}

}  // namespace

fs::path variant_folder(const fs::path& sweep_folder, const SweepVariant& variant) {
  return sweep_folder / variant.name;
}

VariantOutcome failed_variant(const SweepVariant& variant, const std::string& message) {
  return {.name = variant.name, .status = "failed", .message = message};
}

void check_sweep_output(const SweepGrid& grid, const fs::path& sweep_folder, bool replace_changed) {
  std::error_code error;
  const std::string shown = sweep_folder.string();
  if (fs::exists(fs::symlink_status(sweep_folder, error)) && !fs::is_directory(sweep_folder, error))
    throw InvalidInput(shown + ": exists and is not a folder");
  const fs::path parent = sweep_folder.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, error))
    throw InvalidInput(shown + ": its parent folder " + parent.string() + " does not exist");
  if (fs::is_directory(sweep_folder, error))
    for (const SweepVariant& v : grid.variants) check_replaceable_folder(variant_folder(sweep_folder, v), replace_changed);
}

VariantOutcome run_sweep_variant(const SweepGrid& grid, int index, const fs::path& sweep_folder,
                                 const RunProgress& progress, bool replace_changed) {
  const SweepVariant& variant = grid.variants.at(index);
  RunFolder run;
  try {
    const LoadedInput input = load_input(grid.spec.input, grid.spec.load);
    RationalizedRun made = rationalize_input(input, variant.settings, "", grid.spec.load.max_faces, progress);
    // A stopped run is not the variant's result: nothing is written, and a rerun runs it again.
    if (made.result.stopped) return {.name = variant.name, .status = "stopped", .message = "stopped before it finished"};
    run = {std::move(made.result.panels), std::move(made.record)};
  } catch (const InvalidInput& error) {
    return failed_variant(variant, error.what());
  }
  write_run_output(variant_folder(sweep_folder, variant), run.panelization, run.info, replace_changed);
  try {
    return run_outcome(variant, run);
  } catch (const InvalidInput& error) {
    return failed_variant(variant, std::string("glass order at --joint ") + variant.joint + ": " + error.what());
  }
}

std::optional<VariantOutcome> finished_sweep_variant(const SweepGrid& grid, int index, const fs::path& sweep_folder,
                                                     const std::string& input_sha256) {
  const SweepVariant& variant = grid.variants.at(index);
  const fs::path folder = variant_folder(sweep_folder, variant);
  try {
    const std::optional<FolderManifest> manifest = read_folder_manifest(folder);
    if (!manifest || manifest->kind != FolderKind::run || !verify_folder_manifest(folder, *manifest).empty())
      return std::nullopt;
    const RunFolder run = read_run_folder(folder.string());
    const std::string options = rationalize_options_json(variant.settings, grid.spec.load.units);
    if (run.info.input_sha256 != input_sha256 || run.info.options_json != options) return std::nullopt;
    return run_outcome(variant, run);
  } catch (const InvalidInput&) {
    return std::nullopt;  // not a whole run folder of this variant: it runs again
  }
}

std::string variant_outcome_json(const VariantOutcome& o) {
  nlohmann::ordered_json j = {{"name", o.name}, {"status", o.status}, {"message", o.message}};
  if (o.has_figures) {
    j.update(nlohmann::ordered_json{
        {"panels", o.panels}, {"types", o.types}, {"unique_panels", o.unique_panels},
        {"repeat_share", o.repeat_share}, {"tolerance_mm", o.tolerance_mm}, {"max_joint_dev_mm", o.max_joint_dev_mm},
        {"surface_tolerance_mm", o.surface_tolerance_mm}, {"surface_dev_max_mm", o.surface_dev_max_mm},
        {"iterations", o.iterations}, {"seconds", o.seconds}});
    if (o.glass_m2) j.update(nlohmann::ordered_json{{"glass_m2", *o.glass_m2}, {"stock_sheets", *o.stock_sheets},
                                                    {"yield_pct", *o.yield_pct}});
  }
  return j.dump();
}

VariantOutcome variant_outcome_from_json(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    VariantOutcome o{.name = j.at("name"), .status = j.at("status"), .message = j.at("message")};
    o.has_figures = j.contains("types");
    if (!o.has_figures) return o;
    o.panels = j.at("panels");
    o.types = j.at("types");
    o.unique_panels = j.at("unique_panels");
    o.repeat_share = j.at("repeat_share");
    o.tolerance_mm = j.at("tolerance_mm");
    o.max_joint_dev_mm = j.at("max_joint_dev_mm");
    o.surface_tolerance_mm = j.at("surface_tolerance_mm");
    o.surface_dev_max_mm = j.at("surface_dev_max_mm");
    o.iterations = j.at("iterations");
    o.seconds = j.at("seconds");
    if (j.contains("glass_m2")) {
      o.glass_m2 = j.at("glass_m2").get<double>();
      o.stock_sheets = j.at("stock_sheets").get<int>();
      o.yield_pct = j.at("yield_pct").get<double>();
    }
    return o;
  } catch (const nlohmann::json::exception& error) {
    throw InvalidInput(std::string("variant outcome: ") + error.what());
  }
}

}  // namespace tessella
