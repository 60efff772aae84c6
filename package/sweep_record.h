#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "package/sweep_grid.h"
#include "package/sweep_variant.h"

namespace tessella {

inline constexpr const char* kSweepRecordName = "sweep.json";
inline constexpr const char* kSweepReportName = "sweep.html";

/// Which variants are on the trade-off front (docs/design.md §9.3): among the variants that met
/// their tolerances, those no other met variant matches or beats on every one of types, ε,
/// surface deviation, panels and (when the sweep nested the glass) stock sheets while beating it
/// on one.
/// Failed, not-met and not-run variants (nullopt) are never on it. One flag per outcome.
std::vector<bool> pareto_front(const std::vector<std::optional<VariantOutcome>>& outcomes);

/// Writes SWEEP/sweep.json (every variant's options, values, outcome or "not run", and the front)
/// and SWEEP/sweep.html (formats/write_sweep_html.h), each atomically. `outcomes` is one per
/// variant of `grid`, nullopt for a variant not run (a stopped sweep). `input_sha256`: the input's,
/// hashed once per sweep by the caller (the record is rewritten after every variant).
void write_sweep_record(const std::filesystem::path& sweep_folder, const SweepGrid& grid,
                        const std::vector<std::optional<VariantOutcome>>& outcomes, const std::string& input_sha256);

}  // namespace tessella
