#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::run_tessella;

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(FabricateEndToEnd, rationalize_fabricate_and_audit_agree_on_the_dome) {
  // The dome example (576 faces, 30 m diagonal) at ε = 20 mm: rationalize reaches it in ~2 s.
  const fs::path dir = testing::fresh_temp_dir("fabricate_end_to_end");
  ASSERT_EQ(run_tessella("example dome -o " + testing::quoted(dir / "dome.obj")).exit_code, 0);
  const testing::CommandResult rationalized =
      run_tessella("rationalize " + testing::quoted(dir / "dome.obj") + " --tolerance 20mm --quiet -o " + testing::quoted(dir / "run"));
  ASSERT_TRUE(rationalized.exit_code == 0 || rationalized.exit_code == 1) << rationalized.err;
  const testing::CommandResult fabricated =
      run_tessella("fabricate " + testing::quoted(dir / "run") + " --quiet -o " + testing::quoted(dir / "pkg"));
  ASSERT_TRUE(fabricated.exit_code == 0 || fabricated.exit_code == 1) << fabricated.err;
  const testing::CommandResult audited = run_tessella("audit " + testing::quoted(dir / "pkg") + " --json");
  EXPECT_EQ(audited.exit_code, fabricated.exit_code);

  const nlohmann::json run = read_json(dir / "run" / "rationalization.json");
  const nlohmann::json audit = read_json(dir / "pkg" / "audit.json");
  const nlohmann::json recomputed = nlohmann::json::parse(audited.out);
  EXPECT_EQ(recomputed["joint_dev"], audit["joint_dev"]);
  EXPECT_EQ(recomputed["matches_stored"], true);
  // Two independent computations of the ε test: rationalize's own and the package audit's (which
  // also checks the joints physically: a 20 mm ε may let panels clash on a 12 mm joint).
  const bool met = run["status"]["met_tolerance"].get<bool>();
  EXPECT_EQ(met, audit["checks"]["joint_tolerance"].get<bool>() && audit["checks"]["surface_tolerance"].get<bool>());
  EXPECT_EQ(audit["pass"].get<bool>(), met && audit["checks"]["joint_clash"].get<bool>() &&
                                           audit["checks"]["joint_range"].get<bool>());
  EXPECT_EQ(rationalized.exit_code, met ? 0 : 1);
  if (met) {
    // The history also lists merge attempts after the returned iterate: status names which it is.
    const int kept = run["status"]["result_iteration"].get<int>();
    ASSERT_GE(kept, 1);
    ASSERT_LE(kept, static_cast<int>(run["history"].size()));
    EXPECT_NEAR(run["history"][kept - 1]["max_joint_dev"].get<double>(), audit["joint_dev"]["max"].get<double>(), 1e-9);
    EXPECT_NEAR(run["status"]["max_joint_dev"].get<double>(), audit["joint_dev"]["max"].get<double>(), 1e-9);
  }
  EXPECT_EQ(audit["counts"]["panels"], 576);
  EXPECT_EQ(audit["counts"]["types"], run["types"].size());
}

}  // namespace
}  // namespace tessella
