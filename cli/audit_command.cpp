#include "cli/audit_command.h"
#include "cli/audit_lines.h"

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/errors.h"
#include "core/topology.h"
#include "fabricate/audit_joints.h"
#include "formats/read_package.h"
#include "formats/write_package_tables.h"

namespace tessella {
namespace {

void compare(std::vector<std::string>& differences, const std::string& what, double stored, double recomputed) {
  if (stored != recomputed) {
    char line[160];
    std::snprintf(line, sizeof line, "%s: stored %.17g, recomputed %.17g", what.c_str(), stored, recomputed);
    differences.emplace_back(line);
  }
}

void compare_summaries(std::vector<std::string>& d, const AuditSummary& s, const AuditSummary& r) {
  compare(d, "audit.json tolerance.absolute", s.tolerance_absolute, r.tolerance_absolute);
  compare(d, "audit.json counts.panels", s.panels, r.panels);
  compare(d, "audit.json counts.types", s.types, r.types);
  compare(d, "audit.json counts.joints", s.joints, r.joints);
  compare(d, "audit.json joint_dev.max", s.dev_max, r.dev_max);
  compare(d, "audit.json joint_dev.mean", s.dev_mean, r.dev_mean);
  compare(d, "audit.json joint_dev.rms", s.dev_rms, r.dev_rms);
  compare(d, "audit.json joint_dev.p95", s.dev_p95, r.dev_p95);
  compare(d, "audit.json gap.max_opening", s.max_opening, r.max_opening);
  compare(d, "audit.json gap.max_overlap", s.max_overlap, r.max_overlap);
  compare(d, "audit.json slip.max", s.max_slip, r.max_slip);
  compare(d, "audit.json step.max", s.max_step, r.max_step);
  compare(d, "audit.json corner_dev.max", s.corner_dev_max, r.corner_dev_max);
  compare(d, "audit.json corner_dev.mean", s.corner_dev_mean, r.corner_dev_mean);
  compare(d, "audit.json corner_dev.rms", s.corner_dev_rms, r.corner_dev_rms);
  compare(d, "audit.json violations", s.violations, r.violations);
  compare(d, "audit.json joint_width.clashes", s.clashes, r.clashes);
  compare(d, "audit.json joint_width.out_of_range", s.out_of_range, r.out_of_range);
  if (s.surface_pass != r.surface_pass)
    d.emplace_back("audit.json surface_tolerance.pass: stored " + std::string(s.surface_pass ? "true" : "false"));
  if (s.pass != r.pass) d.emplace_back("audit.json pass: stored " + std::string(s.pass ? "true" : "false"));
  if (s.worst.size() != r.worst.size()) {
    d.emplace_back("audit.json worst: " + std::to_string(s.worst.size()) + " entries, recomputed " +
                   std::to_string(r.worst.size()));
  } else {
    for (size_t i = 0; i < s.worst.size(); ++i)
      if (s.worst[i].joint_id != r.worst[i].joint_id || s.worst[i].dev != r.worst[i].dev)
        d.emplace_back("audit.json worst[" + std::to_string(i) + "]: stored " + s.worst[i].joint_id +
                       ", recomputed " + r.worst[i].joint_id);
  }
}

void compare_joints(std::vector<std::string>& d, const std::vector<Joint>& stored, const std::vector<Joint>& r) {
  if (stored.size() != r.size()) {
    d.emplace_back("joints.csv: " + std::to_string(stored.size()) + " joints, recomputed " + std::to_string(r.size()));
    return;
  }
  for (size_t j = 0; j < r.size(); ++j) {
    const Joint& s = stored[j];
    const std::string at = "joints.csv " + r[j].id;
    if (s.id != r[j].id || s.panel_a != r[j].panel_a || s.panel_b != r[j].panel_b || s.node_u != r[j].node_u ||
        s.node_v != r[j].node_v) {
      d.emplace_back(at + ": stored joint " + s.id + " joins other panels or nodes");
      continue;
    }
    compare(d, at + " length", s.length, r[j].length);
    compare(d, at + " dev_u", s.dev_u, r[j].dev_u);
    compare(d, at + " dev_v", s.dev_v, r[j].dev_v);
    compare(d, at + " dev", s.dev, r[j].dev);
    compare(d, at + " gap", s.gap, r[j].gap);
    compare(d, at + " slip", s.slip, r[j].slip);
    compare(d, at + " step", s.step, r[j].step);
    if (s.pass != r[j].pass) d.emplace_back(at + " status differs");
  }
}

void print_summary(const std::string& folder, const AuditCommandResult& result) {
  const AuditSummary& a = result.summary;
  const double mm = metres_per_unit(result.units) * 1000.0;
  char line[256];
  std::cout << "audit " << folder << ": " << (a.pass ? "PASS" : "FAIL") << '\n';
  for (const std::string& check : audit_check_lines(a, result.units)) std::cout << "  " << check << '\n';
  std::snprintf(line, sizeof line, "  tolerance        %.4g mm (%.4g %% of the %.4g %s diagonal)\n",
                a.tolerance_absolute * mm, a.tolerance_relative * 100.0, a.diagonal, unit_name(result.units).c_str());
  std::cout << line;
  std::cout << "  counts           " << a.panels << " panels, " << a.types << " types, " << a.joints << " joints\n";
  std::snprintf(line, sizeof line, "  joint deviation  max %.4g mm, mean %.4g, RMS %.4g, p95 %.4g\n", a.dev_max * mm,
                a.dev_mean * mm, a.dev_rms * mm, a.dev_p95 * mm);
  std::cout << line;
  std::snprintf(line, sizeof line,
                "  gap              max opening %.4g mm, max overlap %.4g mm; max slip %.4g mm; max step %.4g mm\n",
                a.max_opening * mm, a.max_overlap * mm, a.max_slip * mm, a.max_step * mm);
  std::cout << line;
  std::snprintf(line, sizeof line, "  corner deviation max %.4g mm, mean %.4g, RMS %.4g\n", a.corner_dev_max * mm,
                a.corner_dev_mean * mm, a.corner_dev_rms * mm);
  std::cout << line;
  std::snprintf(line, sizeof line, "  surface deviation max %.4g mm, mean %.4g\n", a.surface_dev_max * mm,
                a.surface_dev_mean * mm);
  std::cout << line;
  std::cout << "  violations       " << a.violations << '\n';
  for (size_t i = 0; i < a.worst.size() && i < 5; ++i) {
    std::snprintf(line, sizeof line, "  worst %zu          %s  %s / %s  %.4g mm\n", i + 1, a.worst[i].joint_id.c_str(),
                  a.worst[i].panel_a.c_str(), a.worst[i].panel_b.c_str(), a.worst[i].dev * mm);
    std::cout << line;
  }
  if (!result.differences.empty())
    std::cout << "  stored audit     differs from the files in " << result.differences.size()
              << " places (first: " << result.differences.front() << ")\n";
}

void print_json(const std::string& folder, const AuditCommandResult& result) {
  nlohmann::ordered_json json;
  json["package"] = folder;
  json.update(nlohmann::ordered_json::parse(audit_summary_json(result.summary, result.units)));
  json["matches_stored"] = result.differences.empty();
  json["differences"] = result.differences;
  std::cout << json.dump() << '\n';
}

}  // namespace

AuditCommandResult run_audit(const AuditCommandOptions& options) {
  if (options.package_folder.empty()) throw InvalidInput("audit: give a package folder");
  const PackageFolder folder = read_package(options.package_folder);
  const Package& package = folder.package;
  const Mesh& surface = package.panelization.surface;
  const double diagonal = folder.run.input_diagonal > 0 ? folder.run.input_diagonal : bounding_box_diagonal(surface);
  const Tolerance tolerance = options.tolerance.empty()
                                  ? Tolerance{.value = package.audit.tolerance_absolute, .is_relative = false}
                                  : parse_tolerance(options.tolerance, folder.run.units);
  const Topology topology = build_topology(surface);
  JointAudit audit = audit_joints(surface, topology, package.panels,
                                  {.tolerance = tolerance,
                                   .diagonal = diagonal,
                                   .surface_dev_max = std::max(folder.run.surface_dev_max, folder.run.boundary_dev_max),
                                   .surface_dev_mean = folder.run.surface_dev_mean,
                                   .joint_width = package.audit.joint_width,
                                   .joint_min = package.audit.joint_min,
                                   .joint_max = package.audit.joint_max,
                                   .surface_tolerance = package.audit.surface_tolerance});
  AuditCommandResult result;
  result.units = folder.run.units;
  result.summary = std::move(audit.summary);
  result.joints = std::move(audit.joints);
  compare_joints(result.differences, package.joints, result.joints);
  if (options.tolerance.empty()) compare_summaries(result.differences, package.audit, result.summary);
  return result;
}

void add_audit_command(CLI::App& app) {
  auto options = std::make_shared<AuditCommandOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("audit", "recheck a package's joints from its files; exit 1 on a violation");
  command->add_option("PKG", options->package_folder, "package folder written by fabricate")->required();
  command->add_option("--tolerance", options->tolerance, "ε to check against (default: the package's)");
  command->add_flag("--json", *json, "print the summary as one JSON object on stdout");
  command->callback([options, json] {
    const AuditCommandResult result = run_audit(*options);
    if (*json)
      print_json(options->package_folder, result);
    else
      print_summary(options->package_folder, result);
    command_exit_code() = result.summary.pass ? 0 : 1;
  });
}

}  // namespace tessella
