#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <algorithm>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "fabricate/build_package.h"
#include "package/read_package.h"
#include "package/run_folder.h"
#include "package/write_package_tables.h"
#include "tests/support/export_shapes.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

Package sample_package() {
  Panelization p = testing::flat_staircase({3, 5, 5, 2}, {1.0, 0.5, 0.8, 0.5});
  testing::jiggle_panels(p, 0.002, 0.004, 3);
  for (size_t f = 1; f < p.is_back.size(); f += 4) p.is_back[f] = 1;
  Package package = build_package(p, {.tolerance = {.value = 0.004, .is_relative = false},
                                      .diagonal = 5.0,
                                      .surface_dev_max = 0.001,
                                      .surface_dev_mean = 0.0004});
  package.job.input_path = "in.obj";
  return package;
}

fs::path written_package(const std::string& name, const Package& package) {
  const fs::path dir = testing::fresh_temp_dir(name);
  RunRecord info;
  info.input_path = "in.obj";
  info.input_sha256 = std::string(64, '0');
  info.input_faces = static_cast<int>(package.panelization.surface.F.rows());
  info.input_diagonal = 5.0;
  info.surface_dev_max = 0.001;
  info.surface_dev_mean = 0.0004;
  info.layout = package.run.layout;
  write_run_folder(dir.string(), {.panelization = package.panelization, .info = info}, panel_table(package.panelization));
  write_package_tables(dir.string(), package);
  return dir;
}

TEST(PackageTables, read_package_gives_back_what_was_written) {
  const Package original = sample_package();
  const fs::path dir = written_package("package_round_trip", original);
  const Package read = read_package(dir.string());

  ASSERT_EQ(read.types.size(), original.types.size());
  for (size_t t = 0; t < read.types.size(); ++t) {
    const PanelType& a = original.types[t];
    const PanelType& b = read.types[t];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.shape.x1, b.shape.x1);
    EXPECT_EQ(a.shape.y2, b.shape.y2);
    EXPECT_EQ(a.count, b.count);
    EXPECT_EQ(a.front_count, b.front_count);
    EXPECT_EQ(a.back_count, b.back_count);
    EXPECT_EQ(a.area, b.area);
    EXPECT_EQ(a.edge_lengths, b.edge_lengths);
    EXPECT_EQ(a.angles_deg, b.angles_deg);
    EXPECT_EQ(a.template_deviation, b.template_deviation);
    EXPECT_EQ(a.panels, b.panels);
  }
  ASSERT_EQ(read.panels.size(), original.panels.size());
  for (size_t f = 0; f < read.panels.size(); ++f) {
    const Panel& a = original.panels[f];
    const Panel& b = read.panels[f];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.face, b.face);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.is_back, b.is_back);
    EXPECT_EQ(a.zone, b.zone);
    EXPECT_EQ(a.sequence, b.sequence);
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.drawing_corner, b.drawing_corner);
    EXPECT_EQ(a.corners, b.corners);
    EXPECT_EQ(a.centroid, b.centroid);
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.quaternion_wxyz, b.quaternion_wxyz);
    EXPECT_EQ(a.translation, b.translation);
    EXPECT_LT((a.rotation - b.rotation).norm(), 1e-14);  // rebuilt from the quaternion
    EXPECT_EQ(a.area, b.area);
    EXPECT_EQ(a.max_joint_dev, b.max_joint_dev);
    EXPECT_EQ(a.neighbours, b.neighbours);
  }
  ASSERT_EQ(read.joints.size(), original.joints.size());
  for (size_t j = 0; j < read.joints.size(); ++j) {
    const Joint& a = original.joints[j];
    const Joint& b = read.joints[j];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.panel_a, b.panel_a);
    EXPECT_EQ(a.panel_b, b.panel_b);
    EXPECT_EQ(a.node_u, b.node_u);
    EXPECT_EQ(a.node_v, b.node_v);
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.dev_u, b.dev_u);
    EXPECT_EQ(a.dev_v, b.dev_v);
    EXPECT_EQ(a.dev, b.dev);
    EXPECT_EQ(a.gap, b.gap);
    EXPECT_EQ(a.slip, b.slip);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.pass, b.pass);
  }
  ASSERT_EQ(read.nodes.size(), original.nodes.size());
  for (size_t v = 0; v < read.nodes.size(); ++v) {
    EXPECT_EQ(original.nodes[v].position, read.nodes[v].position);
    EXPECT_EQ(original.nodes[v].valence, read.nodes[v].valence);
    EXPECT_EQ(original.nodes[v].is_boundary, read.nodes[v].is_boundary);
    EXPECT_EQ(original.nodes[v].panels, read.nodes[v].panels);
    EXPECT_EQ(original.nodes[v].members, read.nodes[v].members);
  }
  ASSERT_EQ(read.members.size(), original.members.size());
  for (size_t m = 0; m < read.members.size(); ++m) {
    EXPECT_EQ(original.members[m].id, read.members[m].id);
    EXPECT_EQ(original.members[m].length, read.members[m].length);
    EXPECT_EQ(original.members[m].dihedral_deg, read.members[m].dihedral_deg);
    EXPECT_EQ(original.members[m].is_boundary, read.members[m].is_boundary);
    EXPECT_EQ(original.members[m].member_type, read.members[m].member_type);
  }
  const AuditSummary& a = original.audit;
  const AuditSummary& b = read.audit;
  EXPECT_EQ(a.tolerance_absolute, b.tolerance_absolute);
  EXPECT_EQ(a.tolerance_relative, b.tolerance_relative);
  EXPECT_EQ(a.dev_max, b.dev_max);
  EXPECT_EQ(a.dev_mean, b.dev_mean);
  EXPECT_EQ(a.dev_rms, b.dev_rms);
  EXPECT_EQ(a.dev_p95, b.dev_p95);
  EXPECT_EQ(a.max_opening, b.max_opening);
  EXPECT_EQ(a.max_overlap, b.max_overlap);
  EXPECT_EQ(a.max_slip, b.max_slip);
  EXPECT_EQ(a.max_step, b.max_step);
  EXPECT_EQ(a.corner_dev_max, b.corner_dev_max);
  EXPECT_EQ(a.corner_dev_rms, b.corner_dev_rms);
  EXPECT_EQ(a.surface_dev_max, b.surface_dev_max);
  EXPECT_EQ(a.violations, b.violations);
  EXPECT_EQ(a.repeat.types_repeated, b.repeat.types_repeated);
  EXPECT_EQ(a.repeat.unique_panels, b.repeat.unique_panels);
  EXPECT_EQ(a.repeat.repeat_share, b.repeat.repeat_share);
  EXPECT_EQ(a.pass, b.pass);
  ASSERT_EQ(a.worst.size(), b.worst.size());
  for (size_t i = 0; i < a.worst.size(); ++i) {
    EXPECT_EQ(a.worst[i].joint_id, b.worst[i].joint_id);
    EXPECT_EQ(a.worst[i].panel_a, b.worst[i].panel_a);
    EXPECT_EQ(a.worst[i].dev, b.worst[i].dev);
  }
}

TEST(PackageTables, audit_json_has_exactly_the_keys_of_the_design) {
  const fs::path dir = written_package("package_audit_keys", sample_package());
  std::ifstream in(dir / "audit.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  const auto keys = [](const nlohmann::json& object) {
    std::set<std::string> names;
    for (const auto& [key, value] : object.items()) names.insert(key);
    return names;
  };
  using Names = std::set<std::string>;
  EXPECT_EQ(keys(json), (Names{"tolerance", "counts", "joint_dev", "gap", "slip", "step", "corner_dev", "surface_dev",
                               "surface_tolerance", "joint_width", "violations", "checks", "pass", "worst"}));
  EXPECT_EQ(keys(json["surface_tolerance"]), (Names{"absolute", "pass"}));
  EXPECT_EQ(keys(json["joint_width"]),
            (Names{"nominal", "min", "max", "narrowest", "widest", "clashes", "out_of_range"}));
  EXPECT_EQ(keys(json["checks"]), (Names{"joint_tolerance", "surface_tolerance", "joint_clash", "joint_range"}));
  EXPECT_EQ(keys(json["tolerance"]), (Names{"absolute", "relative", "units"}));
  EXPECT_EQ(keys(json["counts"]),
            (Names{"panels", "types", "joints", "types_repeated", "unique_panels", "repeat_share"}));
  EXPECT_EQ(keys(json["joint_dev"]), (Names{"max", "mean", "rms", "p95"}));
  EXPECT_EQ(keys(json["gap"]), (Names{"max_opening", "max_overlap"}));
  EXPECT_EQ(keys(json["slip"]), (Names{"max"}));
  EXPECT_EQ(keys(json["step"]), (Names{"max"}));
  EXPECT_EQ(keys(json["corner_dev"]), (Names{"max", "mean", "rms"}));
  EXPECT_EQ(keys(json["surface_dev"]), (Names{"max", "mean"}));
  ASSERT_EQ(json["worst"].size(), 20u);
  EXPECT_EQ(keys(json["worst"][0]), (Names{"joint_id", "panel_a", "panel_b", "dev"}));
  EXPECT_EQ(json["tolerance"]["units"], "m");
  EXPECT_EQ(json["counts"]["panels"], 30);
}

// A remeshed run (issue 27): audit.json says so first, "layout" holding the note, and is otherwise
// the ordinary package's, key for key and in order; read_package reads it.
TEST(PackageTables, a_remeshed_package_s_audit_json_states_its_layout_first) {
  Package package = sample_package();
  const fs::path plain = written_package("package_audit_plain", package);
  package.run.layout = testing::remeshed_layout_record(static_cast<int>(package.panels.size()));
  const fs::path remeshed = written_package("package_audit_layout", package);
  const auto parsed = [](const fs::path& dir) {
    std::ifstream in(dir / "audit.json");
    return nlohmann::ordered_json::parse(in);
  };
  nlohmann::ordered_json json = parsed(remeshed);
  EXPECT_FALSE(parsed(plain).contains("layout"));
  ASSERT_TRUE(json.is_object());
  EXPECT_EQ(json.begin().key(), "layout");
  EXPECT_EQ(json["layout"], package.run.layout->note);
  json.erase("layout");
  EXPECT_EQ(json, parsed(plain));
  EXPECT_EQ(read_package(remeshed.string()).audit.panels, 30);
}

// Strips of 3, 5 and 1 quads (6, 10 and 2 congruent right triangles), two of the 18 faces then made
// custom panels: types of 5, 9 and 2 panels repeat, the two custom ones are unique, 16 of 18 repeat.
Package package_with_custom_panels() {
  Panelization p = testing::flat_staircase({3, 5, 1}, {1.0, 0.5, 0.8});
  testing::make_custom_panel(p, 0);
  testing::make_custom_panel(p, 9);
  return build_package(p, {.tolerance = {.value = 0.004, .is_relative = false}, .diagonal = 5.0});
}

// The fields of each data row of a CSV without quoted fields (tessella's IDs and numbers need none).
std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream fields_in(line);
    for (std::string field; std::getline(fields_in, field, ',');) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

TEST(PackageTables, audit_json_repeat_figures_agree_with_panels_csv_and_types_csv) {
  const fs::path dir = written_package("package_repeat_share", package_with_custom_panels());
  std::ifstream in(dir / "audit.json");
  const nlohmann::json counts = nlohmann::json::parse(in)["counts"];
  EXPECT_EQ(counts["panels"], 18);
  EXPECT_EQ(counts["types"], 5);
  EXPECT_EQ(counts["types_repeated"], 3);
  EXPECT_EQ(counts["unique_panels"], 2);
  EXPECT_DOUBLE_EQ(counts["repeat_share"].get<double>(), 16.0 / 18.0);

  // types.csv's counts (type_id,count,…) and a tally of panels.csv's type_id column give the same.
  std::map<std::string, int> listed, tallied;
  for (const auto& row : csv_rows(dir / "types.csv")) listed[row.at(0)] = std::stoi(row.at(1));
  for (const auto& row : csv_rows(dir / "panels.csv")) ++tallied[row.at(1)];
  EXPECT_EQ(listed, tallied);
  int repeated = 0, unique = 0, panels = 0;
  for (const auto& [type, count] : tallied) repeated += count >= 2, unique += count == 1, panels += count;
  EXPECT_EQ(counts["types_repeated"], repeated);
  EXPECT_EQ(counts["unique_panels"], unique);
  EXPECT_DOUBLE_EQ(counts["repeat_share"].get<double>(), static_cast<double>(panels - unique) / panels);
}

// An audit.json from before the repeat figures reads, with the figures derived from panels.csv.
TEST(PackageTables, read_package_derives_the_repeat_figures_an_older_audit_json_lacks) {
  const fs::path dir = written_package("package_repeat_share_older", package_with_custom_panels());
  nlohmann::ordered_json audit;
  {
    std::ifstream in(dir / "audit.json");
    audit = nlohmann::ordered_json::parse(in);
  }
  for (const char* key : {"types_repeated", "unique_panels", "repeat_share"}) audit["counts"].erase(key);
  std::ofstream(dir / "audit.json") << audit.dump(2) << "\n";
  const RepeatShare r = read_package(dir.string()).audit.repeat;
  EXPECT_EQ(r.types_repeated, 3);
  EXPECT_EQ(r.unique_panels, 2);
  EXPECT_DOUBLE_EQ(r.repeat_share, 16.0 / 18.0);
}

// panels.csv names the installation face `face_mark` (F/B) and the surface.obj triangle
// `mesh_triangle`; a package written before (issue 28: `face` the index, `hand` front/back) reads
// as the same panels.
TEST(PackageTables, panels_csv_has_one_name_for_the_face_mark_and_reads_the_old_names_too) {
  const Package original = sample_package();
  const fs::path dir = written_package("package_face_mark", original);
  std::vector<std::string> lines;
  {
    std::ifstream in(dir / "panels.csv");
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
    return fields;
  };
  const std::vector<std::string> header = split(lines[0]);
  ASSERT_EQ(header[2], "mesh_triangle");
  ASSERT_EQ(header[12], "face_mark");
  EXPECT_EQ(std::count(header.begin(), header.end(), "hand") + std::count(header.begin(), header.end(), "face"), 0);
  int backs = 0;
  std::ofstream old(dir / "panels.csv");
  for (size_t l = 0; l < lines.size(); ++l) {
    std::vector<std::string> fields = split(lines[l]);
    if (l == 0) {
      fields[2] = "face";
      fields[12] = "hand";
    } else {
      EXPECT_TRUE(fields[12] == "F" || fields[12] == "B") << fields[12];
      backs += fields[12] == "B";
      fields[12] = fields[12] == "B" ? "back" : "front";
    }
    std::string line;
    for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + fields[i];
    if (lines[l].back() == ',') line += ',';  // an empty last field (no neighbours)
    old << line << "\n";
  }
  old.close();
  ASSERT_GT(backs, 0);
  const Package read = read_package(dir.string());
  ASSERT_EQ(read.panels.size(), original.panels.size());
  for (size_t i = 0; i < read.panels.size(); ++i) {
    EXPECT_EQ(read.panels[i].face, original.panels[i].face) << i;
    EXPECT_EQ(read.panels[i].is_back, original.panels[i].is_back) << i;
    EXPECT_EQ(read.panels[i].id, original.panels[i].id) << i;
  }
}

TEST(PackageTables, joints_csv_has_the_contract_header_and_one_row_per_interior_edge) {
  const Package package = sample_package();
  const fs::path dir = written_package("package_joints_header", package);
  std::ifstream in(dir / "joints.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "joint_id,panel_a,panel_b,node_u,node_v,length_m,dev_u_m,dev_v_m,dev_m,gap_m,slip_m,step_m,status");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, static_cast<int>(package.joints.size()));
  // A disc: V − E + F = 1 gives E = 25 + 30 − 1 = 54 edges, 3F = 2E − B gives B = 18 on the
  // boundary, so 36 interior edges.
  EXPECT_EQ(rows, 36);
}

TEST(PackageTables, read_package_rejects_a_missing_table_naming_it) {
  const fs::path dir = written_package("package_missing_table", sample_package());
  fs::remove(dir / "members.csv");
  try {
    read_package(dir.string());
    ADD_FAILURE() << "accepted a package without members.csv";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()), (dir / "members.csv").string() + ": missing");
  }
}

}  // namespace
}  // namespace tessella
