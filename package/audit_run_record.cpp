#include "package/audit_run_record.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/shown_number.h"
#include "core/units.h"
#include "package/rationalize_settings.h"

namespace tessella {
namespace {

constexpr const char* kRecord = "rationalization.json";

// The same length computed along two paths differs by rounding only, which grows with the
// coordinates' size, not the figure's.
double length_tolerance(const Package& package) {
  const Eigen::MatrixXd& V = package.panelization.surface.V;
  const double largest = V.size() > 0 ? V.cwiseAbs().maxCoeff() : 0.0;
  const double ulp = std::nextafter(largest, std::numeric_limits<double>::infinity()) - largest;
  return 1e-9 + 64.0 * ulp;
}

std::string number(double value) { return shown_number(value, 17); }

struct Checker {
  std::vector<std::string>& lines;
  double tolerance;
  void agree(const std::string& field, double stored, double derived, const std::string& from) const {
    if (!(std::abs(stored - derived) <= tolerance))
      lines.push_back(std::string(kRecord) + " " + field + ": stored " + number(stored) + ", " + from + " " +
                      number(derived));
  }
  void holds(bool condition, const std::string& line) const {
    if (!condition) lines.push_back(std::string(kRecord) + " " + line);
  }
};

void check_verdicts(const Checker& c, const RunRecord& run) {
  const double eps = run.tolerance.absolute(run.input_diagonal);
  if (run.met_joint_tolerance)
    c.holds(run.max_joint_dev <= eps + c.tolerance, "status.met_joint_tolerance: true, but status.max_joint_dev " +
                                                        number(run.max_joint_dev) + " exceeds ε " + number(eps));
  else
    c.holds(run.max_joint_dev >= eps - c.tolerance, "status.met_joint_tolerance: false, but status.max_joint_dev " +
                                                        number(run.max_joint_dev) + " is within ε " + number(eps));
  const double surface = std::max(run.surface_dev_max, run.boundary_dev_max);
  if (run.met_surface_tolerance && run.surface_tolerance.value > 0) {
    const double bound = run.surface_tolerance.absolute(run.input_diagonal);
    c.holds(surface <= bound + c.tolerance, "status.met_surface_tolerance: true, but the surface deviation " +
                                                number(surface) + " exceeds the surface tolerance " + number(bound));
  }
  c.holds(run.met_tolerance == (run.met_joint_tolerance && run.met_surface_tolerance),
          "status.met_tolerance: " + std::string(run.met_tolerance ? "true" : "false") +
              " contradicts met_joint_tolerance and met_surface_tolerance");
  c.holds(run.iterations >= run.result_iteration, "status.result_iteration: " + std::to_string(run.result_iteration) +
                                                      " is past status.iterations " + std::to_string(run.iterations));
  if (!run.history.empty())
    c.holds(run.history.back().iteration == run.iterations,
            "status.iterations: " + std::to_string(run.iterations) + ", but the history ends at iteration " +
                std::to_string(run.history.back().iteration));
}

void check_surface_and_history(const Checker& c, const Package& package) {
  const RunRecord& run = package.run;
  if (!run.vertex_surface_dev.empty()) {
    const double nodes = *std::max_element(run.vertex_surface_dev.begin(), run.vertex_surface_dev.end());
    c.holds(nodes <= std::max(run.surface_dev_max, run.boundary_dev_max) + c.tolerance,
            "surface_dev.max: " + number(std::max(run.surface_dev_max, run.boundary_dev_max)) +
                " is below surface_dev.csv's largest vertex deviation " + number(nodes));
  }
  for (const IterationRecord& entry : run.history) {
    if (entry.iteration != run.result_iteration) continue;
    c.agree("status.max_joint_dev", run.max_joint_dev, entry.max_joint_dev, "its kept iteration gives");
    c.agree("status.mean_joint_dev", run.mean_joint_dev, entry.mean_joint_dev, "its kept iteration gives");
    c.holds(entry.types == static_cast<int>(package.types.size()),
            "history: the kept iteration has " + std::to_string(entry.types) + " types, the package " +
                std::to_string(package.types.size()));
  }
}

// The options as the command was given them must parse to the values the record holds.
void check_options(const Checker& c, const Package& package) {
  const RunRecord& run = package.run;
  const nlohmann::json options = nlohmann::json::parse(run.options_json, nullptr, false);
  if (!options.is_object()) return;  // the reader has refused what is not an object
  const auto text = [&](const char* key) { return options.contains(key) && options[key].is_string(); };
  const auto count = [&](const char* key) { return options.contains(key) && options[key].is_number_integer() ? options[key].get<long long>() : 0LL; };
  if (text("units")) c.holds(options["units"] == unit_name(run.units), "options.units: not input.units");
  try {
    if (text("tolerance")) {
      const Tolerance t = parse_tolerance(options["tolerance"].get<std::string>(), run.units);
      c.holds(t.is_relative == run.tolerance.is_relative && t.value == run.tolerance.value,
              "options.tolerance: " + options["tolerance"].get<std::string>() + " is not tolerance.value");
    }
    const std::string surface = text("surface_tolerance") ? options["surface_tolerance"].get<std::string>() : "";
    if (!surface.empty() && surface.find(',') == std::string::npos) {
      const Tolerance t = parse_surface_tolerance(surface, run.units);
      c.holds(t.is_relative == run.surface_tolerance.is_relative && t.value == run.surface_tolerance.value,
              "options.surface_tolerance: " + surface + " is not surface_tolerance");
    }
  } catch (const InvalidInput& error) {
    c.holds(false, std::string("options: ") + error.what());
  }
  // 0 asks for the default cap, a quarter of the panels and at least 64 (and the starting --types).
  if (run.max_types > 0 && !run.layout && options.contains("max_types") && options.value("command", "") == "rationalize") {
    const long long expected =
        count("max_types") > 0 ? count("max_types") : std::max({64LL, run.input_faces / 4LL, count("types")});
    c.holds(expected == run.max_types, "status.max_types: " + std::to_string(run.max_types) + ", but the options give " +
                                           std::to_string(expected));
  }
  if (count("max_iterations") > 0 && run.max_iterations > 0)
    c.holds(count("max_iterations") == run.max_iterations, "options.max_iterations: not status.max_iterations");
  if (options.contains("allow_mirror") && options["allow_mirror"] == false)
    c.holds(std::none_of(package.panels.begin(), package.panels.end(), [](const Panel& p) { return p.is_back; }),
            "options.allow_mirror: false, but panels are turned over");
}

}  // namespace

std::vector<std::string> check_run_record(const Package& package) {
  std::vector<std::string> lines;
  const Checker c{lines, length_tolerance(package)};
  const RunRecord& run = package.run;
  c.agree("status.max_joint_dev", run.max_joint_dev, package.audit.dev_max, "the panels give");
  c.agree("status.mean_joint_dev", run.mean_joint_dev, package.audit.dev_mean, "the panels give");
  check_verdicts(c, run);
  check_surface_and_history(c, package);
  check_options(c, package);
  return lines;
}

}  // namespace tessella
