// audit.json by one field table (package/audit_json): what is written reads back figure for
// figure, the derived figures are written from the others, and an edited figure of the wrong type
// is refused naming its key.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "package/audit_json.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

AuditSummary sample_audit() {
  AuditSummary a;
  a.tolerance_absolute = 0.003, a.tolerance_relative = 0.0003, a.diagonal = 10.0;
  a.panels = 1280, a.types = 96, a.joints = 1859;
  a.repeat = {.types_repeated = 90, .unique_panels = 6, .repeat_share = 1274.0 / 1280.0};
  a.dev_max = 0.0029, a.dev_mean = 0.0011, a.dev_rms = 0.0013, a.dev_p95 = 0.0025;
  a.max_opening = 0.0021, a.max_overlap = 0.0017, a.max_slip = 0.0009, a.max_step = 0.0004;
  a.corner_dev_max = 0.0015, a.corner_dev_mean = 0.0006, a.corner_dev_rms = 0.0007;
  a.surface_dev_max = 0.041, a.surface_dev_mean = 0.012;
  a.violations = 2;
  a.joint_width = 0.012, a.joint_min = 0.006, a.joint_max = 0.018, a.clashes = 1, a.out_of_range = 3;
  a.surface_tolerance = 0.05, a.surface_pass = true, a.pass = false;
  a.worst = {{"J00007", "T01-0001", "T02-0003", 0.0029}, {"J00042", "T03-0002", "T01-0009", 0.0028}};
  return a;
}

fs::path written(const std::string& name, const std::string& text) {
  const fs::path path = testing::fresh_temp_dir(name) / "audit.json";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(AuditJson, what_is_written_reads_back_figure_for_figure) {
  const AuditSummary a = sample_audit();
  const fs::path path = written("audit_json_round_trip", audit_json_text(a, LengthUnit::m, std::nullopt, 2));
  const AuditSummary b = read_audit_json(path.string(), {});
  EXPECT_EQ(b.tolerance_absolute, a.tolerance_absolute);
  EXPECT_EQ(b.tolerance_relative, a.tolerance_relative);
  EXPECT_NEAR(b.diagonal, a.diagonal, 1e-12);  // derived: absolute / relative
  EXPECT_EQ(std::tie(b.panels, b.types, b.joints, b.violations, b.clashes, b.out_of_range),
            std::tie(a.panels, a.types, a.joints, a.violations, a.clashes, a.out_of_range));
  EXPECT_EQ(std::tie(b.repeat.types_repeated, b.repeat.unique_panels, b.repeat.repeat_share),
            std::tie(a.repeat.types_repeated, a.repeat.unique_panels, a.repeat.repeat_share));
  for (const auto member : {&AuditSummary::dev_max, &AuditSummary::dev_mean, &AuditSummary::dev_rms, &AuditSummary::dev_p95,
                            &AuditSummary::max_opening, &AuditSummary::max_overlap, &AuditSummary::max_slip,
                            &AuditSummary::max_step, &AuditSummary::corner_dev_max, &AuditSummary::corner_dev_mean,
                            &AuditSummary::corner_dev_rms, &AuditSummary::surface_dev_max, &AuditSummary::surface_dev_mean,
                            &AuditSummary::joint_width, &AuditSummary::joint_min, &AuditSummary::joint_max,
                            &AuditSummary::surface_tolerance})
    EXPECT_EQ(b.*member, a.*member);
  EXPECT_EQ(b.surface_pass, a.surface_pass);
  EXPECT_EQ(b.pass, a.pass);
  ASSERT_EQ(b.worst.size(), 2u);
  EXPECT_EQ(b.worst[1].joint_id, "J00042");
  EXPECT_EQ(b.worst[1].panel_b, "T01-0009");
  EXPECT_EQ(b.worst[1].dev, 0.0028);
}

TEST(AuditJson, derived_figures_follow_from_the_others_and_the_layout_note_comes_first) {
  const AuditSummary a = sample_audit();
  const nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(audit_json_text(a, LengthUnit::mm, std::string("layout: remeshed at 1 m"), -1));
  EXPECT_EQ(j.begin().key(), "layout");
  EXPECT_EQ(j["tolerance"]["units"], "mm");
  EXPECT_DOUBLE_EQ(j["joint_width"]["narrowest"].get<double>(), a.joint_width - a.max_overlap);
  EXPECT_DOUBLE_EQ(j["joint_width"]["widest"].get<double>(), a.joint_width + a.max_opening);
  EXPECT_EQ(j["checks"]["joint_tolerance"], false);  // 2 violations
  EXPECT_EQ(j["checks"]["joint_clash"], false);       // 1 clash
  EXPECT_EQ(j["checks"]["joint_range"], false);       // 3 out of range
  EXPECT_EQ(j["checks"]["surface_tolerance"], true);
  AuditSummary none = a;
  none.surface_tolerance = 0.0;  // no bound stated: null, read back as 0
  const nlohmann::json k = nlohmann::json::parse(audit_json_text(none, LengthUnit::m, std::nullopt, -1));
  EXPECT_TRUE(k["surface_tolerance"]["absolute"].is_null());
  EXPECT_EQ(read_audit_json(written("audit_json_null_bound", k.dump()).string(), {}).surface_tolerance, 0.0);
}

TEST(AuditJson, a_figure_of_the_wrong_type_or_missing_is_refused_naming_its_key) {
  const nlohmann::ordered_json good =
      nlohmann::ordered_json::parse(audit_json_text(sample_audit(), LengthUnit::m, std::nullopt, -1));
  const auto refused = [&](const std::string& name, auto edit, const std::string& message) {
    nlohmann::ordered_json j = good;
    edit(j);
    const fs::path path = written(name, j.dump());
    try {
      read_audit_json(path.string(), {});
      ADD_FAILURE() << name << ": accepted";
    } catch (const InvalidInput& error) {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    }
  };
  refused("audit_json_half_panel", [](auto& j) { j["counts"]["panels"] = 1280.5; }, "'counts.panels' is not an integer");
  refused("audit_json_no_p95", [](auto& j) { j["joint_dev"].erase("p95"); }, "missing 'joint_dev.p95'");
  refused("audit_json_text_pass", [](auto& j) { j["pass"] = "yes"; }, "'pass' is not true or false");
  refused("audit_json_worst_dev", [](auto& j) { j["worst"][1]["dev"] = "big"; }, "'worst[1].dev' is not a finite number");
  refused("audit_json_gap_array", [](auto& j) { j["gap"] = nlohmann::ordered_json::array(); }, "'gap' is not an object");
}

TEST(AuditJson, an_older_audit_without_repeat_figures_or_physical_checks_reads_with_the_fallback) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(audit_json_text(sample_audit(), LengthUnit::m, std::nullopt, -1));
  for (const char* key : {"types_repeated", "unique_panels", "repeat_share"}) j["counts"].erase(key);
  j.erase("joint_width");
  j.erase("surface_tolerance");
  j.erase("checks");
  const RepeatShare fallback{.types_repeated = 5, .unique_panels = 7, .repeat_share = 0.5};
  const AuditSummary read = read_audit_json(written("audit_json_older", j.dump()).string(), fallback);
  EXPECT_EQ(read.repeat.types_repeated, 5);
  EXPECT_EQ(read.repeat.unique_panels, 7);
  EXPECT_EQ(read.joint_width, 0.0);        // not checked
  EXPECT_EQ(read.surface_tolerance, 0.0);  // none stated
  EXPECT_TRUE(read.surface_pass);
}

}  // namespace
}  // namespace tessella
