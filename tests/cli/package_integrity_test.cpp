// Issue 20, data loss, audit and signals: a folder is tessella's by its manifest, not by a file
// name; files a user adds to a package survive a rerun; `tessella audit` rebuilds every file and
// fails on any tampering, naming the file; SIGINT/SIGTERM remove the unfinished output.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/spawn_tessella.h"
#include <nlohmann/json.hpp>

#include "package/package_manifest.h"
#include "package/run_folder.h"
#include "tests/support/consistent_run.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/folder_listing.h"
#include "tests/support/robust_files.h"
#include "tests/support/paths.h"

extern char** environ;

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::quoted;
using testing::run_tessella;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A run folder written by the library (no manifest: as before the manifest existed) and the
// package the binary makes of it.
fs::path hand_built_run(const fs::path& dir) {
  RunFolder run;
  run.panelization = testing::flat_equilateral_grid(5, 6, 1.0);
  testing::jiggle_panels(run.panelization, 0.0002, 0.0002, 29);
  run.info.input_faces = static_cast<int>(run.panelization.surface.F.rows());
  run.info.input_diagonal = bounding_box_diagonal(run.panelization.surface);
  run.info.input_sha256 = std::string(64, '1');
  run.info.tolerance = {.value = 0.003, .is_relative = false};
  fs::create_directories(dir / "run");
  testing::record_joint_figures(run);
  write_run_folder((dir / "run").string(), run, panel_table(run.panelization));
  return dir / "run";
}

fs::path fabricated(const fs::path& dir, const std::string& name = "pkg") {
  const fs::path run = fs::exists(dir / "run") ? dir / "run" : hand_built_run(dir);
  const auto made = run_tessella("fabricate " + quoted(run) + " --quiet -o " + quoted(dir / name));
  EXPECT_EQ(made.exit_code, 0) << made.err;
  return dir / name;
}

// Every file under `folder` with its bytes, for "nothing changed" checks.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    files[entry.path().lexically_relative(folder).generic_string()] =
        entry.is_regular_file() ? testing::read_file(entry.path()) : std::string("<folder>");
  return files;
}

// ---- the manifest: which folders tessella may replace ----

TEST(PackageManifest, a_package_lists_every_file_it_wrote_with_its_sha256) {
  const fs::path pkg = fabricated(testing::fresh_temp_dir("manifest_lists"));
  const std::optional<FolderManifest> manifest = read_folder_manifest(pkg);
  ASSERT_TRUE(manifest.has_value());
  EXPECT_EQ(manifest->kind, FolderKind::package);
  EXPECT_EQ(manifest->tool_version, TESSELLA_VERSION);
  size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(pkg)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(manifest->files.size() + 1, files);  // all but the manifest itself
  EXPECT_TRUE(verify_folder_manifest(pkg, *manifest).empty());
  // Deterministic: the same run and options give the same manifest bytes.
  const fs::path again = fabricated(pkg.parent_path(), "pkg2");
  EXPECT_EQ(testing::read_file(pkg / kManifestFileName), testing::read_file(again / kManifestFileName));
}

TEST(PackageManifest, a_folder_that_merely_holds_rationalization_json_is_refused_and_nothing_is_deleted) {
  const fs::path dir = testing::fresh_temp_dir("manifest_foreign");
  hand_built_run(dir);
  const fs::path mine = dir / "mine";
  fs::create_directories(mine / "important");
  write_text(mine / "rationalization.json", "{}");
  write_text(mine / "thesis.tex", "\\documentclass{article}\n");
  write_text(mine / "important" / "data.txt", "keep\n");
  const auto before = snapshot(mine);
  const fs::path example = dir / "saddle.obj";
  ASSERT_EQ(run_tessella("example saddle -o " + quoted(example)).exit_code, 0);
  for (const std::string& command :
       {"fabricate " + quoted(dir / "run"), "rationalize " + quoted(example), "run " + quoted(example)}) {
    const auto r = run_tessella(command + " --quiet -o " + quoted(mine));
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find(mine.string() + ": output folder exists and is not a tessella"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(snapshot(mine), before) << command;
  }
  EXPECT_EQ(testing::names_in(dir), (std::vector<std::string>{"mine", "run", "saddle.obj"}));
}

TEST(PackageManifest, files_a_user_adds_to_a_package_survive_a_rerun_and_do_not_disturb_the_audit) {
  const fs::path dir = testing::fresh_temp_dir("manifest_user_files");
  const fs::path pkg = fabricated(dir);
  write_text(pkg / "NOTES.txt", "site visit 3 March\n");
  fs::create_directories(pkg / "photos" / "day1");
  write_text(pkg / "photos" / "day1" / "north.jpg", std::string("\xff\xd8\xff", 3) + "jpeg bytes");
  write_text(pkg / "drawings" / "markup.txt", "check T001\n");
  // Another joint width: every drawing changes, the user's files must not.
  const auto r = run_tessella("fabricate " + quoted(dir / "run") + " --joint 10mm --quiet -o " + quoted(pkg));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::read_file(pkg / "NOTES.txt"), "site visit 3 March\n");
  EXPECT_EQ(testing::read_file(pkg / "photos" / "day1" / "north.jpg"), std::string("\xff\xd8\xff", 3) + "jpeg bytes");
  EXPECT_EQ(testing::read_file(pkg / "drawings" / "markup.txt"), "check T001\n");
  const nlohmann::json record = nlohmann::json::parse(testing::read_file(pkg / "fabrication.json"));
  EXPECT_EQ(record["job"]["joint_width_mm"], 10.0);
  // The manifest lists tessella's files only; the audit leaves the user's alone.
  const std::optional<FolderManifest> manifest = read_folder_manifest(pkg);
  ASSERT_TRUE(manifest.has_value());
  for (const ManifestEntry& entry : manifest->files) {
    EXPECT_NE(entry.path, "NOTES.txt");
    EXPECT_EQ(entry.path.rfind("photos", 0), std::string::npos);
  }
  const auto audit = run_tessella("audit " + quoted(pkg));
  EXPECT_EQ(audit.exit_code, 0) << audit.out;
  EXPECT_EQ(testing::names_in(dir), (std::vector<std::string>{"pkg", "run"}));  // no staging left
}

TEST(PackageManifest, a_user_file_where_the_new_package_writes_one_of_its_own_is_refused_and_kept) {
  const fs::path dir = testing::fresh_temp_dir("manifest_collision");
  const fs::path pkg = fabricated(dir);
  // surface_dev.csv is not written for this run; the user put one there.
  ASSERT_FALSE(fs::exists(pkg / "surface_dev.csv"));
  const fs::path run = dir / "run";
  std::ostringstream deviations;
  deviations << "vertex,surface_dev_m\n";
  const RunFolder folder = read_run_folder(run.string());
  for (long v = 0; v < folder.panelization.surface.V.rows(); ++v) deviations << v << ",0.0001\n";
  write_text(run / "surface_dev.csv", deviations.str());
  write_text(pkg / "surface_dev.csv", "my own\n");
  const auto before = snapshot(pkg);
  const auto r = run_tessella("fabricate " + quoted(run) + " --quiet -o " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("surface_dev.csv: was not written by tessella"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(pkg), before);
}

TEST(PackageManifest, a_folder_from_before_the_manifest_is_replaced_only_when_it_holds_nothing_but_tessella_names) {
  const fs::path dir = testing::fresh_temp_dir("manifest_pre");
  const fs::path pkg = fabricated(dir);
  // A package as written before the manifest and fabrication.json existed.
  fs::remove(pkg / kManifestFileName);
  fs::remove(pkg / "fabrication.json");
  fs::copy(pkg, dir / "old_pkg", fs::copy_options::recursive);
  // Only tessella's names: replaced, and the new one has a manifest.
  auto r = run_tessella("fabricate " + quoted(dir / "run") + " --quiet -o " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(pkg / kManifestFileName));
  // With a file of the user's it cannot tell from its own: refused, naming it, nothing touched.
  write_text(dir / "old_pkg" / "NOTES.txt", "mine\n");
  const auto before = snapshot(dir / "old_pkg");
  r = run_tessella("fabricate " + quoted(dir / "run") + " --quiet -o " + quoted(dir / "old_pkg"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("NOTES.txt"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir / "old_pkg"), before);
  // The run folder the library wrote (no manifest) is one too: rationalize may replace it.
  const fs::path example = dir / "saddle.obj";
  ASSERT_EQ(run_tessella("example saddle -o " + quoted(example)).exit_code, 0);
  r = run_tessella("rationalize " + quoted(example) + " --tolerance 5% --max-iterations 3 --quiet -o " + quoted(dir / "run"));
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "run" / kManifestFileName));
  EXPECT_EQ(read_folder_manifest(dir / "run")->kind, FolderKind::run);
}

TEST(PackageManifest, a_manifest_that_is_not_ours_or_a_file_of_the_output_as_input_is_refused) {
  const fs::path dir = testing::fresh_temp_dir("manifest_bad");
  const fs::path pkg = fabricated(dir);
  // The package's own surface as the input of a run into it: the run would replace its input.
  const std::string surface = testing::read_file(pkg / "surface.obj");
  auto r = run_tessella("rationalize " + quoted(pkg / "surface.obj") + " --quiet -o " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a file of the output folder"), std::string::npos) << r.err;
  r = run_tessella("run " + quoted(pkg / "surface.obj") + " --quiet -o " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(testing::read_file(pkg / "surface.obj"), surface);
  // A manifest that is not tessella's marks no folder of ours.
  write_text(pkg / kManifestFileName, "{\"format\": \"something else\"}");
  r = run_tessella("fabricate " + quoted(dir / "run") + " --quiet -o " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(kManifestFileName), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_regular_file(pkg / "surface.obj"));
}

// ---- the audit: every file rebuilt and compared ----

// Edits line `line` (0 = header) of a CSV file: `edit` gets the fields and the header.
void edit_csv(const fs::path& path, size_t line, const std::function<void(std::vector<std::string>&, const std::vector<std::string>&)>& edit) {
  std::istringstream in(testing::read_file(path));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::istringstream cells(text);
    for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
    return fields;
  };
  std::vector<std::string> fields = split(lines.at(line));
  edit(fields, split(lines[0]));
  std::string joined;
  for (size_t i = 0; i < fields.size(); ++i) joined += (i ? "," : "") + fields[i];
  lines[line] = joined;
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  write_text(path, out);
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

void add_to_field(const fs::path& path, size_t line, const std::string& name, double amount) {
  edit_csv(path, line, [&](std::vector<std::string>& f, const std::vector<std::string>& header) {
    const size_t c = column(header, name);
    f[c] = std::to_string(std::stod(f[c]) + amount);
  });
}

void edit_lines(const fs::path& path, const std::function<void(std::vector<std::string>&)>& edit) {
  std::istringstream in(testing::read_file(path));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  edit(lines);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  write_text(path, out);
}

void edit_json(const fs::path& path, const std::function<void(nlohmann::ordered_json&)>& edit) {
  nlohmann::ordered_json json = nlohmann::ordered_json::parse(testing::read_file(path));
  edit(json);
  write_text(path, json.dump(1));
}

struct Tampering {
  std::string name;
  std::function<void(const fs::path& pkg)> apply;
  std::string file_named;  ///< the audit's output must name it
};

std::vector<Tampering> tamperings() {
  return {
      {"delete_a_joints_row", [](const fs::path& p) { edit_lines(p / "joints.csv", [](auto& l) { l.erase(l.begin() + 5); }); },
       "joints.csv"},
      {"duplicate_a_joints_row",
       [](const fs::path& p) { edit_lines(p / "joints.csv", [](auto& l) { l.insert(l.begin() + 5, l[5]); }); }, "joints.csv"},
      {"raise_a_joint_s_deviation", [](const fs::path& p) { add_to_field(p / "joints.csv", 3, "dev_m", 0.0005); }, "joints.csv"},
      {"flip_a_joint_s_status",
       [](const fs::path& p) {
         edit_csv(p / "joints.csv", 3, [](auto& f, const auto& h) {
           const size_t c = column(h, "status");
           f[c] = f[c] == "pass" ? "fail" : "pass";
         });
       },
       "joints.csv"},
      {"move_a_node_1_m", [](const fs::path& p) { add_to_field(p / "nodes.csv", 4, "x_m", 1.0); }, "nodes.csv"},
      {"lengthen_a_member_half_a_metre", [](const fs::path& p) { add_to_field(p / "members.csv", 2, "length_m", 0.5); },
       "members.csv"},
      {"edit_audit_json", [](const fs::path& p) { edit_json(p / "audit.json", [](auto& j) { j["joint_dev"]["max"] = 0.0; }); },
       "audit.json"},
      {"edit_audit_json_tolerance",
       [](const fs::path& p) { edit_json(p / "audit.json", [](auto& j) { j["tolerance"]["absolute"] = 0.03; }); }, "audit.json"},
      {"move_surface_obj",
       [](const fs::path& p) {
         edit_lines(p / "surface.obj", [](auto& lines) {
           for (std::string& l : lines) {
             if (l.rfind("v ", 0) != 0) continue;
             std::istringstream in(l.substr(2));
             double x, y, z;
             in >> x >> y >> z;
             std::ostringstream out;
             out.precision(17);
             out << "v " << x + 0.5 << ' ' << y << ' ' << z;
             l = out.str();
           }
         });
       },
       "surface.obj"},
      {"delete_joints_csv", [](const fs::path& p) { fs::remove(p / "joints.csv"); }, "joints.csv: missing"},
      {"delete_audit_json", [](const fs::path& p) { fs::remove(p / "audit.json"); }, "audit.json: missing"},
      {"huge_number_in_audit_json",
       [](const fs::path& p) {
         std::string json = testing::read_file(p / "audit.json");
         json.insert(json.find(':') + 1, " 1." + std::string(1'000'000, '5') + "e");
         write_text(p / "audit.json", json);
       },
       "audit.json: not valid JSON"},
      {"utf16_audit_json",
       [](const fs::path& p) {
         std::string wide;
         for (const char c : testing::read_file(p / "audit.json")) wide += std::string{c, '\0'};
         write_text(p / "audit.json", "\xff\xfe" + wide);
       },
       "audit.json: not valid JSON"},
      {"drop_a_joints_column",
       [](const fs::path& p) {
         edit_lines(p / "joints.csv", [](auto& lines) {
           for (std::string& l : lines) l = l.substr(0, l.rfind(','));
         });
       },
       "joints.csv: the header differs"},
      {"delete_assembly_glb", [](const fs::path& p) { fs::remove(p / "assembly.glb"); }, "assembly.glb"},
      {"edit_a_drawing", [](const fs::path& p) { edit_lines(p / "drawings" / "T01.svg", [](auto& l) { l.push_back("<!-- -->"); }); },
       "drawings/T01.svg"},
      {"edit_the_schedule", [](const fs::path& p) { std::ofstream(p / "schedule.xlsx", std::ios::app) << "x"; },
       "schedule.xlsx"},
      {"edit_a_manifest_checksum",
       [](const fs::path& p) {
         edit_json(p / kManifestFileName, [](auto& j) {
           for (auto& entry : j["files"])
             if (entry["path"] == "report.html") entry["sha256"] = std::string(64, 'a');
         });
       },
       "report.html"},
      {"drop_a_file_from_the_manifest",
       [](const fs::path& p) { edit_json(p / kManifestFileName, [](auto& j) { j["files"].erase(0); }); },
       kManifestFileName},
  };
}

// ctest runs each test in a process of its own, side by side: each makes its own package.
class AuditTampering : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    original_ = fabricated(testing::fresh_temp_dir("audit_tampering_original_" + name));
  }
  fs::path original_;
};

TEST_F(AuditTampering, the_untampered_package_passes_and_every_tampering_fails_naming_the_file) {
  const auto clean = run_tessella("audit " + quoted(original_));
  ASSERT_EQ(clean.exit_code, 0) << clean.out << clean.err;
  EXPECT_NE(clean.out.find("all agree"), std::string::npos) << clean.out;
  const fs::path dir = testing::fresh_temp_dir("audit_tampering");
  for (const Tampering& t : tamperings()) {
    SCOPED_TRACE(t.name);
    const fs::path pkg = dir / t.name;
    fs::copy(original_, pkg, fs::copy_options::recursive);
    t.apply(pkg);
    ASSERT_NE(snapshot(pkg), snapshot(original_));
    const auto r = run_tessella("audit " + quoted(pkg));
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(t.file_named), std::string::npos) << r.out;
    const auto json = run_tessella("audit " + quoted(pkg) + " --json");
    EXPECT_EQ(json.exit_code, 1);
    EXPECT_EQ(nlohmann::json::parse(json.out)["matches_stored"], false);
  }
}

TEST_F(AuditTampering, a_difference_names_the_row_and_the_field) {
  const fs::path pkg = testing::fresh_temp_dir("audit_row_field") / "pkg";
  fs::copy(original_, pkg, fs::copy_options::recursive);
  add_to_field(pkg / "joints.csv", 3, "dev_m", 0.0005);
  const auto r = run_tessella("audit " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("joints.csv line 4 (J00003) dev_m: stored"), std::string::npos) << r.out;
  fs::copy_file(original_ / "joints.csv", pkg / "joints.csv", fs::copy_options::overwrite_existing);
  edit_lines(pkg / "joints.csv", [](auto& l) { l.insert(l.begin() + 5, l[5]); });
  const auto twice = run_tessella("audit " + quoted(pkg));
  EXPECT_NE(twice.out.find("joints.csv line 7 (J00005): the row appears twice"), std::string::npos) << twice.out;
}

TEST_F(AuditTampering, a_package_from_before_fabrication_json_fails_saying_it_cannot_be_verified) {
  const fs::path pkg = testing::fresh_temp_dir("audit_pre_record") / "pkg";
  fs::copy(original_, pkg, fs::copy_options::recursive);
  fs::remove(pkg / "fabrication.json");
  fs::remove(pkg / kManifestFileName);
  const auto r = run_tessella("audit " + quoted(pkg));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("fabrication.json: missing"), std::string::npos) << r.out;
}

// ---- signals: the unfinished output goes, the previous package stays ----


std::vector<std::string> hidden_entries(const fs::path& dir) {
  std::vector<std::string> hidden;
  for (const std::string& name : testing::names_in(dir))
    if (name.front() == '.') hidden.push_back(name);
  return hidden;
}

TEST(SignalCleanup, sigterm_and_sigint_remove_the_staging_folders_and_keep_the_previous_package) {
  const fs::path dir = testing::fresh_temp_dir("signal_cleanup");
  const std::vector<std::string> run = {"run", "--example", "saddle", "--tolerance", "1mm", "--quiet", "-o", "pkg"};
  // The previous package.
  {
    const pid_t pid = testing::spawn_tessella(run, dir);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
  }
  const auto previous = snapshot(dir / "pkg");
  ASSERT_TRUE(previous.count(kManifestFileName));
  // Each signal while the run folder is staged (rationalize) and while the package is staged.
  int ended_by_the_signal = 0;
  for (const int signal_number : {SIGTERM, SIGINT}) {
    for (const std::string stage : {"-run", ""}) {
      SCOPED_TRACE(std::string(signal_number == SIGTERM ? "SIGTERM" : "SIGINT") + " at .pkg.tmp-PID" + stage);
      const pid_t pid = testing::spawn_tessella(run, dir);

      const auto start = std::chrono::steady_clock::now();
      bool seen = false;
      int status = 0;
      while (std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        if (testing::robust::has_staging_entry(dir, "pkg", pid, stage)) {
          seen = true;
          break;
        }
        if (::waitpid(pid, &status, WNOHANG) == pid) break;
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
      if (!seen) {  // finished before the staging folder was seen: nothing to test this round
        ADD_FAILURE() << "the run ended before its staging folder appeared";
        continue;
      }
      ::kill(pid, signal_number);
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
      if (WIFSIGNALED(status)) {
        ++ended_by_the_signal;
        EXPECT_EQ(WTERMSIG(status), signal_number);  // the shell shows 128 + it: 143, 130
        EXPECT_EQ(hidden_entries(dir), std::vector<std::string>{});
        EXPECT_EQ(snapshot(dir / "pkg"), previous);
      } else {
        EXPECT_TRUE(WIFEXITED(status));  // the signal came after the swap: the run finished
      }
    }
  }
  EXPECT_GE(ended_by_the_signal, 3);  // the package stage is short; the run stage is always hit
  EXPECT_EQ(testing::names_in(dir), std::vector<std::string>{"pkg"});
}

// ---- an output path that cannot be written ----

TEST(UnwritableOutput, every_command_exits_2_naming_the_user_s_path_not_a_hidden_one) {
  const fs::path dir = testing::fresh_temp_dir("unwritable_output");
  const fs::path run = hand_built_run(dir);
  const fs::path example = dir / "saddle.obj";
  ASSERT_EQ(run_tessella("example saddle -o " + quoted(example)).exit_code, 0);
  for (const std::string& command :
       {std::string("run -o /proc/pkg"), "run " + quoted(example) + " -o /proc/pkg", "rationalize " + quoted(example) + " -o /proc/pkg",
        "fabricate " + quoted(run) + " -o /proc/pkg", "fair " + quoted(example) + " -o /proc/pkg.obj",
        std::string("example saddle -o /proc/pkg.obj")}) {
    const auto r = run_tessella(command + (command.rfind("example", 0) == 0 ? "" : " --quiet"));
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_EQ(r.err.rfind("tessella: error: /proc/pkg", 0), 0u) << command << ": " << r.err;
    EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << command << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace tessella
