// The audit's property (issue 31): a random single edit to a random field of any package file —
// a CSV field, a JSON value, a byte of any other file — with the manifest fixed to match fails
// the audit (exit 1) and names the file. Base files (surface.obj, panels.csv, types.csv,
// fabrication.json) may instead make the package unreadable (exit 2); their edits must still fail. The run record's
// figures that the package determines are edited in audit_command_test; those it cannot
// determine (timings, energies, the input's path) are guarded by the manifest alone.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/file_sha256.h"
#include "package/run_folder.h"
#include "tests/support/consistent_run.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

fs::path small_package(const fs::path& dir) {
  Panelization panelization = testing::flat_equilateral_grid(4, 5, 1.0);
  testing::jiggle_panels(panelization, 0.0002, 0.0002, 7);
  testing::write_hand_built_run(dir / "run", panelization);
  EXPECT_EQ(testing::run_tessella("fabricate " + testing::quoted(dir / "run") + " --quiet -o " +
                                  testing::quoted(dir / "pkg")).exit_code, 0);
  return dir / "pkg";
}

// A CSV field of a random data row and column changed: a number moved in its last printed digit
// (or by one), a text field given a character more.
std::string edited_csv(const std::string& text, std::mt19937& rng) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.size() < 2) return text + "x";
  std::string& line = lines[1 + rng() % (lines.size() - 1)];
  std::vector<size_t> starts = {0};
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (line[i] == ',' && !quoted) starts.push_back(i + 1);
  }
  const size_t start = starts[rng() % starts.size()];
  size_t end = line.find(',', start);
  if (end == std::string::npos || line[start] == '"') end = line.size();
  const std::string field = line.substr(start, end - start);
  // A number moves by a millionth of itself and a millionth of a unit (a µm in a metre model,
  // far below any tolerance yet far above the audit's 1e-9): an edit that matters, not noise in
  // its 17th digit. An integer moves by one.
  std::string edited = field + "x";
  if (!field.empty() && field.find_first_not_of("0123456789-") == std::string::npos) {
    edited = std::to_string(std::stoll(field) + 1);
  } else if (!field.empty() && field.find_first_not_of("0123456789.-e+") == std::string::npos) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", std::stod(field) * (1 + 1e-6) + 1e-6);
    edited = text;
  }
  line.replace(start, end - start, edited);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

void edit_random_leaf(Json& value, std::mt19937& rng) {
  if (value.is_object() && !value.empty()) {
    auto it = value.begin();
    std::advance(it, rng() % value.size());
    return edit_random_leaf(it.value(), rng);
  }
  if (value.is_array() && !value.empty()) return edit_random_leaf(value[rng() % value.size()], rng);
  if (value.is_boolean()) value = !value.get<bool>();
  else if (value.is_number_integer()) value = value.get<long long>() + 1;
  else if (value.is_number()) value = value.get<double>() * (1 + 1e-6) + 1e-6;
  else if (value.is_string()) value = value.get<std::string>() + "x";
  else value = 1;
}

std::string edited(const std::string& file, const std::string& bytes, std::mt19937& rng) {
  if (file.size() > 4 && file.compare(file.size() - 4, 4, ".csv") == 0) return edited_csv(bytes, rng);
  if (file.size() > 5 && file.compare(file.size() - 5, 5, ".json") == 0) {
    Json json = Json::parse(bytes);
    edit_random_leaf(json, rng);
    return json.dump(1) + "\n";
  }
  std::string out = bytes;
  out[rng() % out.size()] ^= 0x01;
  return out;
}

TEST(AuditProperty, a_random_single_edit_to_any_package_file_fails_the_audit_and_names_the_file) {
  const fs::path dir = testing::fresh_temp_dir("audit_property");
  const fs::path pkg = small_package(dir);
  ASSERT_EQ(testing::run_tessella("audit " + testing::quoted(pkg)).exit_code, 0);
  const Json manifest = Json::parse(testing::read_file(pkg / "tessella-manifest.json"));
  // What the package is rebuilt from: an edit there changes the rebuild or makes it unreadable.
  const std::set<std::string> base = {"surface.obj", "panels.csv", "types.csv", "fabrication.json"};
  std::mt19937 rng(31);
  int edits = 0;
  for (const Json& entry : manifest["files"]) {
    const std::string file = entry["path"];
    if (file == "rationalization.json") continue;  // its derivable figures: audit_command_test
    const std::string original = testing::read_file(pkg / file);
    const std::string changed = edited(file, original, rng);
    if (changed == original) continue;
    std::ofstream(pkg / file, std::ios::binary) << changed;
    Json fixed = manifest;
    for (Json& e : fixed["files"])
      if (e["path"] == file) {
        e["sha256"] = file_sha256((pkg / file).string());
        e["bytes"] = changed.size();
      }
    std::ofstream(pkg / "tessella-manifest.json", std::ios::binary) << fixed.dump(1) << "\n";
    const testing::CommandResult r = testing::run_tessella("audit " + testing::quoted(pkg));
    if (base.count(file)) {
      EXPECT_NE(r.exit_code, 0) << file;
    } else {
      EXPECT_EQ(r.exit_code, 1) << file << "\n" << r.out << r.err;
      EXPECT_NE(r.out.find("    " + file), std::string::npos) << file << "\n" << r.out;
    }
    std::ofstream(pkg / file, std::ios::binary) << original;
    std::ofstream(pkg / "tessella-manifest.json", std::ios::binary) << manifest.dump(1) << "\n";
    ++edits;
  }
  EXPECT_GE(edits, 20);
}

}  // namespace
}  // namespace tessella
