// The quality floor of skew fairing (issue 4), as the seed reports it in Chapter IV §H: the final
// skew energy as a share of the input's. Run through `tessella fair` with its defaults on the
// built-in patches (sampled as the seed samples them), the paraboloid with its corners pinned, and
// a scanned closed model (the seed's were the Venus and the Bunny; ours is the kitten).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;
using testing::quoted;
using testing::run_tessella;
using testing::source_dir;

nlohmann::json fair_summary(const std::string& test, const std::filesystem::path& input,
                            const std::string& options) {
  const auto dir = fresh_temp_dir(test);
  const auto r = run_tessella("fair " + quoted(input) + " " + options + " --json --quiet -o " +
                              quoted(dir / "faired.obj"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(FairSeedFloors, algebraic_patches_fall_below_one_percent_of_their_initial_energy) {
  for (const char* shape : {"bump", "saddle", "wavy"}) {
    const auto summary = fair_summary(std::string("fair_floor_") + shape,
                                      source_dir() / "examples/obj" / (std::string(shape) + ".obj"), "");
    EXPECT_EQ(summary["vertices"], 240) << shape;  // 200 random interior + 40 boundary points
    EXPECT_GT(summary["energy_before"].get<double>(), 0.0) << shape;
    EXPECT_LT(summary["ratio"].get<double>(), 0.01) << shape;
  }
}

TEST(FairSeedFloors, paraboloid_with_its_corners_pinned_keeps_at_most_two_and_a_half_percent) {
  const auto summary = fair_summary("fair_floor_paraboloid", source_dir() / "examples/obj/paraboloid.obj",
                                    "--pin corners");
  EXPECT_EQ(summary["pinned"], 4);
  EXPECT_LE(summary["ratio"].get<double>(), 0.025);
}

TEST(FairSeedFloors, scanned_closed_model_keeps_at_most_eighteen_percent_free_and_on_the_surface) {
  const auto kitten = source_dir() / "tests/data/models/kitten_genus1.ply";
  for (const char* options : {"", "--on-surface"}) {
    const auto summary = fair_summary("fair_floor_kitten", kitten, options);
    EXPECT_EQ(summary["faces"], 25246) << options;
    EXPECT_LE(summary["ratio"].get<double>(), 0.18) << options;
    // The mean vertex stays far closer to the input than one edge (≈ 0.2 % of the diagonal here).
    EXPECT_LT(summary["surface_dev"]["mean_relative"].get<double>(), 0.001) << options;
  }
}

}  // namespace
}  // namespace tessella
