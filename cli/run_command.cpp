// `tessella run [INPUT] --tolerance T … -o OUT`: rationalize, then fabricate the package into OUT.
// With no INPUT it runs the built-in five-point membrane: what `make demo` shows.
#include <filesystem>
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

}  // namespace

void add_run_command(CLI::App& app) {
  struct Options {
    RationalizeCommandOptions rationalize;
    FabricateOptions fabricate;
    std::string example = kBuiltInExample;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("run", "rationalize and fabricate: the whole job (no INPUT: built-in example)");
  CLI::Option* input = command->add_option("INPUT", o->rationalize.input, "input mesh (default: the built-in membrane)");
  command->add_option("-o,--output", o->fabricate.output, "package folder to write")->required();
  command->add_option("--example", o->example, "built-in shape to run when no INPUT is given")->capture_default_str();
  command->add_flag("--fair", o->rationalize.fair, "skew-fair the input first (seed Chapter IV)");
  add_rationalize_options(*command, o->rationalize);
  command->add_option("--joint", o->fabricate.joint, "joint width")->capture_default_str();
  command->add_option("--joint-min", o->fabricate.joint_min, "least glass-to-glass joint width allowed (default: half --joint)");
  command->add_option("--joint-max", o->fabricate.joint_max, "largest glass-to-glass joint width allowed (default: 1.5 × --joint)");
  command->add_option("--kerf", o->fabricate.kerf, "kerf / cutting allowance")->capture_default_str();
  command->add_option("--sheet", o->fabricate.sheet, "stock sheet WxH")->capture_default_str();
  command->add_option("--project", o->fabricate.project, "project name for title blocks")->capture_default_str();
  command->add_option("--glass-thickness", o->fabricate.glass_thickness, "for panel weights")->capture_default_str();
  command->add_option("--dxf-version", o->fabricate.dxf_version, "r2000 or r12")
      ->capture_default_str()
      ->check(CLI::IsMember({"r2000", "r12"}));
  command->add_flag("--gpu-instancing", o->fabricate.gpu_instancing, "EXT_mesh_gpu_instancing in assembly.glb");
  command->add_flag("--ifc,!--no-ifc", o->fabricate.ifc, "write assembly.ifc (IFC4; default on)");
  command->add_option("--member-section", o->fabricate.member_section, "member WIDTHxDEPTH in assembly.ifc")
      ->capture_default_str();
  add_drawing_set_flags(*command, o->fabricate);
  command->add_option("--member-tolerance", o->fabricate.member_tolerance, "member length grouping")->capture_default_str();
  command->callback([o, input] {
    // An empty path given is a mistake (a script's unset variable), not a request for the example.
    if (input->count() > 0 && o->rationalize.input.empty()) throw InvalidInput("run: the INPUT path is empty");
    RationalizeCommandOptions r = o->rationalize;
    FabricateOptions f = o->fabricate;
    check_fabricate_options(f);  // before the rationalization, which may take long
    if (!r.input.empty()) check_output_keeps_input(f.output, r.input);
    // Seams are cracks when they are narrower than a few joints; faces must fit the sheet.
    r.common.seam_gap_mm = 3.0 * parse_length_option("--joint", f.joint, true);
    r.check_input = [f](const LoadedInput& input) {
      check_input_fits_sheet(f, input.mesh, input.units, input.path);
    };
    std::filesystem::path out(f.output);
    if (!out.has_filename()) out = out.parent_path();  // "pkg/"
    const std::filesystem::path parent = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");

    // The example and the run folder go to one scratch folder named like the package's staging
    // folder (.OUT.tmp-PID-run): when a run is killed, the next one's StagedFolder removes it.
    remove_stale_staging(out);
    TemporaryPath scratch(parent / ("." + out.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-run"));
    std::error_code error;
    std::filesystem::remove_all(scratch.path, error);
    if (!std::filesystem::create_directory(scratch.path, error) || error)
      throw IoError(f.output + ": cannot create a folder in " + parent.string() + " (" + error.message() + ")");
    if (r.input.empty()) {
      const Mesh mesh = make_example(o->example);
      const std::filesystem::path example_file = scratch.path / (o->example + ".obj");
      write_obj(example_file.string(), mesh);
      r.input = example_file.string();
      r.input_label = "built-in example '" + o->example + "'";
      report(r.common, "run: built-in example '" + o->example + "' (" + std::to_string(mesh.F.rows()) + " triangles)");
    }
    const std::filesystem::path run_folder = scratch.path / "run";
    r.output = run_folder.string();
    const RationalizeResult result = run_rationalize(r);
    if (!r.common.quiet) {
      std::cerr << rationalize_summary_line(result, f.output) << '\n';
      if (const std::string advice = rationalize_advice(result); !advice.empty()) std::cerr << advice << '\n';
    }

    f.run_folder = run_folder.string();
    f.quiet = r.common.quiet;
    const FabricateResult package = run_fabricate(f);
    if (r.common.json) {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(rationalize_summary_json(result, f.output));
      j["command"] = "run";
      j["audit_pass"] = package.pass;
      j["panels"] = package.package.panels.size();
      std::cout << j.dump() << '\n';
    }
    if (!r.common.quiet) {
      std::cerr << "run: package " << f.output << " — " << package.package.panels.size() << " panels, "
                << package.package.types.size() << " types (" << repeat_share_text(package.package.audit.repeat)
                << "), audit " << (package.pass ? "PASS" : "FAIL") << '\n';
      for (const std::string& line : audit_check_lines(package.package.audit, package.package.job.units))
        std::cerr << "  " << line << '\n';
      if (package.open_seam_edges > 0) std::cerr << open_seam_warning(package.open_seam_edges) << '\n';
    }
    command_exit_code() = (result.met_tolerance && package.pass) ? 0 : 1;
  });
}

}  // namespace tessella
