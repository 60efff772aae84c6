// Golden outputs (issue 29): a refactoring must not change what users get. Every shipped example is
// run through `tessella run` at its defaults (and a remeshed run, a fair and a cluster), and every
// file it writes is compared by SHA-256 with tests/data/golden/outputs.txt, recorded from the
// Release build before the package layer was split out of formats/. rationalization.json is
// compared without input.path and its timings (every key naming seconds), the manifest without that file's
// checksum (tests/cli/determinism_test.cpp says why); every other file byte for byte.
//
// A change that means to change outputs records them again: TESSELLA_UPDATE_GOLDEN=1 ctest -R
// GoldenOutputs, and the diff of outputs.txt shows what moved. Sanitized builds skip the
// comparison: the hashes are the Release build's.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/file_sha256.h"
#include "tests/support/paths.h"
#include "tests/support/run_timings.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  const char* name;       ///< the output's folder or file stem, and the key in outputs.txt
  const char* arguments;  ///< after `tessella`, run in examples/obj, with {out} for the output
};

const GoldenCase golden_cases[] = {
    {"barrel-vault", "run barrel-vault.obj --quiet -o {out}"},
    {"bump", "run bump.obj --quiet -o {out}"},
    {"dome", "run dome.obj --quiet -o {out}"},
    {"genus3", "run genus3.obj --quiet -o {out}"},
    {"hypar", "run hypar.obj --quiet -o {out}"},
    {"membrane", "run membrane.obj --quiet -o {out}"},
    {"paraboloid", "run paraboloid.obj --quiet -o {out}"},
    {"saddle", "run saddle.obj --quiet -o {out}"},
    {"torus", "run torus.obj --quiet -o {out}"},
    {"wavy", "run wavy.obj --quiet -o {out}"},
    {"hypar-remeshed", "run hypar.obj --remesh mean --quiet -o {out}"},
    {"hypar-sweep", "run hypar.obj --surface-tolerance 20mm,none --quiet -o {out}"},
    {"saddle-faired", "fair saddle.obj --quiet -o {out}/faired.obj"},
    {"saddle-cluster", "cluster saddle.obj --types 6 --quiet -o {out}"},
};

fs::path golden_file() { return testing::source_dir() / "tests" / "data" / "golden" / "outputs.txt"; }

std::string replaced(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

// The bytes compared for `file`: the file itself, or its JSON without what changes between runs.
std::string comparable_text(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name != "rationalization.json" && name != "tessella-manifest.json") return testing::read_file(file);
  nlohmann::json j = nlohmann::json::parse(testing::read_file(file));
  if (name == "rationalization.json") {
    if (j.contains("input")) j["input"].erase("path");
    testing::erase_timings(j);
  } else {
    nlohmann::json files = nlohmann::json::array();
    for (const auto& entry : j["files"])
      if (fs::path(entry["path"].get<std::string>()).filename() != "rationalization.json") files.push_back(entry);
    j["files"] = files;
  }
  return j.dump(1);
}

std::string sha256_of_text(const fs::path& scratch, const std::string& text) {
  std::ofstream(scratch, std::ios::binary) << text;
  return file_sha256(scratch.string());
}

// "sha256  name/relative/path" for every file the case wrote, sorted by path.
std::map<std::string, std::string> hashes_of(const fs::path& output, const std::string& name, const fs::path& scratch) {
  std::map<std::string, std::string> hashes;
  for (const auto& entry : fs::recursive_directory_iterator(output)) {
    if (!entry.is_regular_file()) continue;
    const std::string key = name + "/" + fs::relative(entry.path(), output).generic_string();
    hashes[key] = sha256_of_text(scratch, comparable_text(entry.path()));
  }
  return hashes;
}

std::map<std::string, std::string> recorded_hashes(const std::string& name) {
  std::map<std::string, std::string> hashes;
  std::ifstream in(golden_file());
  std::string sha, key;
  while (in >> sha >> key)
    if (key.rfind(name + "/", 0) == 0) hashes[key] = sha;
  return hashes;
}

// Replaces the case's lines of outputs.txt (TESSELLA_UPDATE_GOLDEN=1).
void record_hashes(const std::string& name, const std::map<std::string, std::string>& hashes) {
  std::map<std::string, std::string> all;
  {
    std::ifstream in(golden_file());
    std::string sha, key;
    while (in >> sha >> key)
      if (key.rfind(name + "/", 0) != 0) all[key] = sha;
  }
  for (const auto& [key, sha] : hashes) all[key] = sha;
  fs::create_directories(golden_file().parent_path());
  std::ofstream out(golden_file(), std::ios::binary);
  for (const auto& [key, sha] : all) out << sha << "  " << key << "\n";
}

class GoldenOutputs : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenOutputs, every_file_is_the_recorded_bytes) {
#ifdef TESSELLA_SANITIZED_BUILD
  GTEST_SKIP() << "the recorded hashes are the Release build's";
#endif
  const GoldenCase& c = GetParam();
  const fs::path dir = testing::fresh_temp_dir(std::string("golden_") + c.name);
  const fs::path output = dir / c.name;
  // Run where the examples are, so that the input is named as "hypar.obj" wherever the clone is
  // (a remeshed run's note names it in every output).
  const std::string arguments = replaced(c.arguments, "{out}", testing::quoted(output));
  if (std::string(c.arguments).find("{out}/") != std::string::npos) fs::create_directories(output);
  // The issue date is today's unless SOURCE_DATE_EPOCH fixes it: without it the hashes held for
  // one day only (2026-01-01 here, as the Python tests use).
  const testing::CommandResult r = testing::run_command("cd " + testing::quoted(testing::source_dir() / "examples" / "obj") +
                                                        " && SOURCE_DATE_EPOCH=1767225600 " +
                                                        testing::quoted(testing::build_dir() / "tessella") + " " + arguments);
  // 1: a tolerance not met; the files are written all the same and must be as they were.
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << arguments << ": " << r.err;
  const std::map<std::string, std::string> hashes = hashes_of(output, c.name, dir / "scratch");
  ASSERT_FALSE(hashes.empty()) << arguments;
  if (std::getenv("TESSELLA_UPDATE_GOLDEN")) {
    record_hashes(c.name, hashes);
    return;
  }
  const std::map<std::string, std::string> recorded = recorded_hashes(c.name);
  ASSERT_FALSE(recorded.empty()) << "no hashes of " << c.name << " in " << golden_file();
  std::set<std::string> names;
  for (const auto& [key, sha] : hashes) names.insert(key);
  for (const auto& [key, sha] : recorded) names.insert(key);
  for (const std::string& key : names) {
    const auto now = hashes.find(key);
    const auto then = recorded.find(key);
    if (now == hashes.end()) ADD_FAILURE() << key << " is no longer written";
    else if (then == recorded.end()) ADD_FAILURE() << key << " is new";
    else EXPECT_EQ(now->second, then->second) << key << " differs from the recorded bytes";
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedExamples, GoldenOutputs, ::testing::ValuesIn(golden_cases),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) {
                           return replaced(info.param.name, "-", "_");
                         });

}  // namespace
}  // namespace tessella
