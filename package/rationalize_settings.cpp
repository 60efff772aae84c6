#include "package/rationalize_settings.h"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/shown_number.h"
#include "package/setting_ranges.h"

namespace tessella {

namespace {

void check_range(const char* flag, double value, const NumberRange& range) {
  if (!within(range, value)) throw InvalidInput(std::string(flag) + " " + shown_number(value) + " must be " + range_text(range));
}

void check_count(const char* flag, long long value, const CountRange& range) {
  if (!within(range, value)) throw InvalidInput(std::string(flag) + " " + std::to_string(value) + " must be " + range_text(range));
}

}  // namespace

void check_rationalize_settings(const RationalizeSettings& s) {
  namespace range = rationalize_range;
  if (s.mode != "incremental" && s.mode != "fixed")
    throw InvalidInput("--mode '" + s.mode + "' must be incremental or fixed");
  if (s.weights != "uniform" && s.weights != "cotangent")
    throw InvalidInput("--weights '" + s.weights + "' must be uniform or cotangent");
  check_count("--types", s.types, range::types);
  if (s.max_types != 0) check_count("--max-types", s.max_types, range::max_types);
  check_count("--max-iterations", s.max_iterations, range::max_iterations);
  check_count("--stall-iterations", s.stall_iterations, range::stall_iterations);
  check_range("--merge-budget", s.merge_budget, range::merge_budget);
  check_range("--custom-share", s.custom_share, range::custom_share);
  check_range("--fairness", s.fairness, range::fairness);
  check_range("--alpha", s.alpha, range::proximity_weight);
  check_range("--beta", s.beta, range::proximity_weight);
  check_range("--crease-angle", s.crease_angle, range::crease_angle);
  if (s.remesh_direction) check_range("--remesh-direction", *s.remesh_direction, range::remesh_direction);
}

Tolerance parse_surface_tolerance(const std::string& text, LengthUnit units) {
  if (text == "none") return {0.0, false};
  try {
    return parse_tolerance(text, units);
  } catch (const InvalidInput& error) {
    throw InvalidInput("--surface-tolerance '" + text + "': " + error.what() + " (or give none)");
  }
}

std::vector<Tolerance> parse_surface_tolerances(const std::string& text, LengthUnit units) {
  std::vector<Tolerance> bounds;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    if (item == "none") {
      bounds.push_back({0.0, false});
    } else {
      try {
        bounds.push_back(parse_tolerance_option("--surface-tolerance", item, units));
      } catch (const InvalidInput& error) {
        throw InvalidInput(std::string(error.what()) + " (or give none)");
      }
    }
    begin = comma + 1;
  }
  return bounds;
}

RationalizeOptions rationalize_options(const RationalizeSettings& s, const Tolerance& tolerance, int face_count,
                                       const std::string& input) {
  if (s.types > face_count)
    throw InvalidInput(input + ": --types " + std::to_string(s.types) + " must not exceed the face count " +
                       std::to_string(face_count));
  if (s.mode == "incremental" && s.max_types > 0 && s.max_types < s.types)
    throw InvalidInput("--max-types " + std::to_string(s.max_types) + " is below --types " + std::to_string(s.types));
  RationalizeOptions r;
  r.tolerance = tolerance;
  r.mode = s.mode == "fixed" ? RationalizeMode::fixed : RationalizeMode::incremental;
  r.types = s.types;
  r.max_types = s.mode == "fixed" ? std::max(s.types, s.max_types) : s.max_types;
  r.allow_mirror = !s.no_mirror;
  r.fairness = s.fairness;
  r.alpha = s.alpha;
  r.beta = s.beta;
  r.gradient_weights = s.weights == "cotangent" ? GradientWeights::cotangent : GradientWeights::uniform;
  r.max_iterations = s.max_iterations;
  r.stall_iterations = s.stall_iterations;
  r.custom_share = s.custom_share;
  r.minimize_types = s.min_types;
  r.merge_types = !s.no_merge;
  r.start_from_design_classes = !s.no_design_classes;
  r.merge_budget = s.merge_budget;
  r.accelerate = s.accel;
  r.crease_angle_deg = s.crease_angle;
  // A cap above the face count caps nothing; the default is above it for small meshes.
  if (s.max_types == 0) r.max_types = std::max({64, face_count / 4, s.types});
  r.max_types = std::min(r.max_types, face_count);
  return r;
}

std::string rationalize_options_json(const RationalizeSettings& o, const std::string& units) {
  nlohmann::ordered_json j = {{"command", "rationalize"}, {"tolerance", o.tolerance},   {"mode", o.mode},
                              {"types", o.types},          {"max_types", o.max_types},   {"min_types", o.min_types},
                              {"merge_types", !o.no_merge}, {"merge_budget", o.merge_budget},
                              {"design_classes", !o.no_design_classes},
                              {"allow_mirror", !o.no_mirror}, {"custom_share", o.custom_share},
                              {"fairness", o.fairness},    {"alpha", o.alpha},           {"beta", o.beta},
                              {"max_iterations", o.max_iterations}, {"stall_iterations", o.stall_iterations}, {"weights", o.weights}, {"fair", o.fair},
                              {"surface_tolerance", o.surface_tolerance}, {"crease_angle_deg", o.crease_angle}, {"accelerate", o.accel},
                              {"units", units}};
  if (!o.remesh.empty()) {  // only then: the architect's runs keep their bytes
    j["remesh"] = o.remesh;
    j["remesh_direction_deg"] = o.remesh_direction ? nlohmann::ordered_json(*o.remesh_direction) : nlohmann::ordered_json(nullptr);
  }
  return j.dump();
}

RunRecord rationalize_run_info(RunRecord info, const RationalizeResult& result, const Tolerance& surface_tolerance,
                             std::vector<SweepRecord> sweep) {
  for (const IterationStats& s : result.history)
    info.history.push_back({s.iteration, s.types, s.max_joint_dev, s.mean_joint_dev, s.energy, s.seconds});
  static_cast<RunFigures&>(info) = result;
  info.surface_tolerance = surface_tolerance;
  // With a skew-faired start the deviation is measured to it, projected onto the input (on_surface).
  info.vertex_surface_dev = result.vertex_surface_dev;
  info.sweep = std::move(sweep);
  return info;
}

}  // namespace tessella
