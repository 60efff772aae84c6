#include "cli/audit_lines.h"

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/repeat_share_text.h"
#include "package/audit_package.h"
#include "package/audit_json.h"

namespace tessella {
namespace {

void print_summary(const std::string& folder, const PackageAudit& result) {
  const AuditSummary& a = result.summary;
  const double mm = metres_per_unit(result.units) * 1000.0;
  char line[256];
  std::cout << "audit " << folder << ": " << (a.pass && result.differences.empty() ? "PASS" : "FAIL") << '\n';
  for (const std::string& check : audit_check_lines(a, result.units)) std::cout << "  " << check << '\n';
  std::snprintf(line, sizeof line, "  tolerance        %.4g mm (%.4g %% of the %.4g %s diagonal)\n",
                a.tolerance_absolute * mm, a.tolerance_relative * 100.0, a.diagonal, unit_name(result.units).c_str());
  std::cout << line;
  std::cout << "  counts           " << a.panels << " panels, " << a.types << " types, " << a.joints << " joints\n";
  std::cout << "  repetition       " << repeat_share_text(a.repeat) << '\n';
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
  if (result.differences.empty()) {
    std::cout << "  files            " << result.files_compared
              << " files rebuilt from surface.obj, panels.csv, types.csv and fabrication.json: all agree\n";
    return;
  }
  std::cout << "  files            " << result.differences.size() << " differences from the rebuild:\n";
  // Every line: compare_folder_files caps the lines of each file, so every differing file is named.
  for (const std::string& difference : result.differences) std::cout << "    " << difference << '\n';
}

void print_json(const std::string& folder, const PackageAudit& result) {
  nlohmann::ordered_json json;
  json["package"] = folder;
  json.update(nlohmann::ordered_json::parse(audit_json_text(result.summary, result.units, std::nullopt, -1)));
  json["matches_stored"] = result.differences.empty();
  json["files_compared"] = result.files_compared;
  json["differences"] = result.differences;
  std::cout << json.dump() << '\n';
}

}  // namespace

void add_audit_command(CLI::App& app) {
  auto options = std::make_shared<AuditPackageOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("audit", "rebuild a package from its run files and recorded options and compare every file; exit 1 on a violation or any difference");
  command->add_option("PKG", options->package_folder, "package folder written by fabricate")->required();
  command->add_option("--tolerance", options->tolerance, "ε to check against (default: the package's)");
  command->add_flag("--json", *json, "print the summary as one JSON object on stdout");
  command->callback([options, json] {
    const PackageAudit result = audit_package(*options);
    if (*json)
      print_json(options->package_folder, result);
    else
      print_summary(options->package_folder, result);
    command_exit_code() = result.summary.pass && result.differences.empty() ? 0 : 1;
  });
}

}  // namespace tessella
