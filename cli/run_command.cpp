// `tessella run [INPUT] --tolerance T … -o OUT`: rationalize, then fabricate the package into OUT.
// With no INPUT it runs the built-in five-point membrane: what `make demo` shows.
#include <filesystem>
#include <memory>
#include <iostream>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/audit_lines.h"
#include "cli/commands.h"
#include "cli/fabricate_command.h"
#include "cli/rationalize_command.h"
#include "cli/repeat_share_text.h"
#include "core/errors.h"
#include "examples/examples.h"
#include "io/atomic_output.h"
#include "io/staging_registry.h"
#include "formats/write_mesh.h"

namespace tessella {
namespace {

constexpr const char* kBuiltInExample = "membrane";

// Removes a temporary path when the run ends, however it ends (on SIGINT/SIGTERM through the
// staging registry).
struct TemporaryPath {
  std::filesystem::path path;
  StagingRegistration registration;
  explicit TemporaryPath(const std::filesystem::path& p) : path(p), registration(p) {}
  ~TemporaryPath() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

struct RunOptions {
  RationalizeCommandOptions rationalize;
  FabricateOptions fabricate;
  std::string example = kBuiltInExample;
};

// The scratch folder beside the package, named and marked like its staging folder
// (.OUT.tmp-PID-TOKEN-run), that holds the example and the run folder: when a run is killed, the
// next one's StagedFolder removes it.
std::unique_ptr<TemporaryPath> make_scratch_folder(const std::string& output) {
  std::filesystem::path out(output);
  if (!out.has_filename()) out = out.parent_path();  // "pkg/"
  const std::filesystem::path parent = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  remove_stale_staging(out);
  auto scratch = std::make_unique<TemporaryPath>(staging_sibling(out, "tmp", "-run"));
  std::error_code error;
  std::filesystem::remove_all(scratch->path, error);
  if (!std::filesystem::create_directory(scratch->path, error) || error)
    throw IoError(output + ": cannot create a folder in " + parent.string() + " (" + error.message() + ")");
  mark_staging_folder(scratch->path);
  return scratch;
}

// With no INPUT: the built-in example, written into the scratch folder and named as such.
void use_built_in_example(RationalizeCommandOptions& r, const std::string& example, const std::filesystem::path& scratch) {
  const Mesh mesh = make_example(example);
  const std::filesystem::path example_file = scratch / (example + ".obj");
  write_obj(example_file.string(), mesh);
  r.input = example_file.string();
  r.input_label = "built-in example '" + example + "'";
  report(r.common, "run: built-in example '" + example + "' (" + std::to_string(mesh.F.rows()) + " triangles)");
}

void print_run(const RationalizeResult& result, const FabricateResult& package, const RunOptions& o) {
  const CommonOptions& common = o.rationalize.common;
  const std::string& output = o.fabricate.output;
  if (common.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(rationalize_summary_json(result, output));
    j["command"] = "run";
    j["audit_pass"] = package.pass;
    j["panels"] = package.package.panels.size();
    std::cout << j.dump() << '\n';
  }
  if (common.quiet) return;
  std::cerr << "run: package " << output << " — " << package.package.panels.size() << " panels, "
            << package.package.types.size() << " types (" << repeat_share_text(package.package.audit.repeat)
            << "), audit " << (package.pass ? "PASS" : "FAIL") << '\n';
  for (const std::string& line : audit_check_lines(package.package.audit, package.package.job.units))
    std::cerr << "  " << line << '\n';
  if (const int seams = package.package.run.open_seam_edges; seams > 0) std::cerr << open_seam_warning(seams) << '\n';
}

// Rationalize into the scratch folder, then fabricate the package from it; exit 0 only when both
// tolerances were met and the audit passed.
void run_whole_job(const RunOptions& o) {
  RationalizeCommandOptions r = o.rationalize;
  FabricateOptions f = o.fabricate;
  f.force = r.common.force;  // --force is one of run's common options; it applies to the package
  check_fabricate_options(f);  // before the rationalization, which may take long
  check_rationalize_command_options(r);  // and before the example is written
  if (!r.input.empty()) check_output_keeps_input(f.output, r.input);
  // Seams are cracks when they are narrower than a few joints; faces must fit the sheet.
  r.common.seam_gap_mm = 3.0 * parse_length_option("--joint", f.joint, true);
  r.check_input = [f](const LoadedInput& input) { check_input_fits_sheet(f, input.mesh, input.units, input.path); };
  const std::unique_ptr<TemporaryPath> scratch = make_scratch_folder(f.output);
  if (r.input.empty()) use_built_in_example(r, o.example, scratch->path);
  const std::filesystem::path run_folder = scratch->path / "run";
  r.output = run_folder.string();
  const RationalizeResult result = run_rationalize(r);
  if (!r.common.quiet) {
    std::cerr << rationalize_summary_line(result, f.output) << '\n';
    if (const std::string advice = rationalize_advice(result); !advice.empty()) std::cerr << advice << '\n';
  }
  f.run_folder = run_folder.string();
  f.quiet = r.common.quiet;
  const FabricateResult package = run_fabricate(f);
  print_run(result, package, o);
  command_exit_code() = (result.met_tolerance && package.pass) ? 0 : 1;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "rationalize and fabricate: the whole job (no INPUT: built-in example)");
  CLI::Option* input = command->add_option("INPUT", o->rationalize.input, "input mesh (default: the built-in membrane)");
  command->add_option("-o,--output", o->fabricate.output, "package folder to write")->required();
  command->add_option("--example", o->example, "built-in shape to run when no INPUT is given")->capture_default_str();
  command->add_flag("--fair", o->rationalize.fair, "skew-fair the input first (seed Chapter IV)");
  add_rationalize_options(*command, o->rationalize);
  add_package_flags(*command, o->fabricate);
  command->callback([o, input] {
    // An empty path given is a mistake (a script's unset variable), not a request for the example.
    if (input->count() > 0 && o->rationalize.input.empty()) throw InvalidInput("run: the INPUT path is empty");
    run_whole_job(*o);
  });
}

}  // namespace tessella
