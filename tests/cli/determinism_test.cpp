// Determinism (issue 8): the same input and options give byte-identical outputs across reruns,
// across --threads 1 and 2, and whatever the input's path (absolute, relative) or the working
// directory. rationalization.json records the input path as given and wall-clock timings: it is
// compared as JSON without input.path and every `seconds*` field; every other file byte for byte.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/paths.h"
#include "tests/support/run_timings.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::robust::read_file;

std::string tessella_in(const fs::path& cwd, const std::string& arguments) {
  const testing::CommandResult r = testing::run_command("cd '" + cwd.string() + "' && '" +
                                                        (testing::build_dir() / "tessella").string() + "' " + arguments);
  // 1: ε not met or the audit failed; the outputs are written all the same and must be as stable.
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << arguments << ": " << r.err;
  return r.err;
}

nlohmann::json comparable_run_json(const fs::path& path) {
  nlohmann::json j = nlohmann::json::parse(read_file(path));
  EXPECT_TRUE(j.contains("input") && j["input"].contains("path")) << path;
  j["input"].erase("path");
  testing::erase_timings(j);
  return j;
}

std::set<std::string> files_under(const fs::path& folder) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    files.insert(fs::relative(entry.path(), folder).string() + (entry.is_directory() ? "/" : ""));
  return files;
}

// The manifest lists rationalization.json's SHA-256, which follows its path and timings; the
// rest of the manifest (every other file's checksum, the format and version) is compared exactly.
nlohmann::json comparable_manifest(const fs::path& path) {
  nlohmann::json j = nlohmann::json::parse(read_file(path));
  nlohmann::json files = nlohmann::json::array();
  for (const auto& entry : j["files"])
    if (fs::path(entry["path"].get<std::string>()).filename() != "rationalization.json") files.push_back(entry);
  EXPECT_GT(files.size(), 0u) << path;
  j["files"] = files;
  return j;
}

// Every file of `b` equals the one of `a` (rationalization.json up to path and timings, and the
// manifest up to rationalization.json's checksum).
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const std::set<std::string> files = files_under(a);
  ASSERT_EQ(files, files_under(b));
  int compared = 0;
  for (const std::string& name : files) {
    if (name.back() == '/') continue;
    if (fs::path(name).filename() == "rationalization.json")
      EXPECT_EQ(comparable_run_json(a / name), comparable_run_json(b / name)) << name;
    else if (fs::path(name).filename() == "tessella-manifest.json")
      EXPECT_EQ(comparable_manifest(a / name), comparable_manifest(b / name)) << name;
    else
      EXPECT_TRUE(read_file(a / name) == read_file(b / name)) << name << " differs between " << a << " and " << b;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

struct Layout {
  fs::path in, a, b, c;  ///< the input's folder and three working directories
};

Layout make_layout(const std::string& test) {
  const fs::path dir = testing::fresh_temp_dir(test);
  Layout l{dir / "in", dir / "a", dir / "b", dir / "c"};
  for (const fs::path& p : {l.in, l.a, l.b, l.c}) fs::create_directory(p);
  tessella_in(l.in, "example saddle -o saddle.obj");  // 438 Delaunay triangles of varying shape
  return l;
}

TEST(Determinism, run_packages_are_identical_across_reruns_threads_paths_and_working_directories) {
  const Layout l = make_layout("determinism_run");
  const std::string options = " --tolerance 0.5% --max-types 12 --quiet ";
  const std::string absolute = "'" + (l.in / "saddle.obj").string() + "'";
  tessella_in(l.a, "run " + absolute + options + "--threads 2 -o pkg");
  tessella_in(l.a, "run " + absolute + options + "--threads 2 -o again");
  tessella_in(l.b, "run ../in/saddle.obj" + options + "--threads 1 -o pkg");
  tessella_in(l.in, "run saddle.obj" + options + "--threads 2 -o ../c/pkg");
  ASSERT_TRUE(fs::is_regular_file(l.a / "pkg" / "report.html"));
  expect_same_outputs(l.a / "pkg", l.a / "again");
  expect_same_outputs(l.a / "pkg", l.b / "pkg");
  expect_same_outputs(l.a / "pkg", l.c / "pkg");
  // The comparison is not vacuous: the recorded paths differ as given.
  EXPECT_NE(read_file(l.a / "pkg" / "rationalization.json"), read_file(l.b / "pkg" / "rationalization.json"));
}

TEST(Determinism, cluster_rationalize_fabricate_and_fair_outputs_are_identical_across_paths_and_threads) {
  const Layout l = make_layout("determinism_commands");
  const std::string absolute = "'" + (l.in / "saddle.obj").string() + "'";
  for (const auto& [cwd, input, threads] : {std::tuple{l.a, absolute, "2"}, std::tuple{l.b, std::string("../in/saddle.obj"), "1"}}) {
    const std::string t = std::string(" --threads ") + threads + " --quiet ";
    tessella_in(cwd, "cluster " + input + " --types 6" + t + "-o cluster");
    tessella_in(cwd, "rationalize " + input + " --tolerance 0.5% --mode fixed --types 6 --max-iterations 30" + t +
                         "-o run");
    tessella_in(cwd, "fabricate run --quiet -o pkg");
    tessella_in(cwd, "fair " + input + " --iterations 30" + t + "-o faired.obj");
  }
  expect_same_outputs(l.a / "cluster", l.b / "cluster");
  expect_same_outputs(l.a / "run", l.b / "run");
  expect_same_outputs(l.a / "pkg", l.b / "pkg");
  for (const char* name : {"faired.obj", "faired-errors.csv", "faired-errors-before.ply", "faired-errors-after.ply"}) {
    ASSERT_TRUE(fs::is_regular_file(l.a / name)) << name;
    EXPECT_TRUE(read_file(l.a / name) == read_file(l.b / name)) << name;
  }
}

}  // namespace
}  // namespace tessella
