#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "fabricate/package.h"
#include "package/run_folder.h"
#include "optimize/rationalize.h"

namespace tessella {

/// A rationalize run as its user states it: the flags of `tessella rationalize` (docs/design.md
/// §5) as data, lengths as text with a unit. The CLI and the Python binding both
/// fill it and turn it into RationalizeOptions and rationalization.json's options with the
/// functions below, so that the same settings give the same run and the same run folder.
/// The defaults are the library's (RationalizeOptions{}) but for ε and the surface tolerance,
/// which are a glazing contractor's, as text.
struct RationalizeSettings {
  std::string tolerance = "3mm";  ///< a glazing contractor's joint tolerance
  std::string mode = "incremental";
  int types = RationalizeOptions{}.types;
  int max_types = 0;  ///< 0: a quarter of the panels, at least 64
  bool min_types = false;
  bool no_merge = false;  ///< keep every class the incremental growth added
  bool no_design_classes = false;  ///< grow from one class even when the input's triangles repeat
  double merge_budget = RationalizeOptions{}.merge_budget;  ///< merging's iterations as a multiple of growth's
  bool no_mirror = false;
  double custom_share = RationalizeOptions{}.custom_share;
  double fairness = RationalizeOptions{}.fairness;
  double alpha = RationalizeOptions{}.alpha;
  double beta = RationalizeOptions{}.beta;
  int max_iterations = RationalizeOptions{}.max_iterations;
  int stall_iterations = RationalizeOptions{}.stall_iterations;
  std::string weights = "uniform";
  std::string surface_tolerance = "50mm";  ///< "50mm", "0.1%", "none" (the surface moves freely) or a sweep "20mm,50mm,none"
  double crease_angle = RationalizeOptions{}.crease_angle_deg;  ///< degrees; with a surface tolerance: edges folding more are creases, held like the boundary
  bool accel = false;  ///< Anderson acceleration of the loop (off: the plain loop measured better)
  bool fair = false;  ///< skew-fair the input first (tessella run --fair)
  /// Rationalize a new layout of the input's surface instead of its own triangles (docs/design.md
  /// §3.8): the target edge ("1.5m", "2%", "mean"); empty: the architect's layout.
  std::string remesh;
  std::optional<double> remesh_direction;  ///< the layout's lattice direction (degrees); none: searched
  /// With remesh: also rationalize the architect's layout at the same tolerances, for the side by side.
  bool compare_layouts = true;
};

/// Checks every setting against its range (package/setting_ranges.h) and the names mode and
/// weights take, as the CLI's flags do; throws InvalidInput "--fairness 1.5 must be at least 0
/// and at most 1" in the flag's words. Python checks its keywords with it.
void check_rationalize_settings(const RationalizeSettings& settings);

/// One surface-tolerance value, as `fair` and `rationalize` take it: "50mm", "0.1%" (of the
/// input's diagonal) or "none" (returned as {0, false}: no bound). Throws InvalidInput naming
/// --surface-tolerance and the text.
Tolerance parse_surface_tolerance(const std::string& text, LengthUnit units);

/// "50mm", "none" or a sweep "20mm,50mm,100mm,none" in model units `units`; "none" is {0, false}:
/// no surface tolerance. Throws InvalidInput "--surface-tolerance '…': … (or give none)".
std::vector<Tolerance> parse_surface_tolerances(const std::string& text, LengthUnit units);

/// The options of the loop for an input of `face_count` faces (`input` names it in messages):
/// ε, the mode, the crease angle and every weight from `settings`; max_types 0 becomes a quarter of the faces (at
/// least 64) and is capped at the face count. Surface tolerance and progress are left to the
/// caller. Throws InvalidInput when types exceeds the face count or max_types is below types.
RationalizeOptions rationalize_options(const RationalizeSettings& settings, const Tolerance& tolerance,
                                       int face_count, const std::string& input);

/// rationalization.json's "options" object for `settings` (units: the model units' name), keys in
/// a fixed order.
std::string rationalize_options_json(const RationalizeSettings& settings, const std::string& units);

/// `base` (the input's facts, options and ε: make_run_info) completed with what the run `result` gives: history,
/// verdicts, deviations and per-vertex surface deviations; `surface_tolerance` is the run's bound
/// (value 0: none) and `sweep` the surface-tolerance sweep it belongs to (empty: none).
RunRecord rationalize_run_info(RunRecord base, const RationalizeResult& result, const Tolerance& surface_tolerance,
                             std::vector<SweepRecord> sweep = {});

}  // namespace tessella
