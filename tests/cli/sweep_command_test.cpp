// `tessella sweep` (issue 30, docs/design.md §9): bad grids refused before any run, variants whose
// run files are what `tessella rationalize` writes for the same flags, a sweep killed outright and
// run again keeps its whole variants and finishes the rest, and Ctrl-C stops every worker and
// leaves the finished variants whole and recorded.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "package/package_manifest.h"
#include "tests/support/paths.h"
#include "tests/support/spawn_tessella.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::quoted;
using testing::run_tessella;

// Four quick variants (the larger ε converge in a few hundred iterations, also under ASan).
const std::string kGrid = " --tolerance 5mm,10mm --surface-tolerance 20mm,50mm";

fs::path hypar(const fs::path& dir) {
  const fs::path input = dir / "hypar.obj";
  EXPECT_EQ(run_tessella("example hypar -o " + quoted(input)).exit_code, 0);
  return input;
}

// rationalization.json without its timings (every key naming seconds), as the golden test compares.
nlohmann::json without_timings(nlohmann::json j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) it = it.key().find("seconds") != std::string::npos ? j.erase(it) : std::next(it);
    for (auto& [key, value] : j.items()) value = without_timings(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_timings(value);
  }
  return j;
}

// The run files of `folder` in comparable form: timings and the manifest's line for
// rationalization.json aside, every byte.
std::map<std::string, std::string> run_files(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    std::string bytes = testing::robust::read_file(entry.path());
    if (name == "rationalization.json") bytes = without_timings(nlohmann::json::parse(bytes)).dump();
    if (name == kManifestFileName) {
      nlohmann::json manifest = nlohmann::json::parse(bytes)["files"];
      for (auto& file : manifest)
        if (file["path"] == "rationalization.json") file = nullptr;
      bytes = manifest.dump();
    }
    files[name] = bytes;
  }
  return files;
}

std::vector<std::string> hidden_entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename().string()[0] == '.') names.push_back(entry.path().filename().string());
  return names;
}

bool whole(const fs::path& run) {
  const std::optional<FolderManifest> manifest = read_folder_manifest(run);
  return manifest && verify_folder_manifest(run, *manifest).empty();
}

int variant_folders(const fs::path& sweep) {
  int count = 0;
  std::error_code error;
  for (fs::directory_iterator it(sweep, error), end; !error && it != end; it.increment(error))
    count += it->path().filename().string().rfind("variant-", 0) == 0;
  return count;
}

// The sweep in a process group of its own (so that a kill can take its workers too).
pid_t spawn_sweep(const std::vector<std::string>& arguments) { return testing::spawn_tessella(arguments, {}, true); }

void wait_for_variants(const fs::path& sweep, int count) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (variant_folders(sweep) < count && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(variant_folders(sweep), count);
}

TEST(SweepCommand, bad_grids_are_refused_with_exit_2_before_any_run) {
  const fs::path dir = testing::fresh_temp_dir("sweep_bad_grids"), input = hypar(dir), out = dir / "sweep";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--tolerance 3mm,,4mm", "--tolerance '3mm,,4mm': an empty value"},
      {"--tolerance ,", "--tolerance"},
      {"--tolerance 3mm,3mm", "3mm is 3mm again"},
      {"--tolerance 3mm,0.3cm", "0.3cm is 3mm again"},
      {"--tolerance 3mm,4", "--tolerance '4'"},
      {"--surface-tolerance 20mm,none,none", "none is none again"},
      {"--types 8,16", "needs --mode fixed"},
      {"--mode fixed --types 8,x", "--types 'x'"},
      {"--joint 12mm,12", "--joint"},
  };
  for (const auto& [flags, message] : cases) {
    const testing::CommandResult r = run_tessella("sweep " + quoted(input) + " " + flags + " -o " + quoted(out));
    EXPECT_EQ(r.exit_code, 2) << flags;
    EXPECT_NE(r.err.find(message), std::string::npos) << flags << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << flags << ": the sweep folder was made";
  }
  const testing::CommandResult missing = run_tessella("sweep " + quoted(dir / "no.obj") + kGrid + " -o " + quoted(out));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no.obj"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SweepCommand, each_variant_is_the_run_folder_rationalize_writes_for_its_flags) {
  const fs::path dir = testing::fresh_temp_dir("sweep_matches_rationalize"), input = hypar(dir), out = dir / "sweep";
  const testing::CommandResult r =
      run_tessella("sweep " + quoted(input) + " --tolerance 3mm,10mm --surface-tolerance 50mm --jobs 2 -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json record = nlohmann::json::parse(std::ifstream(out / "sweep.json"));
  ASSERT_EQ(record["variants"].size(), 2u);
  const std::vector<std::string> tolerances = {"3mm", "10mm"};
  for (int i = 0; i < 2; ++i) {
    const fs::path alone = dir / ("alone-" + tolerances[i]);
    ASSERT_NE(run_tessella("rationalize " + quoted(input) + " --tolerance " + tolerances[i] +
                           " --surface-tolerance 50mm --quiet -o " + quoted(alone)).exit_code, 2);
    const std::string name = record["variants"][i]["name"];
    EXPECT_EQ(run_files(out / name), run_files(alone)) << name;
    EXPECT_EQ(record["variants"][i]["outcome"]["status"], "met");
  }
  EXPECT_TRUE(fs::is_regular_file(out / "sweep.html"));
}

TEST(SweepCommand, a_sweep_killed_outright_resumes_keeping_its_whole_variants) {
  const fs::path dir = testing::fresh_temp_dir("sweep_resume"), input = hypar(dir), out = dir / "sweep";
  const std::string args = "sweep " + quoted(input) + kGrid + " --jobs 1 -o ";
  ASSERT_EQ(run_tessella(args + quoted(dir / "uninterrupted")).exit_code, 0);
  const pid_t sweep = spawn_sweep({"sweep", input.string(), "--tolerance", "5mm,10mm", "--surface-tolerance",
                                   "20mm,50mm", "--jobs", "1", "-o", out.string()});
  wait_for_variants(out, 2);
  ::kill(-sweep, SIGKILL);  // the sweep and its worker, as a power cut would
  ::waitpid(sweep, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the orphaned worker, if any, is gone too
  const int finished = variant_folders(out);
  ASSERT_LT(finished, 4) << "the kill came after the sweep ended";
  const testing::CommandResult rerun = run_tessella(args + quoted(out));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_NE(rerun.err.find("(" + std::to_string(finished) + " kept)"), std::string::npos) << rerun.err;
  for (int i = 1; i <= 4; ++i) {
    const std::string name = "variant-0" + std::to_string(i);
    EXPECT_TRUE(whole(out / name)) << name;
    EXPECT_EQ(run_files(out / name), run_files(dir / "uninterrupted" / name)) << name;
  }
  EXPECT_EQ(hidden_entries(out), std::vector<std::string>{}) << "the killed worker's staging is left";
}

TEST(SweepCommand, ctrl_c_stops_every_worker_and_leaves_finished_variants_whole_and_recorded) {
  const fs::path dir = testing::fresh_temp_dir("sweep_ctrl_c"), input = hypar(dir), out = dir / "sweep";
  const pid_t sweep = spawn_sweep({"sweep", input.string(), "--tolerance", "3mm,5mm,10mm", "--surface-tolerance",
                                   "20mm,50mm", "--jobs", "2", "-o", out.string()});
  wait_for_variants(out, 1);
  ::kill(sweep, SIGINT);  // to the sweep alone: it passes the signal on to its workers
  int status = 0;
  ::waitpid(sweep, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_NE(::kill(-sweep, 0), 0) << "a worker outlived the sweep";
  const nlohmann::json record = nlohmann::json::parse(std::ifstream(out / "sweep.json"));
  int recorded = 0;
  for (const auto& v : record["variants"]) {
    const std::string status_text = v["outcome"]["status"];
    const bool ran = status_text != "not run";
    EXPECT_TRUE(ran ? status_text == "met" : !fs::exists(out / v["name"].get<std::string>())) << v.dump();
    if (ran) EXPECT_TRUE(whole(out / v["name"].get<std::string>())) << v["name"];
    recorded += ran;
  }
  EXPECT_EQ(recorded, variant_folders(out));  // every finished variant recorded, none half-written
  EXPECT_EQ(hidden_entries(out), std::vector<std::string>{}) << "a stopped worker's staging is left";
}

TEST(SweepCommand, a_failed_variant_is_recorded_with_its_message_and_the_sweep_exits_1) {
  const fs::path dir = testing::fresh_temp_dir("sweep_failed_variant"), input = hypar(dir), out = dir / "sweep";
  const testing::CommandResult r = run_tessella("sweep " + quoted(input) + " --remesh architect,100m -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json record = nlohmann::json::parse(std::ifstream(out / "sweep.json"));
  EXPECT_EQ(record["variants"][0]["outcome"]["status"], "met");
  EXPECT_EQ(record["variants"][1]["outcome"]["status"], "failed");
  const std::string message = record["variants"][1]["outcome"]["message"];
  EXPECT_NE(message.find("hypar.obj"), std::string::npos) << message;  // the refusal, as rationalize --remesh gives it
  EXPECT_FALSE(fs::exists(out / "variant-02"));
  EXPECT_NE(r.err.find("variant-02 (--remesh 100m): failed"), std::string::npos) << r.err;
}

TEST(SweepCommand, a_run_file_edited_since_is_replaced_only_with_force) {
  const fs::path dir = testing::fresh_temp_dir("sweep_force"), input = hypar(dir), out = dir / "sweep";
  const std::string sweep = "sweep " + quoted(input) + " --tolerance 5mm,10mm --quiet -o " + quoted(out);
  ASSERT_EQ(run_tessella(sweep).exit_code, 0);
  std::ofstream(out / "variant-02" / "types.csv", std::ios::app) << "my note\n";
  const testing::CommandResult refused = run_tessella(sweep);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("types.csv"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_NE(testing::robust::read_file(out / "variant-02" / "types.csv").find("my note"), std::string::npos);
  const testing::CommandResult forced = run_tessella(sweep + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(testing::robust::read_file(out / "variant-02" / "types.csv").find("my note"), std::string::npos);
  EXPECT_TRUE(whole(out / "variant-02"));
}

}  // namespace
}  // namespace tessella
