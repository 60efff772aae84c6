#include "package/sweep_grid.h"

#include <charconv>
#include <cstdio>
#include <functional>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/units.h"
#include "package/setting_ranges.h"

namespace tessella {
namespace {

// The items of a flag's list, refused when the list or an item is empty ("3mm,,4mm").
std::vector<std::string> list_items(const std::string& flag, const std::string& text) {
  std::vector<std::string> items;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (item.empty()) throw InvalidInput(flag + " '" + text + "': an empty value in the list");
    items.push_back(item);
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

// What a value means, for finding one given twice: "3mm" and "0.003m" are the same ε.
using ValueKey = std::pair<double, int>;

// Parses each item with `key_of` (which throws for a bad value) and refuses a repeat.
SweepAxis parsed_axis(const std::string& flag, const std::string& text,
                      const std::function<ValueKey(const std::string&)>& key_of) {
  SweepAxis axis{flag, list_items(flag, text)};
  std::vector<ValueKey> seen;
  for (const std::string& value : axis.values) {
    const ValueKey key = key_of(value);
    for (size_t i = 0; i < seen.size(); ++i)
      if (seen[i] == key)
        throw InvalidInput(flag + " '" + text + "': " + value + " is " + axis.values[i] +
                           " again (each value once, or the sweep runs a variant twice)");
    seen.push_back(key);
  }
  return axis;
}

ValueKey tolerance_key(const std::string& flag, const std::string& value, LengthUnit units) {
  const Tolerance t = parse_tolerance_option(flag, value, units);
  return {t.value, t.is_relative ? 1 : 0};
}

ValueKey surface_key(const std::string& value, LengthUnit units) {
  const Tolerance t = parse_surface_tolerance(value, units);
  return {t.value, t.is_relative ? 1 : 0};
}

ValueKey remesh_key(const std::string& value, LengthUnit units) {
  if (value == "architect") return {0.0, 2};
  if (value == "mean") return {0.0, 3};
  return tolerance_key("--remesh", value, units);
}

ValueKey types_key(const std::string& value) {
  int count = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), count);
  if (error != std::errc() || end != value.data() + value.size() || !within(rationalize_range::types, count))
    throw InvalidInput("--types '" + value + "' must be a whole number of at least " +
                       std::to_string(rationalize_range::types.min));
  return {static_cast<double>(count), 0};
}

// The swept axes of `spec` in their fixed order, each checked.
std::vector<SweepAxis> swept_axes(const SweepSpec& spec, LengthUnit units) {
  std::vector<SweepAxis> axes;
  if (!spec.tolerance.empty())
    axes.push_back(parsed_axis("--tolerance", spec.tolerance,
                               [units](const std::string& v) { return tolerance_key("--tolerance", v, units); }));
  if (!spec.surface_tolerance.empty())
    axes.push_back(parsed_axis("--surface-tolerance", spec.surface_tolerance,
                               [units](const std::string& v) { return surface_key(v, units); }));
  if (!spec.remesh.empty())
    axes.push_back(parsed_axis("--remesh", spec.remesh, [units](const std::string& v) { return remesh_key(v, units); }));
  if (!spec.types.empty()) {
    if (spec.base.mode != "fixed")
      throw InvalidInput("--types '" + spec.types + "': a list of class counts needs --mode fixed");
    axes.push_back(parsed_axis("--types", spec.types, types_key));
  }
  if (!spec.joint.empty())
    axes.push_back(parsed_axis("--joint", spec.joint, [](const std::string& v) -> ValueKey {
      return {parse_length_option("--joint", v, false), 0};
    }));
  return axes;
}

// `settings` with the axis `flag` at `value`.
void apply_axis_value(const std::string& flag, const std::string& value, SweepVariant& variant) {
  RationalizeSettings& s = variant.settings;
  if (flag == "--tolerance") s.tolerance = value;
  if (flag == "--surface-tolerance") s.surface_tolerance = value;
  if (flag == "--remesh") s.remesh = value == "architect" ? "" : value;
  if (flag == "--types") s.types = std::stoi(value);
  if (flag == "--joint") variant.joint = value;
}

std::string variant_name(int index, int count) {
  const int digits = std::max(2, static_cast<int>(std::to_string(count).size()));
  char name[32];
  std::snprintf(name, sizeof name, "variant-%0*d", digits, index + 1);
  return name;
}

}  // namespace

SweepGrid sweep_grid(const SweepSpec& spec, int max_variants) {
  if (spec.input.empty()) throw InvalidInput("sweep: give an input mesh");
  const LengthUnit units = parse_length_unit(spec.load.units);
  check_rationalize_settings(spec.base);
  parse_tolerance_option("--tolerance", spec.base.tolerance, units);
  if (spec.base.surface_tolerance.find(',') != std::string::npos)
    throw InvalidInput("--surface-tolerance '" + spec.base.surface_tolerance +
                       "': a sweep's list is an axis of the grid, not a setting of one run");
  parse_surface_tolerance(spec.base.surface_tolerance, units);
  SweepGrid grid{spec, swept_axes(spec, units), {}};
  long long count = 1;
  for (const SweepAxis& axis : grid.axes) count *= static_cast<long long>(axis.values.size());
  if (count > max_variants)
    throw InvalidInput("sweep: the grid has " + std::to_string(count) + " variants, more than " +
                       std::to_string(max_variants) + "; sweep fewer values");
  for (int index = 0; index < count; ++index) {
    SweepVariant variant{index, variant_name(index, static_cast<int>(count)), {}, spec.base, ""};
    long long stride = count;
    for (const SweepAxis& axis : grid.axes) {
      stride /= static_cast<long long>(axis.values.size());
      const std::string& value = axis.values[(index / stride) % static_cast<long long>(axis.values.size())];
      variant.values.push_back(value);
      apply_axis_value(axis.flag, value, variant);
    }
    grid.variants.push_back(std::move(variant));
  }
  return grid;
}

std::string sweep_spec_json(const SweepSpec& spec) {
  const RationalizeSettings& b = spec.base;
  nlohmann::ordered_json settings = nlohmann::ordered_json::parse(rationalize_options_json(b, spec.load.units));
  settings.erase("command");
  settings.erase("units");
  settings["compare_layouts"] = b.compare_layouts;
  settings["remesh"] = b.remesh;
  settings["remesh_direction_deg"] = b.remesh_direction ? nlohmann::ordered_json(*b.remesh_direction) : nullptr;
  const nlohmann::ordered_json j = {
      {"input", spec.input},
      {"load", {{"units", spec.load.units}, {"triangulate", spec.load.triangulate}, {"weld", spec.load.weld},
                {"seam_gap_mm", spec.load.seam_gap_mm}, {"max_faces", spec.load.max_faces}}},
      {"settings", settings},
      {"axes", {{"tolerance", spec.tolerance}, {"surface_tolerance", spec.surface_tolerance},
                {"remesh", spec.remesh}, {"types", spec.types}, {"joint", spec.joint}}}};
  return j.dump();
}

SweepSpec sweep_spec_from_json(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    SweepSpec spec;
    spec.input = j.at("input").get<std::string>();
    const nlohmann::json& load = j.at("load");
    spec.load = {load.at("units").get<std::string>(), load.at("triangulate").get<bool>(),
                 load.at("weld").get<std::string>(), load.at("seam_gap_mm").get<double>(),
                 load.at("max_faces").get<long long>()};
    const nlohmann::json& s = j.at("settings");
    RationalizeSettings& b = spec.base;
    b.tolerance = s.at("tolerance").get<std::string>();
    b.mode = s.at("mode").get<std::string>();
    b.types = s.at("types").get<int>();
    b.max_types = s.at("max_types").get<int>();
    b.min_types = s.at("min_types").get<bool>();
    b.no_merge = !s.at("merge_types").get<bool>();
    b.merge_budget = s.at("merge_budget").get<double>();
    b.no_design_classes = !s.at("design_classes").get<bool>();
    b.no_mirror = !s.at("allow_mirror").get<bool>();
    b.custom_share = s.at("custom_share").get<double>();
    b.fairness = s.at("fairness").get<double>();
    b.alpha = s.at("alpha").get<double>();
    b.beta = s.at("beta").get<double>();
    b.max_iterations = s.at("max_iterations").get<int>();
    b.stall_iterations = s.at("stall_iterations").get<int>();
    b.weights = s.at("weights").get<std::string>();
    b.fair = s.at("fair").get<bool>();
    b.surface_tolerance = s.at("surface_tolerance").get<std::string>();
    b.crease_angle = s.at("crease_angle_deg").get<double>();
    b.accel = s.at("accelerate").get<bool>();
    b.compare_layouts = s.at("compare_layouts").get<bool>();
    b.remesh = s.at("remesh").get<std::string>();
    if (!s.at("remesh_direction_deg").is_null()) b.remesh_direction = s.at("remesh_direction_deg").get<double>();
    const nlohmann::json& axes = j.at("axes");
    spec.tolerance = axes.at("tolerance").get<std::string>();
    spec.surface_tolerance = axes.at("surface_tolerance").get<std::string>();
    spec.remesh = axes.at("remesh").get<std::string>();
    spec.types = axes.at("types").get<std::string>();
    spec.joint = axes.at("joint").get<std::string>();
    return spec;
  } catch (const nlohmann::json::exception& error) {
    throw InvalidInput(std::string("sweep spec: ") + error.what());
  }
}

}  // namespace tessella
