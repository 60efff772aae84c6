// The bad-input matrix of docs/design.md §6 through the real binary (issue 8): one row per case and per
// command it applies to. Each row runs `tessella` and asserts exit code 2, nothing on stdout, one
// stderr line that names the offending file (or option) and the problem, and that nothing in the
// row's folder — inputs, outputs, hidden staging files — was created, removed or changed.
// Malformed files of every input format are written here byte by byte (tests/support/robust_files).
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/cluster_command.h"
#include "cli/fabricate_command.h"
#include "tests/support/paths.h"
#include "tests/support/robust_files.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using namespace testing::robust;
using Make = std::function<void(const fs::path& dir)>;

// A message is one line for a person to read: even when the input holds a 10⁶-digit number.
constexpr std::size_t kLongestMessage = 400;

struct Row {
  std::string name;     ///< the test's name: COMMAND_CASE
  std::string command;  ///< run, rationalize, cluster, fair, sweep, fabricate or audit
  std::string input;    ///< file or folder in the row's folder passed as INPUT / RUN / PKG
  Make make;            ///< writes the inputs into the row's folder
  std::string extra;    ///< further arguments
  std::string output;   ///< relative to the row's folder; empty: out (fair: out.obj)
  std::vector<std::string> expect;  ///< pieces of the message; "@x" stands for the path ROW_FOLDER/x
  bool needs_permissions = false;   ///< root ignores permission bits: run as nobody
};

void PrintTo(const Row& row, std::ostream* out) { *out << row.name; }

std::string output_of(const Row& row) {
  if (!row.output.empty()) return row.output;
  return row.command == "fair" ? "out.obj" : "out";
}

std::string command_line(const Row& row, const fs::path& dir) {
  std::string line = row.command;
  if (!row.input.empty()) line += " " + testing::quoted(dir / row.input);
  if (row.command == "cluster" && row.extra.find("--types") == std::string::npos) line += " --types 1";
  if (!row.extra.empty()) line += " " + row.extra;
  if (row.command != "audit") line += " -o " + testing::quoted(dir / output_of(row));
  return line;
}

// The bytes are shared, not copied: gtest copies every row several times while it registers the
// 598 cases, in each of the 735 cli_tests processes ctest starts (one per case), and some rows
// hold a megabyte.
Make file(const std::string& name, std::string bytes) {
  auto shared = std::make_shared<const std::string>(std::move(bytes));
  return [name, shared](const fs::path& dir) { write_file(dir / name, *shared); };
}

Make both(Make first, Make second) {
  return [first, second](const fs::path& dir) {
    first(dir);
    second(dir);
  };
}

// A run folder `run` (cluster, one type) and a package `pkg` of the grid, made in process.
void make_run(const fs::path& dir) {
  write_file(dir / "grid.obj", grid_obj());
  ClusterCommandOptions options;
  options.input = (dir / "grid.obj").string();
  options.output = (dir / "run").string();
  options.types = 1;
  options.common.quiet = true;
  run_cluster(options);
}

void make_package(const fs::path& dir) {
  make_run(dir);
  FabricateOptions options;
  options.run_folder = (dir / "run").string();
  options.output = (dir / "pkg").string();
  options.quiet = true;
  run_fabricate(options);
}

std::string digits(std::size_t n) { return std::string(n, '9'); }

// The grid with every coordinate multiplied by `scale` and x moved by `offset`, printed exactly.
std::string scaled_grid_obj(double scale, double offset = 0.0) {
  std::string out;
  char line[128];
  for (const auto& p : grid_vertices()) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p[0] * scale + offset, p[1] * scale, p[2] * scale);
    out += line;
  }
  for (const auto& f : grid_faces()) out += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
                                           std::to_string(f[2] + 1) + "\n";
  return out;
}

struct Case {
  std::string name;
  std::string input;
  Make make;
  std::vector<std::string> expect;
  std::string extra = "";
  bool needs_permissions = false;
};

// Mesh inputs (run, rationalize, cluster, fair): the cases of docs/design.md §6, then malformed files of each format.
std::vector<Case> mesh_cases() {
  const std::string v = grid_obj_vertices();
  const std::string obj = grid_obj();
  const std::string quads = v + "f 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\nf 5 6 9 8\n";
  std::vector<Case> cases = {
      {"missing", "missing.obj", nullptr, {"@missing.obj", "no such file"}},
      {"empty", "empty.obj", file("empty.obj", ""), {"@empty.obj", "empty"}},
      {"folder", "folder.obj", [](const fs::path& d) { fs::create_directory(d / "folder.obj"); },
       {"@folder.obj", "folder"}},
      {"unreadable", "locked.obj",
       [obj](const fs::path& d) {
         write_file(d / "locked.obj", obj);
         fs::permissions(d / "locked.obj", fs::perms::none);
         fs::permissions(d, fs::perms::all);  // so that only the input is the problem for nobody
       },
       {"@locked.obj", "Permission denied"}, "", true},
      {"unreadable_device", "device.obj",
       [](const fs::path& d) { fs::create_symlink("/proc/self/mem", d / "device.obj"); },
       {"@device.obj", "cannot read"}},
      {"unknown_extension", "grid.xyz", file("grid.xyz", obj), {"@grid.xyz", "unknown extension '.xyz'"}},
      {"no_extension", "grid", file("grid", obj), {"@grid", "extension"}},
      {"unparsable", "unparsable.obj", file("unparsable.obj", "v 1 2 x\n" + obj), {"@unparsable.obj", "'x'"}},
      {"binary_junk", "junk.obj", file("junk.obj", std::string("\x01\x02\x7f\xfe\x00garbage\n", 12)),
       {"@junk.obj"}},
      {"nan", "nan.obj", file("nan.obj", replaced(obj, "v 1 1 0", "v 1 nan 0")), {"@nan.obj", "'nan'"}},
      {"inf", "inf.obj", file("inf.obj", replaced(obj, "v 1 1 0", "v 1 inf 0")), {"@inf.obj", "'inf'"}},
      {"polygons", "quads.obj", file("quads.obj", quads), {"@quads.obj", "4 corners", "--triangulate"}},
      {"polygons_off", "quads.off",
       file("quads.off", grid_off().substr(0, grid_off().find("3 0 1 4")).replace(4, 5, "9 4 0") +
                             "4 0 1 4 3\n4 1 2 5 4\n4 3 4 7 6\n4 4 5 8 7\n"),
       {"@quads.off", "--triangulate"}},
      {"degenerate", "degenerate.obj", file("degenerate.obj", v + "f 1 2 3\nf 1 2 5\n"),
       {"@degenerate.obj", "face 0 is degenerate"}},
      {"duplicate", "duplicate.obj", file("duplicate.obj", obj + "f 1 2 5\n"),
       {"@duplicate.obj", "face 8 duplicates face 0"}},
      {"non_manifold", "fan.obj", file("fan.obj", v + "f 1 2 5\nf 2 1 4\nf 2 1 9\n"),
       {"@fan.obj", "non-manifold edge"}},
      {"inconsistent_orientation", "flipped.obj", file("flipped.obj", v + "f 1 2 5\nf 1 4 5\n"),
       {"@flipped.obj", "inconsistent orientation"}},
      // OBJ.
      {"obj_index_out_of_range", "range.obj", file("range.obj", v + "f 1 2 99\n"), {"@range.obj", "out of range"}},
      {"obj_negative_index", "negative.obj", file("negative.obj", v + "f -1 -2 -99\n"), {"@negative.obj"}},
      {"obj_huge_number", "huge.obj", file("huge.obj", "v 0 0 " + digits(1'000'000) + "\n" + obj), {"@huge.obj"}},
      {"obj_huge_index", "huge_index.obj", file("huge_index.obj", v + "f 1 2 " + digits(1'000'000) + "\n"),
       {"@huge_index.obj", "out of range"}},
      {"obj_utf16", "utf16.obj", file("utf16.obj", utf16_le(obj)), {"@utf16.obj", "UTF-16"}},
      // PLY.
      {"ply_truncated_binary", "truncated.ply",
       file("truncated.ply", grid_binary_ply().substr(0, grid_binary_ply().size() - 7)),
       {"@truncated.ply", "truncated"}},
      {"ply_header_face_count", "faces.ply", file("faces.ply", replaced(grid_ascii_ply(), "face 8", "face 9")),
       {"@faces.ply", "face 8 of 9"}},
      {"ply_header_vertex_count", "vertices.ply", file("vertices.ply", binary_ply(900, 8, grid_binary_ply_body())),
       {"@vertices.ply", "truncated"}},
      {"ply_index_out_of_range", "range.ply",
       [](const fs::path& d) {
         const int index = 9;
         write_file(d / "range.ply", binary_ply(9, 8, grid_binary_ply_body(&index)));
       },
       {"@range.ply", "vertex index 9, out of range"}},
      {"ply_negative_index", "negative.ply",
       [](const fs::path& d) {
         const int index = -2;
         write_file(d / "negative.ply", binary_ply(9, 8, grid_binary_ply_body(&index)));
       },
       {"@negative.ply", "vertex index -2, out of range"}},
      {"ply_huge_number", "huge.ply", file("huge.ply", replaced(grid_ascii_ply(), "\n2 2 0\n", "\n2 2 " + digits(1'000'000) + "\n")),
       {"@huge.ply"}},
      {"ply_infinite_coordinate", "inf.ply",
       file("inf.ply", binary_ply(9, 8, grid_binary_ply_body(nullptr, std::numeric_limits<float>::infinity()))),
       {"@inf.ply", "vertex 4 has a NaN or infinite coordinate"}},
      {"ply_utf16", "utf16.ply", file("utf16.ply", utf16_le(grid_ascii_ply())), {"@utf16.ply", "UTF-16"}},
      // OFF.
      {"off_header_counts", "counts.off", file("counts.off", replaced(grid_off(), "9 8 0", "9 12 0")),
       {"@counts.off", "face 8 of 12"}},
      {"off_index_out_of_range", "range.off", file("range.off", replaced(grid_off(), "3 0 1 4\n", "3 0 1 40\n")),
       {"@range.off", "vertex index 40, out of range"}},
      {"off_negative_index", "negative.off", file("negative.off", replaced(grid_off(), "3 0 1 4\n", "3 0 1 -1\n")),
       {"@negative.off", "vertex index -1, out of range"}},
      {"off_huge_number", "huge.off", file("huge.off", replaced(grid_off(), "\n2 2 0\n", "\n" + digits(1'000'000) + " 2 0\n")),
       {"@huge.off"}},
      {"off_utf16", "utf16.off", file("utf16.off", utf16_le(grid_off(), false)), {"@utf16.off", "UTF-16"}},
      // STL.
      {"stl_truncated_binary", "truncated.stl", file("truncated.stl", grid_binary_stl().substr(0, 300)),
       {"@truncated.stl", "truncated"}},
      {"stl_header_count", "count.stl", file("count.stl", binary_stl(1'000'000)), {"@count.stl", "1000000"}},
      {"stl_nan", "nan.stl", file("nan.stl", binary_stl(8, std::nanf(""))), {"@nan.stl"}},
      {"stl_huge_number", "huge.stl",
       file("huge.stl", replaced(grid_ascii_stl(), "vertex 2 2 0", "vertex 2 2 " + digits(1'000'000))),
       {"@huge.stl"}},
      {"stl_utf16", "utf16.stl", file("utf16.stl", utf16_le(grid_ascii_stl())), {"@utf16.stl", "UTF-16"}},
      // glTF.
      {"gltf_index_out_of_range", "range.gltf",
       [](const fs::path& d) {
         std::vector<std::uint16_t> indices = grid_indices();
         indices[2] = 30;
         write_file(d / "range.gltf", grid_gltf_with(indices));
       },
       {"@range.gltf", "out of range"}},
      {"gltf_negative_index", "negative.gltf",
       [](const fs::path& d) {
         std::vector<std::uint16_t> indices = grid_indices();
         indices[2] = 0xFFFF;  // −1 as a signed short
         write_file(d / "negative.gltf", grid_gltf_with(indices, 5122));
       },
       {"@negative.gltf", "negative"}},
      {"gltf_wrong_count", "count.gltf",
       file("count.gltf", replaced(grid_gltf(), "\"count\":9,", "\"count\":90,")), {"@count.gltf"}},
      {"gltf_huge_number", "huge.gltf",
       file("huge.gltf", replaced(grid_gltf(), "\"count\":9,", "\"count\":" + digits(1'000'000) + ",")),
       {"@huge.gltf"}},
      {"gltf_utf16", "utf16.gltf", file("utf16.gltf", utf16_le(grid_gltf())), {"@utf16.gltf", "UTF-16"}},
      // GLB.
      {"glb_truncated", "truncated.glb", file("truncated.glb", grid_glb().substr(0, grid_glb().size() - 40)),
       {"@truncated.glb"}},
      {"glb_json_chunk_length_lies", "lying.glb",
       file("lying.glb", glb(grid_glb_json(24), grid_glb_bin(grid_indices()), 100'000)), {"@lying.glb"}},
      {"glb_json_chunk_length_short", "short.glb",
       file("short.glb", glb(grid_glb_json(24), grid_glb_bin(grid_indices()), 40)), {"@short.glb"}},
      {"glb_index_out_of_range", "range.glb",
       [](const fs::path& d) {
         std::vector<std::uint16_t> indices = grid_indices();
         indices[5] = 12;
         write_file(d / "range.glb", glb(grid_glb_json(24), grid_glb_bin(indices)));
       },
       {"@range.glb", "out of range"}},
      {"glb_bad_magic", "magic.glb", file("magic.glb", replaced(grid_glb(), "glTF", "gltf")), {"@magic.glb"}},
      // Issue 20: coordinates out of range are named as such, not as degenerate faces.
      {"coordinate_overflow", "huge_coordinate.obj",
       file("huge_coordinate.obj", replaced(obj, "v 1 1 0", "v 1 1e308 0")),
       {"@huge_coordinate.obj", "vertex 4 has coordinate 1e+308", "beyond the supported"}},
      {"coordinates_scaled_up", "scaled_up.obj", file("scaled_up.obj", scaled_grid_obj(1e200)),
       {"@scaled_up.obj", "vertex 1 has coordinate 1e+200", "beyond the supported"}},
      {"coordinates_scaled_down", "scaled_down.obj", file("scaled_down.obj", scaled_grid_obj(1e-200)),
       {"@scaled_down.obj", "bounding-box diagonal is 2.82843e-200", "below the supported"}},
      {"far_from_origin", "far.obj", file("far.obj", scaled_grid_obj(1.0, 1e11)), {"@far.obj", "too far"}},
      // --triangulate: a polygon without a valid triangulation is refused, naming the face.
      {"triangulate_bow_tie", "bow_tie.obj", file("bow_tie.obj", v + "f 1 3 7 9\n"),
       {"@bow_tie.obj", "face 0 (line 10) crosses itself", "cannot be triangulated"}, "--triangulate"},
      {"triangulate_repeated_corner", "repeated.obj", file("repeated.obj", v + "f 1 2 5 2\n"),
       {"@repeated.obj", "face 0", "at one point"}, "--triangulate"},
      // glTF buffer URIs stay inside the glTF's folder.
      {"gltf_uri_parent", "escape.gltf", file("escape.gltf", grid_gltf_with_uri("../../../../etc/passwd")),
       {"@escape.gltf", "buffers[0] URI '../../../../etc/passwd' leaves the glTF's folder"}},
      {"gltf_uri_absolute", "absolute.gltf", file("absolute.gltf", grid_gltf_with_uri("/etc/passwd")),
       {"@absolute.gltf", "'/etc/passwd' is an absolute path"}},
      {"gltf_uri_scheme", "scheme.gltf", file("scheme.gltf", grid_gltf_with_uri("file:///etc/passwd")),
       {"@scheme.gltf", "scheme"}},
      {"gltf_uri_encoded_parent", "encoded.gltf", file("encoded.gltf", grid_gltf_with_uri("sub/%2e%2e/%2E%2E/x.bin")),
       {"@encoded.gltf", "leaves the glTF's folder"}},
      {"gltf_uri_missing_file", "missing_bin.gltf", file("missing_bin.gltf", grid_gltf_with_uri("absent.bin")),
       {"@missing_bin.gltf", "absent.bin"}},
  };
  return cases;
}

// Run folders (fabricate) and packages (audit): the folder `F` is spoiled in one way.
std::vector<Case> folder_cases(const std::string& f) {
  const auto spoil = [f](std::function<void(const fs::path& folder)> edit) -> Make {
    return [f, edit](const fs::path& dir) {
      f == "run" ? make_run(dir) : make_package(dir);
      edit(dir / f);
    };
  };
  const auto remove = [spoil](const std::string& name) {
    return spoil([name](const fs::path& folder) { fs::remove(folder / name); });
  };
  const auto panels = [spoil](std::function<void(std::vector<std::vector<std::string>>&)> edit) {
    return spoil([edit](const fs::path& folder) { edit_csv(folder / "panels.csv", edit); });
  };
  // Column index by header name, with or without the unit suffix of the CSV unit policy.
  const auto column = [](const std::vector<std::vector<std::string>>& rows, const std::string& name) {
    const auto& header = rows.at(0);
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name || header[c].rfind(name + "_", 0) == 0) return c;
    return header.size();
  };
  const std::string p = "@" + f + "/panels.csv";
  std::vector<Case> cases = {
      {"missing_folder", "absent", nullptr, {"@absent", "does not exist"}},
      {"file_not_folder", "plain", file("plain", "not a folder\n"), {"@plain", "not a folder"}},
      {"missing_panels_csv", f, remove("panels.csv"), {p, "missing"}},
      {"missing_surface_obj", f, remove("surface.obj"), {"@" + f + "/surface.obj", "missing"}},
      {"missing_types_csv", f, remove("types.csv"), {"@" + f + "/types.csv", "missing"}},
      {"missing_rationalization_json", f, remove("rationalization.json"),
       {"@" + f + "/rationalization.json", "missing"}},
      {"renamed_column", f,
       panels([column](auto& rows) { rows[0][column(rows, "x2")] = "xx"; }), {p, "'xx'", "expected 'x2'"}},
      {"missing_column", f,
       panels([column](auto& rows) {
         const std::size_t z2 = column(rows, "z2");
         for (auto& row : rows) row.erase(row.begin() + static_cast<long>(z2));
       }),
       {p, "expected 'z2'"}},
      {"fewer_panels_than_faces", f, panels([](auto& rows) { rows.pop_back(); }), {p, "7 panels", "8 faces"}},
      {"more_faces_than_panels", f,
       spoil([](const fs::path& folder) {
         write_file(folder / "surface.obj", read_file(folder / "surface.obj") + "v 5 5 0\nf 9 6 10\n");
       }),
       {p, "8 panels", "9 faces"}},
      {"face_count_in_json", f,
       spoil([](const fs::path& folder) {
         write_file(folder / "rationalization.json",
                    replaced(read_file(folder / "rationalization.json"), "\"faces\": 8", "\"faces\": 9"));
       }),
       {"@" + f + "/rationalization.json", "9 faces"}},
      {"panel_not_congruent", f,
       panels([column](auto& rows) {
         std::string& x1 = rows[1][column(rows, "x1")];
         x1 = std::to_string(std::stod(x1) + 0.5);
       }),
       {p, "not congruent"}},
      {"unknown_type", f, panels([column](auto& rows) { rows[1][column(rows, "type_id")] = "T99"; }),
       {p, "'T99'"}},
      {"face_out_of_range", f, panels([column](auto& rows) { rows[1][column(rows, "mesh_triangle")] = "99"; }),
       {p, "mesh_triangle 99 out of range"}},
      {"unparsable_number", f, panels([column](auto& rows) { rows[1][column(rows, "y0")] = "1.5abc"; }),
       {p, "'1.5abc'"}},
      {"nan_corner", f, panels([column](auto& rows) { rows[1][column(rows, "z1")] = "nan"; }), {p, "'nan'"}},
      {"huge_number", f, panels([column](auto& rows) { rows[1][column(rows, "x0")] = std::string(1'000'000, '9'); }),
       {p, "column x0_m is not a finite number ('99999999", "(1000000 characters)"}},
      {"empty_panels_csv", f, spoil([](const fs::path& folder) { write_file(folder / "panels.csv", ""); }),
       {p, "empty"}},
      {"utf16_panels_csv", f,
       spoil([](const fs::path& folder) { write_file(folder / "panels.csv", utf16_le(read_file(folder / "panels.csv"))); }),
       {p, "is UTF-16 text; save it as UTF-8"}},
      {"utf16_rationalization_json", f,
       spoil([](const fs::path& folder) {
         write_file(folder / "rationalization.json", utf16_le(read_file(folder / "rationalization.json")));
       }),
       {"@" + f + "/rationalization.json", "is UTF-16 text; save it as UTF-8"}},
      {"huge_json_number", f,
       spoil([](const fs::path& folder) {
         std::string json = read_file(folder / "rationalization.json");
         const std::size_t at = json.find("\"diagonal\": ");
         json.insert(at + 12, std::string(1'000'000, '9') + "e");
         write_file(folder / "rationalization.json", json);
       }),
       {"@" + f + "/rationalization.json", "not valid JSON"}},
      {"unparsable_json", f,
       spoil([](const fs::path& folder) { write_file(folder / "rationalization.json", "{\"options\": [1, 2"); }),
       {"@" + f + "/rationalization.json", "JSON"}},
      {"unparsable_surface_obj", f,
       spoil([](const fs::path& folder) { write_file(folder / "surface.obj", "v 0 0 zero\n"); }),
       {"@" + f + "/surface.obj"}},
  };
  // A package's derived files (joints.csv, audit.json, …) are not read by the audit but rebuilt and
  // compared: a missing or spoilt one fails the audit (exit 1, the file named), the tampering
  // table of tests/cli/package_integrity_test.cpp.
  return cases;
}

const std::vector<std::string> kMeshCommands = {"run", "rationalize", "cluster", "fair"};

Row row_of(const std::string& command, const Case& c) {
  Row row{command + "_" + c.name, command, c.input, c.make, c.extra, "", c.expect, c.needs_permissions};
  return row;
}

std::vector<Row> rows() {
  std::vector<Row> rows;
  for (const Case& c : mesh_cases())
    for (const std::string& command : kMeshCommands) rows.push_back(row_of(command, c));
  // Issue 30: a sweep refuses a bad input as the commands do, before any variant runs.
  for (const Case& c : mesh_cases()) rows.push_back(row_of("sweep", c));
  for (const Case& c : folder_cases("run")) rows.push_back(row_of("fabricate", c));
  for (const Case& c : folder_cases("pkg")) rows.push_back(row_of("audit", c));

  const Make grid = file("grid.obj", grid_obj());
  const auto option_row = [&](const std::string& command, const std::string& name, const std::string& extra,
                              std::vector<std::string> expect) {
    const bool mesh = command != "fabricate" && command != "audit";
    const std::string input = mesh ? "grid.obj" : command == "fabricate" ? "run" : "pkg";
    const Make make = mesh ? grid : command == "fabricate" ? Make(make_run) : Make(make_package);
    rows.push_back({command + "_" + name, command, input, make, extra, "", std::move(expect), false});
  };
  // Tolerances: non-positive or unparsable.
  for (const std::string command : {"run", "rationalize", "cluster", "fabricate", "audit"}) {
    option_row(command, "tolerance_zero", "--tolerance 0", {"tolerance '0'", "positive"});
    option_row(command, "tolerance_zero_percent", "--tolerance 0%", {"tolerance '0%'", "positive"});
    option_row(command, "tolerance_negative", "--tolerance -3mm", {"tolerance '-3mm'", "positive"});
    option_row(command, "tolerance_unparsable", "--tolerance abc", {"tolerance 'abc'", "not a number"});
    option_row(command, "tolerance_unknown_unit", "--tolerance 3parsec", {"'parsec'"});
  }
  // Issue 20: a length or tolerance without a unit is refused, showing the fix.
  for (const std::string command : {"run", "rationalize", "cluster", "fabricate", "audit"})
    option_row(command, "tolerance_bare_number", "--tolerance 3", {"tolerance '3' needs a unit", "3mm"});
  for (const std::string command : {"run", "rationalize"}) {
    option_row(command, "surface_tolerance_bare_number", "--surface-tolerance 50",
               {"--surface-tolerance '50' needs a unit", "50mm"});
    option_row(command, "surface_tolerance_sweep_bare_number", "--surface-tolerance 20mm,50",
               {"--surface-tolerance '50' needs a unit"});
  }
  for (const std::string command : {"run", "fabricate"}) {
    option_row(command, "joint_bare_number", "--joint 12", {"--joint '12' needs a unit", "12mm"});
    option_row(command, "kerf_bare_number", "--kerf 3", {"--kerf '3' needs a unit"});
    option_row(command, "sheet_bare_numbers", "--sheet 3210x6000", {"--sheet '3210x6000'", "needs a unit"});
    option_row(command, "glass_thickness_bare_number", "--glass-thickness 10", {"--glass-thickness '10' needs a unit"});
    option_row(command, "member_tolerance_bare_number", "--member-tolerance 1", {"--member-tolerance '1' needs a unit"});
    option_row(command, "sheet_trim_bare_number", "--sheet-trim 5", {"--sheet-trim '5' needs a unit"});
    option_row(command, "joint_min_bare_number", "--joint-min 6", {"--joint-min '6' needs a unit"});
    option_row(command, "joint_hex", "--joint 0x10mm", {"--joint '0x10mm' is not a number"});
    // The grid's 1 m panels cannot be cut from a 0.5 m sheet: run says so before rationalizing.
    option_row(command, "panels_larger_than_the_sheet", "--sheet 500x500mm",
               command == "run" ? std::vector<std::string>{"@grid.obj", "8 faces", "cannot be cut", "--units", "--sheet"}
                                : std::vector<std::string>{"@run", "does not fit", "--units", "--sheet", "--joint"});
    option_row(command, "zone_size_zero", "--zone-size 0", {"--zone-size", "'0' must be at least 1"});
  }
  // Issue 31: every length option of fabricate and run, given -1, 0 (where it must be positive),
  // 1e308, nan, inf, nothing or a bad unit, is refused before any work, naming the option.
  for (const std::string command : {"run", "fabricate"})
    for (const std::string flag : {"--joint", "--kerf", "--glass-thickness", "--member-tolerance", "--sheet-trim",
                                   "--joint-min", "--joint-max"}) {
      std::string name = flag.substr(2);
      std::replace(name.begin(), name.end(), '-', '_');
      std::vector<std::pair<std::string, std::string>> values = {
          {"minus_one", "-1mm"}, {"huge", "1e308m"}, {"nan", "nan"}, {"inf", "inf"}, {"empty", "''"}, {"bad_unit", "3MM"}};
      if (flag == "--joint" || flag == "--glass-thickness" || flag == "--joint-max") values.push_back({"zero_length", "0mm"});
      for (const auto& [label, value] : values)
        option_row(command, name + "_" + label, flag + " " + value, {flag});
    }
  option_row("fabricate", "threads_nan", "--threads nan", {"--threads", "'nan' is not a whole number"});
  // Issue 20: every numeric option refuses NaN, infinity and values out of range, naming the flag.
  for (const std::string command : {"run", "rationalize"}) {
    option_row(command, "alpha_nan", "--alpha nan", {"--alpha", "'nan' must be a finite number"});
    option_row(command, "beta_inf", "--beta inf", {"--beta", "'inf' must be a finite number"});
    option_row(command, "fairness_nan", "--fairness nan", {"--fairness", "'nan'"});
    option_row(command, "fairness_above_one", "--fairness 1.5", {"--fairness", "'1.5' must be at least 0 and at most 1"});
    option_row(command, "custom_share_nan", "--custom-share nan", {"--custom-share", "'nan'"});
    option_row(command, "merge_budget_nan", "--merge-budget nan", {"--merge-budget", "'nan'"});
    option_row(command, "merge_budget_negative", "--merge-budget -1", {"--merge-budget", "'-1' must be at least 0"});
    option_row(command, "stall_iterations_zero", "--stall-iterations 0", {"--stall-iterations", "'0' must be between 1"});
    option_row(command, "max_iterations_fraction", "--max-iterations 1.5", {"--max-iterations", "'1.5' is not a whole number"});
  }
  option_row("fair", "alpha_nan", "--alpha nan", {"--alpha", "'nan' must be a finite number"});
  option_row("fair", "beta_negative", "--beta -1", {"--beta", "'-1' must be at least 0"});
  option_row("fair", "pin_angle_nan", "--pin-angle nan", {"--pin-angle", "'nan'"});
  option_row("fair", "pin_angle_180", "--pin-angle 180", {"--pin-angle", "'180' must be above 0 and below 180"});
  option_row("fair", "iterations_zero", "--iterations 0", {"--iterations", "'0' must be at least 1"});
  for (const std::string command : {"run", "rationalize", "cluster", "fair"}) {
    option_row(command, "max_faces_nan", "--max-faces nan", {"--max-faces", "'nan' is not a whole number"});
    option_row(command, "threads_negative", "--threads -1", {"--threads", "'-1' must be at least 0"});
    option_row(command, "weld_bare_number", "--weld 1", {"--weld '1' needs a unit", "1mm"});
    option_row(command, "weld_nan", "--weld nan", {"--weld 'nan' is not a number"});
  }

  // Type counts: below 1 or above the face count (8).
  for (const std::string command : {"run", "rationalize", "cluster"}) {
    option_row(command, "types_zero", "--types 0", {"--types", "'0' must be at least 1"});
    option_row(command, "types_negative", "--types -2", {"--types", "-2"});
    option_row(command, "types_unparsable", "--types many", {"--types", "many"});
    option_row(command, "types_above_face_count", "--types 9", {"@grid.obj", "--types 9", "face count 8"});
  }
  for (const std::string command : {"run", "rationalize"}) {
    option_row(command, "max_types_zero", "--max-types 0", {"--max-types", "'0' must be at least 1"});
    option_row(command, "max_types_below_types", "--types 4 --max-types 2", {"--max-types 2", "below --types 4"});
  }

  // Fabrication settings: `run` rejects them before rationalizing (one line, no progress first).
  for (const std::string command : {"run", "fabricate"}) {
    option_row(command, "joint_unparsable", "--joint wide", {"--joint", "'wide'"});
    option_row(command, "sheet_zero", "--sheet 0x0", {"--sheet '0x0'", "positive"});
    option_row(command, "glass_thickness_zero", "--glass-thickness 0mm", {"--glass-thickness '0mm'", "positive"});
  }

  // Outputs: an existing file, a missing parent, a folder of other files, a read-only folder.
  const auto output_row = [&](const std::string& command, const std::string& name, const std::string& output,
                              Make make, std::vector<std::string> expect, bool needs_permissions = false) {
    const bool mesh = command != "fabricate";
    const Make input = mesh ? grid : Make(make_run);
    rows.push_back({command + "_" + name, command, mesh ? "grid.obj" : "run", both(input, make), "", output,
                    std::move(expect), needs_permissions});
  };
  const Make nothing = [](const fs::path&) {};
  for (const std::string command : {"run", "rationalize", "cluster", "fabricate"}) {
    output_row(command, "output_is_a_file", "taken", file("taken", "an existing file\n"), {"@taken", "is a file"});
    output_row(command, "output_parent_missing", "absent/out", nothing, {"@absent/out", "does not exist"});
    output_row(command, "output_parent_is_a_file", "taken/out", file("taken", "a file\n"), {"@taken/out"});
    output_row(command, "output_is_a_foreign_folder", "mine",
               [](const fs::path& d) {
                 fs::create_directory(d / "mine");
                 write_file(d / "mine" / "notes.txt", "not a tessella folder\n");
               },
               {"@mine", "not a tessella run or package folder"});
    output_row(command, "output_folder_read_only", "locked/out",
               [](const fs::path& d) {
                 fs::create_directory(d / "locked");
                 fs::permissions(d / "locked", fs::perms::owner_read | fs::perms::owner_exec |
                                                   fs::perms::group_read | fs::perms::group_exec |
                                                   fs::perms::others_read | fs::perms::others_exec);
               },
               {"@locked/out", "not writable"}, true);
    // Issue 20: a folder is tessella's by its manifest, not by holding a rationalization.json.
    output_row(command, "output_holds_rationalization_json_and_a_thesis", "mine",
               [](const fs::path& d) {
                 fs::create_directories(d / "mine" / "important");
                 write_file(d / "mine" / "rationalization.json", "{}\n");
                 write_file(d / "mine" / "thesis.tex", "\\documentclass{article}\n");
                 write_file(d / "mine" / "important" / "data.txt", "keep\n");
               },
               {"@mine", "not a tessella run or package folder"});
    output_row(command, "output_manifest_not_tessella_s", "mine",
               [](const fs::path& d) {
                 fs::create_directory(d / "mine");
                 write_file(d / "mine" / "tessella-manifest.json", "{\"format\": \"other\"}\n");
                 write_file(d / "mine" / "notes.txt", "mine\n");
               },
               {"@mine/tessella-manifest.json", "not a tessella manifest"});
    output_row(command, "output_from_before_the_manifest_with_a_user_file", "mine",
               [](const fs::path& d) {
                 fs::create_directory(d / "mine");
                 write_file(d / "mine" / "rationalization.json", "{}\n");
                 write_file(d / "mine" / "panels.csv", "face\n");
                 write_file(d / "mine" / "NOTES.txt", "mine\n");
               },
               {"@mine", "NOTES.txt"});
    output_row(command, "output_in_proc", "/proc/pkg", nothing, {"tessella: error: /proc/pkg: "});
  }
  output_row("fair", "output_in_proc", "/proc/pkg.obj", nothing, {"tessella: error: /proc/pkg.obj: "});
  output_row("fair", "output_parent_missing", "absent/out.obj", nothing, {"@absent/out.obj", "does not exist"});
  output_row("fair", "output_is_a_folder", "taken.obj", [](const fs::path& d) { fs::create_directory(d / "taken.obj"); },
             {"@taken.obj", "folder"});
  output_row("fair", "output_extension", "out.stl", nothing, {"@out.stl", ".obj or .ply"});
  output_row("fair", "output_folder_read_only", "locked/out.obj",
             [](const fs::path& d) {
               fs::create_directory(d / "locked");
               fs::permissions(d / "locked", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::others_read |
                                                 fs::perms::others_exec);
             },
             {"@locked/out.obj", "not writable"}, true);
  return rows;
}

// Root ignores permission bits: rows about them run as `nobody` when the tests run as root.
std::string permission_prefix() {
  if (::geteuid() != 0) return "";
  static const bool nobody_can_run =
      testing::run_command("runuser -u nobody -- '" + (testing::build_dir() / "tessella").string() + "' --version")
          .exit_code == 0;
  return nobody_can_run ? "runuser -u nobody -- " : "unavailable";
}

class BadInputMatrix : public ::testing::TestWithParam<Row> {};

TEST_P(BadInputMatrix, exits_2_with_one_stderr_line_naming_the_file_and_the_problem_and_writes_nothing) {
  const Row& row = GetParam();
  const fs::path dir = testing::fresh_temp_dir("bad_input/" + row.name);
  std::string prefix;
  if (row.needs_permissions) {
    prefix = permission_prefix();
    if (prefix == "unavailable") GTEST_SKIP() << "running as root without runuser: permissions are not enforced";
  }
  if (row.make) row.make(dir);
  const FolderSnapshot before = snapshot_folder(dir);

  const std::string line = command_line(row, dir);
  const testing::CommandResult result =
      testing::run_command(prefix + "'" + (testing::build_dir() / "tessella").string() + "' " + line);
  SCOPED_TRACE("tessella " + line);
  RecordProperty("stderr", result.err.substr(0, kLongestMessage));  // for review: --gtest_output=xml
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err.substr(0, 2000);
  EXPECT_FALSE(result.err.empty() || result.err.back() != '\n');
  EXPECT_EQ(result.err.rfind("tessella: ", 0), 0u) << result.err.substr(0, 2000);
  for (const std::string& piece : row.expect) {
    const std::string wanted = piece[0] == '@' ? (dir / piece.substr(1)).string() : piece;
    EXPECT_NE(result.err.find(wanted), std::string::npos) << "no '" << wanted << "' in: " << result.err.substr(0, 2000);
  }
  EXPECT_EQ(snapshot_difference(before, snapshot_folder(dir)), "");
  if (result.err.size() > kLongestMessage)
    ADD_FAILURE() << "a " << result.err.size() << "-byte message: " << result.err.substr(0, 400) << "…";
}

INSTANTIATE_TEST_SUITE_P(Robustness, BadInputMatrix, ::testing::ValuesIn(rows()),
                         [](const ::testing::TestParamInfo<Row>& info) { return info.param.name; });

// Accepted inputs: polygons with --triangulate; isolated vertices and several components with a
// warning on stderr that names the file. Exit 0 and the output is written.
struct Accepted {
  std::string name;
  std::string command;
  std::string input;
  Make make;
  std::string extra;
  std::vector<std::string> expect;  ///< pieces of stderr; "@x" stands for ROW_FOLDER/x
};

void PrintTo(const Accepted& row, std::ostream* out) { *out << row.name; }

std::vector<Accepted> accepted_rows() {
  const std::string v = grid_obj_vertices();
  const std::string obj = grid_obj();
  struct Input {
    std::string name, file, bytes, extra;
    std::vector<std::string> expect;
  };
  const std::vector<Input> inputs = {
      {"polygons_triangulated", "quads.obj", v + "f 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\nf 5 6 9 8\n", "--triangulate",
       {}},
      {"isolated_vertex", "isolated.obj", replaced(obj, "f 1 2 5", "v 1 1 1\nf 1 2 5"), "",
       {"warning: @isolated.obj", "1 vertices used by no face are dropped"}},
      // Issue 20: a triangle soup is welded (any format), a concave polygon clipped, not fanned.
      {"obj_soup_welded", "soup.obj", grid_obj_soup(), "", {"@soup.obj: welded 15 coincident vertices"}},
      {"concave_polygon_triangulated", "concave.obj", v + "f 6 5 8 7 1 3\n", "--triangulate",
       {"warning: @concave.obj", "3 vertices used by no face are dropped"}},
      {"gltf_data_uri", "data.gltf", grid_gltf(), "", {}},
      {"two_components", "parts.obj", obj + "v 5 0 0\nv 6 0 0\nv 6 1 0\nf 10 11 12\n", "",
       {"warning: @parts.obj", "2 connected components"}},
  };
  std::vector<Accepted> rows;
  // glTF buffers in the glTF's folder, named by a relative URI (also one that climbs and returns).
  for (const std::string& uri : {std::string("buffers/grid.bin"), std::string("./buffers/../buffers/grid.bin")})
    for (const std::string& command : kMeshCommands) {
      const Make make = [uri](const fs::path& d) {
        fs::create_directory(d / "buffers");
        write_file(d / "buffers" / "grid.bin", grid_gltf_bin());
        write_file(d / "grid.gltf", grid_gltf_with_uri(uri));
      };
      rows.push_back({command + "_gltf_relative_uri" + (uri[0] == '.' ? "_dotted" : ""), command, "grid.gltf", make, "", {}});
    }
  for (const Input& input : inputs)
    for (const std::string& command : kMeshCommands)
      rows.push_back({command + "_" + input.name, command, input.file, file(input.file, input.bytes), input.extra,
                      input.expect});
  return rows;
}

class AcceptedInput : public ::testing::TestWithParam<Accepted> {};

TEST_P(AcceptedInput, exits_0_writes_the_output_and_warns_on_stderr) {
  const Accepted& row = GetParam();
  const fs::path dir = testing::fresh_temp_dir("accepted_input/" + row.name);
  row.make(dir);
  Row as_row{row.name, row.command, row.input, nullptr, row.extra, "", {}, false};
  const std::string line = command_line(as_row, dir);
  const testing::CommandResult result = testing::run_tessella(line);
  SCOPED_TRACE("tessella " + line);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err.find("error"), std::string::npos) << result.err;
  for (const std::string& piece : row.expect) {
    const std::string wanted = piece.find('@') != std::string::npos
                                   ? piece.substr(0, piece.find('@')) + (dir / piece.substr(piece.find('@') + 1)).string()
                                   : piece;
    EXPECT_NE(result.err.find(wanted), std::string::npos) << "no '" << wanted << "' in: " << result.err;
  }
  const fs::path output = dir / output_of(as_row);
  const fs::path written = row.command == "fair" ? output : output / "rationalization.json";
  EXPECT_TRUE(fs::is_regular_file(written)) << written;
  if (row.command == "run") { EXPECT_TRUE(fs::is_regular_file(output / "audit.json")); }
  EXPECT_EQ(leftover_temporaries(dir), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Robustness, AcceptedInput, ::testing::ValuesIn(accepted_rows()),
                         [](const ::testing::TestParamInfo<Accepted>& info) { return info.param.name; });

}  // namespace
}  // namespace tessella
