#include "package/sweep_record.h"

#include <nlohmann/json.hpp>

#include "formats/write_sweep_html.h"
#include "io/atomic_output.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

// What the front weighs, each to be as small as possible; stock sheets only when nested. The panel
// count differs only between layouts (a remesh axis): fewer, larger panels cost less to install.
std::vector<double> objectives(const VariantOutcome& o) {
  std::vector<double> values = {static_cast<double>(o.types), o.tolerance_mm, o.surface_dev_max_mm,
                                static_cast<double>(o.panels)};
  if (o.stock_sheets) values.push_back(*o.stock_sheets);
  return values;
}

bool dominates(const VariantOutcome& a, const VariantOutcome& b) {
  const std::vector<double> x = objectives(a), y = objectives(b);
  if (x.size() != y.size()) return false;
  bool better = false;
  for (size_t k = 0; k < x.size(); ++k) {
    if (x[k] > y[k]) return false;
    better = better || x[k] < y[k];
  }
  return better;
}

bool is_candidate(const std::optional<VariantOutcome>& o) { return o && o->has_figures && o->status == "met"; }

SweepReportRow report_row(const SweepVariant& variant, const std::optional<VariantOutcome>& outcome, bool pareto) {
  SweepReportRow row{.name = variant.name, .values = variant.values};
  if (!outcome) {
    row.status = "not run";
    row.message = "the sweep stopped before this variant ran";
    return row;
  }
  const VariantOutcome& o = *outcome;
  row.status = o.status;
  row.message = o.message;
  row.has_figures = o.has_figures;
  row.panels = o.panels;
  row.types = o.types;
  row.unique_panels = o.unique_panels;
  row.tolerance_mm = o.tolerance_mm;
  row.max_joint_dev_mm = o.max_joint_dev_mm;
  row.surface_tolerance_mm = o.surface_tolerance_mm;
  row.surface_dev_max_mm = o.surface_dev_max_mm;
  row.seconds = o.seconds;
  row.glass_m2 = o.glass_m2;
  row.stock_sheets = o.stock_sheets;
  row.yield_pct = o.yield_pct;
  row.pareto = pareto;
  return row;
}

// "tessella fabricate SWEEP/variant-07 -o pkg" for the front's first variant (else the first met).
std::string fabricate_example(const fs::path& sweep_folder, const SweepGrid& grid, const std::vector<bool>& front,
                              const std::vector<std::optional<VariantOutcome>>& outcomes) {
  int chosen = -1;
  for (size_t i = 0; i < front.size() && chosen < 0; ++i)
    if (front[i]) chosen = static_cast<int>(i);
  for (size_t i = 0; i < outcomes.size() && chosen < 0; ++i)
    if (outcomes[i] && outcomes[i]->has_figures) chosen = static_cast<int>(i);
  if (chosen < 0) return "";
  const SweepVariant& v = grid.variants[chosen];
  return "tessella fabricate " + (sweep_folder / v.name).string() +
         (v.joint.empty() ? "" : " --joint " + v.joint) + " -o " + v.name + "-package";
}

nlohmann::ordered_json variant_entry(const SweepGrid& grid, const SweepVariant& v,
                                     const std::optional<VariantOutcome>& outcome, bool pareto) {
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (size_t a = 0; a < grid.axes.size(); ++a) values[grid.axes[a].flag] = v.values[a];
  nlohmann::ordered_json entry = {
      {"name", v.name},
      {"folder", v.name},
      {"values", values},
      {"options", nlohmann::ordered_json::parse(rationalize_options_json(v.settings, grid.spec.load.units))},
      {"joint", v.joint},
      {"pareto", pareto}};
  entry["outcome"] = outcome ? nlohmann::ordered_json::parse(variant_outcome_json(*outcome))
                             : nlohmann::ordered_json{{"name", v.name}, {"status", "not run"}, {"message", ""}};
  return entry;
}

std::string sweep_json(const SweepGrid& grid, const std::string& input_sha256,
                       const std::vector<std::optional<VariantOutcome>>& outcomes, const std::vector<bool>& front) {
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (const SweepAxis& axis : grid.axes) axes.push_back({{"flag", axis.flag}, {"values", axis.values}});
  nlohmann::ordered_json variants = nlohmann::ordered_json::array(), on_front = nlohmann::ordered_json::array();
  for (size_t i = 0; i < grid.variants.size(); ++i) {
    variants.push_back(variant_entry(grid, grid.variants[i], outcomes[i], front[i]));
    if (front[i]) on_front.push_back(grid.variants[i].name);
  }
  const nlohmann::ordered_json j = {{"format", "tessella-sweep"},
                                    {"format_version", 1},
                                    {"tool_version", TESSELLA_VERSION},
                                    {"input", grid.spec.input},
                                    {"input_sha256", input_sha256},
                                    {"spec", nlohmann::ordered_json::parse(sweep_spec_json(grid.spec))},
                                    {"axes", axes},
                                    {"front", on_front},
                                    {"variants", variants}};
  return j.dump(2) + "\n";
}

}  // namespace

std::vector<bool> pareto_front(const std::vector<std::optional<VariantOutcome>>& outcomes) {
  std::vector<bool> front(outcomes.size(), false);
  for (size_t i = 0; i < outcomes.size(); ++i) {
    if (!is_candidate(outcomes[i])) continue;
    front[i] = true;
    for (size_t j = 0; j < outcomes.size() && front[i]; ++j)
      if (j != i && is_candidate(outcomes[j]) && dominates(*outcomes[j], *outcomes[i])) front[i] = false;
  }
  return front;
}

void write_sweep_record(const fs::path& sweep_folder, const SweepGrid& grid,
                        const std::vector<std::optional<VariantOutcome>>& outcomes, const std::string& sha256) {
  const std::vector<bool> front = pareto_front(outcomes);
  write_file_atomically(sweep_folder / kSweepRecordName, sweep_json(grid, sha256, outcomes, front));
  SweepReport report{.input = grid.spec.input, .input_sha256 = sha256, .tool_version = TESSELLA_VERSION};
  for (const SweepAxis& axis : grid.axes) report.axes.push_back(axis.flag);
  for (size_t i = 0; i < grid.variants.size(); ++i) report.rows.push_back(report_row(grid.variants[i], outcomes[i], front[i]));
  report.fabricate_example = fabricate_example(sweep_folder, grid, front, outcomes);
  write_sweep_html(sweep_folder / kSweepReportName, report);
}

}  // namespace tessella
