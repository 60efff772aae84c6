// A sweep's outcomes (issue 30, docs/design.md §9.3): the trade-off front, the outcome JSON, and a
// resumed sweep keeping only whole run folders of the same variant.
#include "package/sweep_record.h"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/file_sha256.h"
#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

std::optional<VariantOutcome> met(int types, double tolerance_mm, double surface_dev_mm) {
  VariantOutcome o{.name = "v", .status = "met", .has_figures = true};
  o.types = types;
  o.tolerance_mm = tolerance_mm;
  o.surface_dev_max_mm = surface_dev_mm;
  return o;
}

TEST(SweepFront, holds_exactly_the_met_variants_no_other_met_variant_dominates) {
  std::vector<std::optional<VariantOutcome>> outcomes = {
      met(6, 3, 14),   // front: fewest types at 3 mm with this surface deviation
      met(5, 3, 27),   // front: fewer types, more deviation
      met(5, 5, 12),   // front
      met(5, 5, 39),   // dominated by [2]
      met(3, 10, 11),  // front
      met(3, 10, 33),  // dominated by [4]
      met(2, 3, 5),    // not met below: never on the front, dominates nothing
      std::nullopt,    // not run
  };
  outcomes[6]->status = "not met";
  EXPECT_EQ(pareto_front(outcomes), (std::vector<bool>{true, true, true, false, true, false, false, false}));
}

TEST(SweepFront, equal_figures_are_both_on_it_and_stock_sheets_count_when_nested) {
  std::vector<std::optional<VariantOutcome>> outcomes = {met(5, 3, 10), met(5, 3, 10)};
  EXPECT_EQ(pareto_front(outcomes), (std::vector<bool>{true, true}));
  outcomes[0]->stock_sheets = 17;
  outcomes[1]->stock_sheets = 16;
  EXPECT_EQ(pareto_front(outcomes), (std::vector<bool>{false, true}));
  VariantOutcome failed{.name = "x", .status = "failed", .message = "m"};
  EXPECT_EQ(pareto_front({failed}), std::vector<bool>{false});
}

TEST(SweepFront, a_layout_with_fewer_larger_panels_is_on_it_beside_one_with_fewer_types) {
  std::vector<std::optional<VariantOutcome>> outcomes = {met(5, 5, 39.4), met(30, 5, 40.2), met(31, 5, 41.0)};
  outcomes[0]->panels = 968;  // the architect's layout
  outcomes[1]->panels = 252;  // remeshed at 1.5 m: fewer panels, more types
  outcomes[2]->panels = 252;  // the same layout, worse on types and deviation
  EXPECT_EQ(pareto_front(outcomes), (std::vector<bool>{true, true, false}));
}

TEST(VariantOutcomeJson, round_trips_figures_and_a_failure) {
  VariantOutcome o = *met(7, 3.0, 21.25);
  o.name = "variant-07";
  o.panels = 968;
  o.unique_panels = 2;
  o.repeat_share = 0.99793388429752061;
  o.max_joint_dev_mm = 2.8551234567890123;
  o.seconds = 1.5;
  o.glass_m2 = 253.29;
  o.stock_sheets = 16;
  o.yield_pct = 82.2;
  const VariantOutcome back = variant_outcome_from_json(variant_outcome_json(o));
  EXPECT_EQ(variant_outcome_json(back), variant_outcome_json(o));
  EXPECT_EQ(back.max_joint_dev_mm, o.max_joint_dev_mm);  // exactly: numbers round-trip
  EXPECT_EQ(back.stock_sheets, 16);
  const VariantOutcome failed = variant_outcome_from_json(variant_outcome_json({.name = "variant-02", .status = "failed", .message = "bad"}));
  EXPECT_FALSE(failed.has_figures);
  EXPECT_EQ(failed.message, "bad");
  EXPECT_FALSE(failed.glass_m2);
}

// A planar strip of equilateral triangles: one class, met at once.
std::string strip_obj() {
  std::string obj;
  for (int i = 0; i < 8; ++i) obj += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i + 0.5) + " 0.8660254037844386 0\n";
  for (int i = 0; i < 7; ++i) {
    const int a = 2 * i + 1, b = a + 1, c = a + 2, d = a + 3;
    obj += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";
    obj += "f " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
  }
  return obj;
}

TEST(FinishedSweepVariant, keeps_a_whole_folder_of_this_variant_and_nothing_else) {
  const fs::path dir = testing::fresh_temp_dir("finished_sweep_variant"), sweep = dir / "sweep";
  testing::robust::write_file(dir / "strip.obj", strip_obj());
  SweepSpec spec;
  spec.input = (dir / "strip.obj").string();
  spec.tolerance = "3mm,5mm";
  spec.joint = "12mm";
  const SweepGrid grid = sweep_grid(spec);
  const std::string sha = file_sha256(spec.input);
  fs::create_directories(sweep);
  EXPECT_FALSE(finished_sweep_variant(grid, 0, sweep, sha));  // not run yet
  const VariantOutcome ran = run_sweep_variant(grid, 0, sweep);
  ASSERT_EQ(ran.status, "met") << ran.message;
  EXPECT_EQ(ran.types, 1);
  EXPECT_EQ(ran.panels, 14);
  ASSERT_TRUE(ran.glass_m2 && ran.stock_sheets);
  EXPECT_GT(*ran.glass_m2, 0.0);
  EXPECT_LT(*ran.glass_m2, 14 * 0.4330127 + 1e-9);  // cut glass is less than the nominal triangles' 0.433 m² each
  const std::optional<VariantOutcome> kept = finished_sweep_variant(grid, 0, sweep, sha);
  ASSERT_TRUE(kept);
  EXPECT_EQ(variant_outcome_json(*kept), variant_outcome_json(ran));
  // Another grid whose first variant has other options: not this folder's variant.
  SweepSpec other = spec;
  other.tolerance = "4mm,5mm";
  EXPECT_FALSE(finished_sweep_variant(sweep_grid(other), 0, sweep, sha));
  EXPECT_FALSE(finished_sweep_variant(grid, 0, sweep, std::string(64, '0')));  // another input's bytes
  // A run file changed since it was written: no longer whole.
  std::ofstream(sweep / "variant-01" / "NOTES.txt") << "checked";  // a user's file in the folder is harmless…
  EXPECT_TRUE(finished_sweep_variant(grid, 0, sweep, sha));
  std::ofstream(sweep / "variant-01" / "types.csv", std::ios::app) << "\n";  // …a changed run file is not
  EXPECT_FALSE(finished_sweep_variant(grid, 0, sweep, sha));
}

TEST(SweepRecord, lists_every_variant_with_its_values_outcome_or_not_run_and_the_front) {
  const fs::path dir = testing::fresh_temp_dir("sweep_record");
  testing::robust::write_file(dir / "strip.obj", strip_obj());
  SweepSpec spec;
  spec.input = (dir / "strip.obj").string();
  spec.tolerance = "3mm,5mm,8mm";
  const SweepGrid grid = sweep_grid(spec);
  std::vector<std::optional<VariantOutcome>> outcomes = {met(4, 3, 10), std::nullopt, met(4, 8, 10)};
  outcomes[0]->name = "variant-1";
  write_sweep_record(dir, grid, outcomes, file_sha256(spec.input));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / kSweepRecordName));
  EXPECT_EQ(j["format"], "tessella-sweep");
  ASSERT_EQ(j["variants"].size(), 3u);
  EXPECT_EQ(j["variants"][1]["outcome"]["status"], "not run");
  EXPECT_EQ(j["variants"][2]["values"]["--tolerance"], "8mm");
  EXPECT_EQ(j["variants"][2]["options"]["tolerance"], "8mm");
  EXPECT_EQ(j["front"], nlohmann::json::array({"variant-01"}));  // 3 mm beats 8 mm at equal types and deviation
  EXPECT_TRUE(j["variants"][0]["pareto"]);
  EXPECT_TRUE(fs::is_regular_file(dir / kSweepReportName));
}

}  // namespace
}  // namespace tessella
