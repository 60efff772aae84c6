#include "package/run_folder.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "tests/support/export_shapes.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

// Three types out of docs/design.md §8.1 order (first-appearance order is 1.0, 0.5, 0.8 by height), panels moved
// rigidly off their faces, a few turned over: every field of the Panelization carries information.
RunFolder sample_run() {
  RunFolder run;
  run.panelization = testing::flat_staircase({3, 5, 5, 2}, {1.0, 0.5, 0.8, 0.5});
  testing::jiggle_panels(run.panelization, 0.003, 0.01, 5);
  for (size_t f = 0; f < run.panelization.is_back.size(); f += 3) run.panelization.is_back[f] = 1;
  RunRecord& info = run.info;
  info.options_json = R"({"tolerance":"3mm","max_types":8,"mode":"incremental"})";
  info.input_path = "/tmp/input mesh.obj";
  info.input_sha256 = std::string(64, 'a');
  info.input_faces = static_cast<int>(run.panelization.surface.F.rows());
  info.input_diagonal = 5.830951894845301;
  info.units = LengthUnit::mm;
  info.tolerance = {.value = 0.003, .is_relative = false};
  info.history = {{1, 1, 0.1, 0.05, 12.5, 0.25}, {2, 3, 1.0 / 3.0, 0.01, 0.1 + 0.2, 1e-7}};
  info.met_tolerance = true;
  info.iterations = 2;
  info.seconds_total = 0.75;
  info.result_iteration = 1;  // the panels of the first entry: the second was a merge attempt
  info.max_types = 8;
  info.max_iterations = 10000;
  info.start_classes = 5;
  info.max_joint_dev = 0.1;
  info.mean_joint_dev = 0.05;
  info.surface_dev_max = 0.0021;
  info.surface_dev_mean = 1.0 / 7.0;
  return run;
}

fs::path written_run(const std::string& name) {
  const fs::path dir = testing::fresh_temp_dir(name);
  {
    const RunFolder run = sample_run();
    write_run_folder(dir.string(), run, panel_table(run.panelization));
  }
  return dir;
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const std::string& line : lines) out << line << '\n';
}

void edit_lines(const fs::path& path, const std::function<void(std::vector<std::string>&)>& edit) {
  std::vector<std::string> lines = lines_of(path);
  edit(lines);
  write_lines(path, lines);
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

std::string joined(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + fields[i];
  return line;
}

// Expects read_run_folder to throw InvalidInput whose message starts with the file's path and
// mentions `problem`.
void expect_rejected(const fs::path& dir, const std::string& file, const std::string& problem) {
  try {
    read_run_folder(dir.string());
    ADD_FAILURE() << "accepted a run folder with a bad " << file;
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind((dir / file).string() + ":", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
}

TEST(RunFolder, folders_written_before_the_unit_policy_still_read) {
  const fs::path dir = written_run("run_folder_bare_headers");
  const RunFolder with_units = read_run_folder(dir.string());
  for (const char* name : {"panels.csv", "types.csv"}) {  // headers as tessella wrote them before
    std::vector<std::string> lines = lines_of(dir / name);
    lines[0] = std::regex_replace(lines[0], std::regex("_(mm2|mm|deg)(,|$)"), "$2");
    write_lines(dir / name, lines);
  }
  EXPECT_EQ(lines_of(dir / "types.csv")[0], "type_id,count,front_count,back_count,x1,x2,y2,l0,l1,l2,a0,a1,a2,area");
  const RunFolder bare = read_run_folder(dir.string());
  EXPECT_EQ(bare.panelization.panel_corners, with_units.panelization.panel_corners);
  EXPECT_EQ(bare.panelization.type_of_face, with_units.panelization.type_of_face);
}

TEST(RunFolder, write_then_read_gives_the_same_panelization_and_info) {
  const RunFolder original = sample_run();
  const fs::path dir = written_run("run_folder_round_trip");
  const RunFolder read = read_run_folder(dir.string());
  const Panelization& a = original.panelization;
  const Panelization& b = read.panelization;
  EXPECT_EQ(a.surface.V, b.surface.V);  // exact: %.17g and OBJ at full precision round-trip
  EXPECT_EQ(a.surface.F, b.surface.F);
  ASSERT_EQ(a.types.size(), b.types.size());
  for (size_t t = 0; t < a.types.size(); ++t) {
    EXPECT_EQ(a.types[t].x1, b.types[t].x1);
    EXPECT_EQ(a.types[t].x2, b.types[t].x2);
    EXPECT_EQ(a.types[t].y2, b.types[t].y2);
  }
  EXPECT_EQ(a.type_of_face, b.type_of_face);
  EXPECT_EQ(a.panel_corners, b.panel_corners);
  EXPECT_EQ(a.is_back, b.is_back);

  const RunRecord& x = original.info;
  const RunRecord& y = read.info;
  EXPECT_EQ(y.options_json, R"({"tolerance":"3mm","max_types":8,"mode":"incremental"})");
  EXPECT_EQ(x.input_path, y.input_path);
  EXPECT_EQ(x.input_sha256, y.input_sha256);
  EXPECT_EQ(x.input_faces, y.input_faces);
  EXPECT_EQ(x.input_diagonal, y.input_diagonal);
  EXPECT_EQ(x.units, y.units);
  EXPECT_EQ(x.tolerance.value, y.tolerance.value);
  EXPECT_EQ(x.tolerance.is_relative, y.tolerance.is_relative);
  ASSERT_EQ(x.history.size(), y.history.size());
  for (size_t i = 0; i < x.history.size(); ++i) {
    EXPECT_EQ(x.history[i].iteration, y.history[i].iteration);
    EXPECT_EQ(x.history[i].types, y.history[i].types);
    EXPECT_EQ(x.history[i].max_joint_dev, y.history[i].max_joint_dev);
    EXPECT_EQ(x.history[i].mean_joint_dev, y.history[i].mean_joint_dev);
    EXPECT_EQ(x.history[i].energy, y.history[i].energy);
    EXPECT_EQ(x.history[i].seconds, y.history[i].seconds);
  }
  EXPECT_EQ(x.met_tolerance, y.met_tolerance);
  EXPECT_EQ(x.iterations, y.iterations);
  EXPECT_EQ(x.seconds_total, y.seconds_total);
  EXPECT_EQ(x.result_iteration, y.result_iteration);
  EXPECT_EQ(x.max_types, y.max_types);
  EXPECT_EQ(x.max_iterations, y.max_iterations);
  EXPECT_EQ(x.start_classes, y.start_classes);
  EXPECT_EQ(x.max_joint_dev, y.max_joint_dev);
  EXPECT_EQ(x.mean_joint_dev, y.mean_joint_dev);
  EXPECT_EQ(x.surface_dev_max, y.surface_dev_max);
  EXPECT_EQ(x.surface_dev_mean, y.surface_dev_mean);
}

TEST(RunFolder, writing_is_deterministic_and_names_types_in_section_5_order) {
  const fs::path first = written_run("run_folder_deterministic_1");
  const fs::path second = written_run("run_folder_deterministic_2");
  for (const char* name : {"surface.obj", "panels.csv", "types.csv", "rationalization.json"})
    EXPECT_EQ(lines_of(first / name), lines_of(second / name)) << name;
  // Rows keep the Panelization's type order; names follow count: h = 1.0 has 6 panels (T03),
  // h = 0.5 has 14 (T01), h = 0.8 has 10 (T02).
  const std::vector<std::string> types = lines_of(first / "types.csv");
  ASSERT_EQ(types.size(), 4u);
  // The unit policy: lengths in the model unit (this run's is mm), areas in its square, angles in degrees.
  EXPECT_EQ(types[0],
            "type_id,count,front_count,back_count,x1_mm,x2_mm,y2_mm,l0_mm,l1_mm,l2_mm,a0_deg,a1_deg,a2_deg,area_mm2");
  EXPECT_EQ(fields_of(types[1])[0], "T03");
  EXPECT_EQ(fields_of(types[1])[1], "6");
  EXPECT_EQ(fields_of(types[2])[0], "T01");
  EXPECT_EQ(fields_of(types[3])[0], "T02");
  const std::vector<std::string> panels = lines_of(first / "panels.csv");
  EXPECT_EQ(panels[0].rfind("panel_id,type_id,mesh_triangle,x0_mm,y0_mm,z0_mm,x1_mm,y1_mm,z1_mm,x2_mm,y2_mm,z2_mm,face_mark,", 0), 0u);
  EXPECT_EQ(panels.size(), 30u + 1u);
}

TEST(RunFolder, rejects_a_missing_file) {
  for (const char* name : {"surface.obj", "panels.csv", "types.csv", "rationalization.json"}) {
    const fs::path dir = written_run(std::string("run_folder_missing_") + name);
    fs::remove(dir / name);
    expect_rejected(dir, name, "missing");
  }
  EXPECT_THROW(read_run_folder((testing::build_dir() / "test-tmp" / "no-such-run").string()), InvalidInput);
}

TEST(RunFolder, rejects_a_missing_or_renamed_column) {
  const fs::path dir = written_run("run_folder_missing_column");
  edit_lines(dir / "panels.csv", [](std::vector<std::string>& lines) {
    for (std::string& line : lines) {
      std::vector<std::string> fields = fields_of(line);
      fields.erase(fields.begin() + 11);  // z2
      line = joined(fields);
    }
  });
  expect_rejected(dir, "panels.csv", "expected 'z2'");

  const fs::path types_dir = written_run("run_folder_missing_type_column");
  edit_lines(types_dir / "types.csv", [](std::vector<std::string>& lines) {
    for (std::string& line : lines) {
      std::vector<std::string> fields = fields_of(line);
      fields.resize(13);  // drop area
      line = joined(fields);
    }
  });
  expect_rejected(types_dir, "types.csv", "missing column area");
}

TEST(RunFolder, rejects_a_face_count_that_does_not_match_the_surface) {
  const fs::path dir = written_run("run_folder_face_count");
  edit_lines(dir / "panels.csv", [](std::vector<std::string>& lines) { lines.pop_back(); });
  expect_rejected(dir, "panels.csv", "29 panels, but surface.obj has 30 faces");

  const fs::path json_dir = written_run("run_folder_json_face_count");
  edit_lines(json_dir / "rationalization.json", [](std::vector<std::string>& lines) {
    for (std::string& line : lines)
      if (line.find("\"faces\": 30") != std::string::npos) line.replace(line.find("30"), 2, "31");
  });
  expect_rejected(json_dir, "rationalization.json", "input has 31 faces but surface.obj has 30");
}

TEST(RunFolder, rejects_a_panel_that_is_not_congruent_to_its_type) {
  const fs::path dir = written_run("run_folder_not_congruent");
  edit_lines(dir / "panels.csv", [](std::vector<std::string>& lines) {
    std::vector<std::string> fields = fields_of(lines[5]);
    fields[3] = std::to_string(std::stod(fields[3]) + 1e-4);  // 0.1 mm on a ~1 m panel: > 1e-6 relative
    lines[5] = joined(fields);
  });
  expect_rejected(dir, "panels.csv", "is not congruent to its type");

  // A relabelled type is just as wrong: the h = 1.0 panels are not congruent to T01 (h = 0.5).
  const fs::path relabel = written_run("run_folder_wrong_type");
  edit_lines(relabel / "panels.csv", [](std::vector<std::string>& lines) {
    for (size_t i = 1; i < lines.size(); ++i) {
      std::vector<std::string> fields = fields_of(lines[i]);
      if (fields[1] == "T03") {
        fields[1] = "T01";
        lines[i] = joined(fields);
        return;
      }
    }
  });
  expect_rejected(relabel, "panels.csv", "is not congruent to its type 'T01'");
}

TEST(RunFolder, rejects_unknown_types_bad_numbers_and_mismatched_counts) {
  const fs::path unknown = written_run("run_folder_unknown_type");
  edit_lines(unknown / "panels.csv", [](std::vector<std::string>& lines) {
    std::vector<std::string> fields = fields_of(lines[1]);
    fields[1] = "T09";
    lines[1] = joined(fields);
  });
  expect_rejected(unknown, "panels.csv", "unknown type_id 'T09'");

  const fs::path bad_number = written_run("run_folder_bad_number");
  edit_lines(bad_number / "panels.csv", [](std::vector<std::string>& lines) {
    std::vector<std::string> fields = fields_of(lines[2]);
    fields[7] = "1.0abc";
    lines[2] = joined(fields);
  });
  expect_rejected(bad_number, "panels.csv", "line 3: column y1_mm is not a finite number");

  const fs::path face_range = written_run("run_folder_face_range");
  edit_lines(face_range / "panels.csv", [](std::vector<std::string>& lines) {
    std::vector<std::string> fields = fields_of(lines[2]);
    fields[2] = "0";  // face 0 twice, face 1 never
    lines[2] = joined(fields);
  });
  expect_rejected(face_range, "panels.csv", "mesh_triangle 0 appears twice");

  const fs::path counts = written_run("run_folder_type_counts");
  edit_lines(counts / "types.csv", [](std::vector<std::string>& lines) {
    std::vector<std::string> fields = fields_of(lines[1]);
    fields[1] = "7";
    lines[1] = joined(fields);
  });
  expect_rejected(counts, "types.csv", "declares 7 panels");

  const fs::path json = written_run("run_folder_bad_json");
  write_lines(json / "rationalization.json", {"{\"options\": {}, \"input\": "});
  expect_rejected(json, "rationalization.json", "not valid JSON");

  const fs::path key = written_run("run_folder_missing_key");
  edit_lines(key / "rationalization.json", [](std::vector<std::string>& lines) {
    for (std::string& line : lines)
      if (line.find("\"sha256\"") != std::string::npos) line.replace(line.find("sha256"), 6, "sha");
  });
  expect_rejected(key, "rationalization.json", "missing 'input.sha256'");

  const fs::path kept = written_run("run_folder_result_iteration");
  edit_lines(kept / "rationalization.json", [](std::vector<std::string>& lines) {
    for (std::string& line : lines)
      if (line.find("\"result_iteration\"") != std::string::npos) line = "    \"result_iteration\": 3,";
  });
  expect_rejected(kept, "rationalization.json", "status.result_iteration 3 is not an entry of the history");

  const fs::path cap = written_run("run_folder_zero_cap");
  edit_lines(cap / "rationalization.json", [](std::vector<std::string>& lines) {
    for (std::string& line : lines)
      if (line.find("\"max_types\": 8") != std::string::npos) line = "    \"max_types\": 0,";
  });
  expect_rejected(cap, "rationalization.json", "status.max_types must be at least 1");
}

// Folders written before status held result_iteration and the joint deviations still read.
TEST(RunFolder, a_status_without_the_result_fields_reads_as_unknown) {
  const fs::path dir = written_run("run_folder_old_status");
  nlohmann::json json = nlohmann::json::parse(testing::read_file(dir / "rationalization.json"));
  for (const char* key : {"result_iteration", "max_joint_dev", "mean_joint_dev", "max_types", "max_iterations"})
    json["status"].erase(key);
  std::ofstream(dir / "rationalization.json", std::ios::binary) << json.dump(2) << "\n";
  const std::string text = testing::read_file(dir / "rationalization.json");
  ASSERT_EQ(text.find("result_iteration"), std::string::npos) << text;
  const RunRecord info = read_run_folder(dir.string()).info;
  EXPECT_EQ(info.result_iteration, 0);
  EXPECT_EQ(info.max_types, 0);
  EXPECT_EQ(info.max_iterations, 0);
  EXPECT_EQ(info.max_joint_dev, 0.0);
  EXPECT_EQ(info.iterations, 2);
}

void expect_same_outcome(const LayoutOutcome& a, const LayoutOutcome& b) {
  EXPECT_EQ(a.quality.faces, b.quality.faces);
  EXPECT_EQ(a.quality.vertices, b.quality.vertices);
  EXPECT_EQ(a.quality.strip_faces, b.quality.strip_faces);
  EXPECT_EQ(a.quality.min_angle_inside_deg, b.quality.min_angle_inside_deg);
  EXPECT_EQ(a.quality.min_angle_strip_deg, b.quality.min_angle_strip_deg);
  EXPECT_EQ(a.quality.max_angle_deg, b.quality.max_angle_deg);
  EXPECT_EQ(a.quality.edge_min, b.quality.edge_min);
  EXPECT_EQ(a.quality.edge_mean, b.quality.edge_mean);
  EXPECT_EQ(a.quality.edge_max, b.quality.edge_max);
  EXPECT_EQ(a.quality.area_min, b.quality.area_min);
  EXPECT_EQ(a.quality.area_max, b.quality.area_max);
  EXPECT_EQ(a.quality.surface_dev_max, b.quality.surface_dev_max);
  EXPECT_EQ(a.quality.boundary_dev_max, b.quality.boundary_dev_max);
  EXPECT_EQ(a.types, b.types);
  EXPECT_EQ(a.repeat.types_repeated, b.repeat.types_repeated);
  EXPECT_EQ(a.repeat.unique_panels, b.repeat.unique_panels);
  EXPECT_EQ(a.repeat.repeat_share, b.repeat.repeat_share);
  EXPECT_EQ(a.met_tolerance, b.met_tolerance);
  EXPECT_EQ(a.max_joint_dev, b.max_joint_dev);
  EXPECT_EQ(a.surface_dev_max, b.surface_dev_max);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.seconds, b.seconds);
}

// A remeshed run (docs/design.md §3.8, docs/architecture.md §4.5): "layout" is rationalization.json's first key, in the
// contract's key order, and reads back into the same typed record, field for field.
TEST(RunFolder, a_remeshed_run_s_layout_record_is_said_first_and_reads_back_field_for_field) {
  const fs::path dir = testing::fresh_temp_dir("run_folder_layout");
  RunFolder run = sample_run();
  const int faces = static_cast<int>(run.panelization.surface.F.rows());
  run.info.input_faces = faces + 6;  // the architect's layout has other faces than the panels
  run.info.layout = testing::remeshed_layout_record(faces);
  write_run_folder(dir.string(), run, panel_table(run.panelization));
  const nlohmann::ordered_json json = nlohmann::ordered_json::parse(testing::read_file(dir / "rationalization.json"));
  EXPECT_EQ(json.begin().key(), "layout");
  std::vector<std::string> keys;
  for (const auto& [key, value] : json["layout"].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"note", "kind", "edge_length", "flattening", "symmetry_order", "mirror_symmetric",
                                            "direction_deg", "offset", "estimated_classes", "flattening_area_ratio",
                                            "remesh_seconds", "remeshed", "architect"}));
  EXPECT_EQ(json["layout"]["kind"], "remeshed");
  EXPECT_EQ(json["layout"]["remeshed"]["layout_surface_dev_max"], run.info.layout->remeshed.quality.surface_dev_max);

  const RunRecord info = read_run_folder(dir.string()).info;
  ASSERT_TRUE(info.layout.has_value());
  const LayoutRecord& a = *info.layout;
  const LayoutRecord& b = *run.info.layout;
  EXPECT_EQ(a.note, b.note);
  EXPECT_EQ(a.edge_length, b.edge_length);
  EXPECT_EQ(a.flattening, b.flattening);
  EXPECT_EQ(a.symmetry_order, b.symmetry_order);
  EXPECT_EQ(a.mirror_symmetric, b.mirror_symmetric);
  EXPECT_EQ(a.direction_deg, b.direction_deg);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.estimated_classes, b.estimated_classes);
  EXPECT_EQ(a.flattening_area_ratio, b.flattening_area_ratio);
  EXPECT_EQ(a.remesh_seconds, b.remesh_seconds);
  expect_same_outcome(a.remeshed, b.remeshed);
  EXPECT_EQ(a.bays, 0);
  // A layout laid out by bays says how many, after the symmetry fields; it reads back.
  run.info.layout->symmetry_order = 1;
  run.info.layout->mirror_symmetric = false;
  run.info.layout->bays = 6;
  const fs::path bays_dir = testing::fresh_temp_dir("run_folder_layout_bays");
  write_run_folder(bays_dir.string(), run, panel_table(run.panelization));
  const nlohmann::ordered_json by_bays = nlohmann::ordered_json::parse(testing::read_file(bays_dir / "rationalization.json"));
  std::vector<std::string> bay_keys;
  for (const auto& [key, value] : by_bays["layout"].items()) bay_keys.push_back(key);
  ASSERT_GE(bay_keys.size(), 7u);
  EXPECT_EQ(bay_keys[6], "bays");
  EXPECT_EQ(by_bays["layout"]["bays"], 6);
  EXPECT_EQ(read_run_folder(bays_dir.string()).info.layout->bays, 6);
  ASSERT_TRUE(a.architect.has_value());
  expect_same_outcome(*a.architect, *b.architect);
  EXPECT_EQ(info.input_faces, faces + 6);

  // Without the comparison the architect's outcome is null, and reads back as none.
  run.info.layout = testing::remeshed_layout_record(faces, false);
  const fs::path alone = testing::fresh_temp_dir("run_folder_layout_alone");
  write_run_folder(alone.string(), run, panel_table(run.panelization));
  EXPECT_TRUE(nlohmann::json::parse(testing::read_file(alone / "rationalization.json"))["layout"]["architect"].is_null());
  EXPECT_FALSE(read_run_folder(alone.string()).info.layout->architect.has_value());
}

TEST(RunFolder, an_ordinary_run_has_no_layout_and_reads_as_the_architect_s) {
  const fs::path dir = written_run("run_folder_no_layout");
  EXPECT_FALSE(nlohmann::json::parse(testing::read_file(dir / "rationalization.json")).contains("layout"));
  EXPECT_FALSE(read_run_folder(dir.string()).info.layout.has_value());
}

TEST(RunFolder, rejects_a_layout_record_of_another_kind_a_missing_figure_or_another_face_count) {
  const fs::path dir = testing::fresh_temp_dir("run_folder_bad_layout");
  RunFolder run = sample_run();
  const int faces = static_cast<int>(run.panelization.surface.F.rows());
  run.info.layout = testing::remeshed_layout_record(faces);
  write_run_folder(dir.string(), run, panel_table(run.panelization));
  const nlohmann::ordered_json good = nlohmann::ordered_json::parse(testing::read_file(dir / "rationalization.json"));
  const auto expect_edit_rejected = [&](const std::function<void(nlohmann::ordered_json&)>& edit, const std::string& problem) {
    nlohmann::ordered_json json = good;
    edit(json);
    std::ofstream(dir / "rationalization.json", std::ios::binary) << json.dump(2) << "\n";
    expect_rejected(dir, "rationalization.json", problem);
  };
  expect_edit_rejected([](auto& j) { j["layout"]["kind"] = "hexagonal"; }, "'layout.kind' is 'hexagonal', expected 'remeshed'");
  expect_edit_rejected([](auto& j) { j["layout"]["remeshed"].erase("edge_max"); }, "missing 'layout.remeshed.edge_max'");
  expect_edit_rejected([](auto& j) { j["layout"]["architect"]["types"] = "many"; }, "'layout.architect.types' is not an integer");
  expect_edit_rejected([](auto& j) { j["layout"]["flattening_area_ratio"] = nlohmann::ordered_json::array({1.0}); }, "'layout.flattening_area_ratio' is not a pair");
  expect_edit_rejected([faces](auto& j) { j["layout"]["remeshed"]["faces"] = faces + 1; },
                       "layout.remeshed has " + std::to_string(faces + 1) + " faces but surface.obj has " + std::to_string(faces));
  expect_edit_rejected([](auto& j) { j["layout"] = "remeshed"; }, "'layout' is not an object");
}

TEST(RunFolder, recovers_the_hand_from_geometry_without_a_hand_column) {
  // A scalene type: a mirrored corner order identifies a back panel unambiguously.
  // One right triangle of the staircase's type (legs 1.3 along x, 0.7 along y) with its corner
  // order reversed, so its edges match the type only under a reflection.
  const Panelization staircase = testing::flat_staircase({2}, {0.7}, 1.3);
  RunFolder run;
  Panelization& p = run.panelization;
  p.surface.V = staircase.surface.V;
  p.surface.F = staircase.surface.F.row(0);
  std::swap(p.surface.F(0, 1), p.surface.F(0, 2));
  p.types = staircase.types;
  p.type_of_face = {0};
  p.panel_corners.resize(1, 9);
  for (int k = 0; k < 3; ++k) p.panel_corners.block<1, 3>(0, 3 * k) = p.surface.V.row(p.surface.F(0, k));
  p.is_back = {1};
  run.info.input_faces = 1;
  const fs::path dir = testing::fresh_temp_dir("run_folder_no_hand");
  write_run_folder(dir.string(), run, panel_table(run.panelization));
  edit_lines(dir / "panels.csv", [](std::vector<std::string>& lines) {
    for (std::string& line : lines) {
      std::vector<std::string> fields = fields_of(line);
      fields.resize(12);
      line = joined(fields);
    }
  });
  EXPECT_EQ(read_run_folder(dir.string()).panelization.is_back, std::vector<char>{1});
}

// A run folder written before face_mark (issue 28): column 3 `face`, the face mark as `hand`
// front/back. It reads as the same panelization, the turned-over panels where `hand` says back.
TEST(RunFolder, reads_a_folder_written_with_face_and_hand_columns) {
  RunFolder run;
  run.panelization = testing::vault_package().panelization;  // half its panels turned over
  run.info.input_faces = static_cast<int>(run.panelization.surface.F.rows());
  const fs::path dir = testing::fresh_temp_dir("run_folder_face_and_hand");
  write_run_folder(dir.string(), run, panel_table(run.panelization));
  const RunFolder current = read_run_folder(dir.string());
  int backs = 0;
  edit_lines(dir / "panels.csv", [&](std::vector<std::string>& lines) {
    for (size_t l = 0; l < lines.size(); ++l) {
      std::vector<std::string> fields = fields_of(lines[l]);
      if (l == 0) {
        ASSERT_EQ(fields[2], "mesh_triangle");
        ASSERT_EQ(fields[12], "face_mark");
        fields[2] = "face";
        fields[12] = "hand";
      } else {
        ASSERT_TRUE(fields[12] == "F" || fields[12] == "B") << fields[12];
        backs += fields[12] == "B";
        fields[12] = fields[12] == "B" ? "back" : "front";
      }
      lines[l] = joined(fields);
    }
  });
  ASSERT_GT(backs, 0);  // the old file has turned-over panels to read
  const RunFolder old = read_run_folder(dir.string());
  EXPECT_EQ(old.panelization.is_back, current.panelization.is_back);
  EXPECT_EQ(old.panelization.type_of_face, current.panelization.type_of_face);
  EXPECT_EQ(old.panelization.panel_corners, current.panelization.panel_corners);
}

}  // namespace
}  // namespace tessella
