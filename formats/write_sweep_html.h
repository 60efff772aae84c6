#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tessella {

/// One variant of a design sweep as sweep.html shows it (docs/design.md §9): the values it takes on
/// the swept axes, its verdict and figures. Lengths in millimetres.
struct SweepReportRow {
  std::string name = {};                 ///< "variant-07": also the run folder's name beside sweep.html
  std::vector<std::string> values = {};  ///< one per SweepReport::axes, as the user gave them ("3mm")
  std::string status = {};               ///< "met", "not met", "failed" or "not run" (a stopped sweep)
  std::string message = {};              ///< failed: the error; not met: what fell short; else empty
  bool has_figures = false;         ///< false for a failed variant: the figures below are not known
  int panels = 0;
  int types = 0;                    ///< class types plus custom panels: the distinct shapes to make
  int unique_panels = 0;            ///< panels whose type has one panel
  double tolerance_mm = 0.0;        ///< ε
  double max_joint_dev_mm = 0.0;
  double surface_tolerance_mm = 0.0;  ///< 0: none
  double surface_dev_max_mm = 0.0;
  double seconds = 0.0;             ///< the run's wall time
  std::optional<double> glass_m2 = {};   ///< cut glass area, when the sweep nested the parts (a joint was given)
  std::optional<int> stock_sheets = {};  ///< stock sheets of the glass order
  std::optional<double> yield_pct = {};  ///< glass area / stock area · 100
  bool pareto = false;              ///< on the trade-off front (docs/design.md §9.3)
};

struct SweepReport {
  std::string input = {};                ///< the input as given
  std::string input_sha256 = {};
  std::string tool_version = {};
  std::vector<std::string> axes = {};    ///< the swept options in column order ("--tolerance", "--surface-tolerance")
  std::vector<SweepReportRow> rows = {}; ///< in grid order
  std::string fabricate_example = {};    ///< "tessella fabricate SWEEP/variant-07 -o pkg" for the front's first variant
};

/// Writes sweep.html: one self-contained page (no scripts, no external files) with the trade-off
/// table (every variant linked to its run folder NAME/rationalization.json, the Pareto front
/// marked), inline SVG plots of types against ε, surface deviation, unique panels and run time with
/// the front's points marked, and the command that turns a variant into a package. Written
/// atomically. Deterministic: the same report gives the same bytes.
///
/// For tools that read the page back: every table row is a <tr data-variant=NAME data-pareto="true|false"
/// data-status data-types data-unique-panels data-panels data-tolerance-mm data-max-joint-dev-mm
/// data-surface-dev-mm data-seconds> (numbers to 12 significant digits, empty for a failed variant),
/// with class "pareto" on the front; the plots are <svg data-key> "types_vs_tolerance",
/// "types_vs_surface_dev", "unique_panels_vs_tolerance" and "seconds_vs_types", one <circle
/// data-variant> per variant with figures, class "pareto" on the front's.
void write_sweep_html(const std::filesystem::path& path, const SweepReport& report);

}  // namespace tessella
