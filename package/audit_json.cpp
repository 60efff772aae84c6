#include "package/audit_json.h"

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "package/internal/json_fields.h"

// audit.json by one field table (package/internal/json_fields.h): the writer and the reader walk
// the same sections. Figures that follow from the others (the joint widths' extremes, the checks,
// the units) are written for readers and never read back.

namespace tessella {
namespace {

using Json = nlohmann::ordered_json;
using internal::Derived;
using internal::FieldReader;
using internal::FieldWriter;
using internal::JsonReader;
using internal::Presence;
using internal::ZeroAsNull;

constexpr auto required = Presence::required;
constexpr auto optional = Presence::optional;

// Each section of audit.json, in the file's order; `units` is only written.
template <class Audit, class Visit>  // Audit: AuditSummary or const AuditSummary
void visit_tolerance(Audit& a, LengthUnit units, Visit&& visit) {
  visit("absolute", a.tolerance_absolute, required);
  visit("relative", a.tolerance_relative, required);
  visit("units", Derived{unit_name(units)}, required);
}

template <class Audit, class Visit>
void visit_counts(Audit& a, Visit&& visit) {
  visit("panels", a.panels, required);
  visit("types", a.types, required);
  visit("joints", a.joints, required);
  // Packages written before the repeat figures (issue 27) lack them.
  visit("types_repeated", a.repeat.types_repeated, optional);
  visit("unique_panels", a.repeat.unique_panels, optional);
  visit("repeat_share", a.repeat.repeat_share, optional);
}

template <class Audit, class Visit>
void visit_joint_dev(Audit& a, Visit&& visit) {
  visit("max", a.dev_max, required);
  visit("mean", a.dev_mean, required);
  visit("rms", a.dev_rms, required);
  visit("p95", a.dev_p95, required);
}

template <class Audit, class Visit>
void visit_corner_dev(Audit& a, Visit&& visit) {
  visit("max", a.corner_dev_max, required);
  visit("mean", a.corner_dev_mean, required);
  visit("rms", a.corner_dev_rms, required);
}

template <class Audit, class Visit>
void visit_surface_tolerance(Audit& a, Visit&& visit) {
  visit("absolute", ZeroAsNull{const_cast<double&>(a.surface_tolerance)}, optional);
  visit("pass", a.surface_pass, optional);
}

template <class Audit, class Visit>
void visit_joint_width(Audit& a, Visit&& visit) {
  visit("nominal", a.joint_width, required);
  visit("min", a.joint_min, required);
  visit("max", a.joint_max, required);
  visit("narrowest", Derived{a.joint_width - a.max_overlap}, required);
  visit("widest", Derived{a.joint_width + a.max_opening}, required);
  visit("clashes", a.clashes, required);
  visit("out_of_range", a.out_of_range, required);
}

// The sections and top-level figures in the file's order: visit_section(name, fields, presence)
// for an object, visit(key, member, presence) for a top-level figure.
template <class Audit, class Section, class Visit>
void visit_audit(Audit& a, LengthUnit units, Section&& section, Visit&& visit) {
  section("tolerance", [&](auto&& v) { visit_tolerance(a, units, v); }, required);
  section("counts", [&](auto&& v) { visit_counts(a, v); }, required);
  section("joint_dev", [&](auto&& v) { visit_joint_dev(a, v); }, required);
  section("gap", [&](auto&& v) {
    v("max_opening", a.max_opening, required);
    v("max_overlap", a.max_overlap, required);
  }, required);
  section("slip", [&](auto&& v) { v("max", a.max_slip, required); }, required);
  section("step", [&](auto&& v) { v("max", a.max_step, required); }, required);
  section("corner_dev", [&](auto&& v) { visit_corner_dev(a, v); }, required);
  section("surface_dev", [&](auto&& v) {
    v("max", a.surface_dev_max, required);
    v("mean", a.surface_dev_mean, required);
  }, required);
  // Packages written before the physical checks lack these two: none stated.
  section("surface_tolerance", [&](auto&& v) { visit_surface_tolerance(a, v); }, optional);
  section("joint_width", [&](auto&& v) { visit_joint_width(a, v); }, optional);
  visit("violations", a.violations, required);
  // One verdict per check, so that a reader sees which one failed (derived: never read back).
  section("checks", [&](auto&& v) {
    v("joint_tolerance", Derived{a.violations == 0}, required);
    v("surface_tolerance", Derived{a.surface_pass}, required);
    v("joint_clash", Derived{a.clashes == 0}, required);
    v("joint_range", Derived{a.out_of_range == 0}, required);
  }, optional);
  visit("pass", a.pass, required);
}

template <class Ref, class Visit>  // Ref: JointRef or const JointRef
void visit_worst(Ref& w, Visit&& visit) {
  visit("joint_id", w.joint_id, required);
  visit("panel_a", w.panel_a, required);
  visit("panel_b", w.panel_b, required);
  visit("dev", w.dev, required);
}

Json audit_object(const AuditSummary& a, LengthUnit units, const std::optional<std::string>& layout_note) {
  Json json = Json::object();
  // A remeshed run's audit.json says so first; the others keep their bytes.
  if (layout_note) json["layout"] = *layout_note;
  visit_audit(
      a, units,
      [&](const char* name, auto&& fields, Presence) { json[name] = internal::fields_json(fields); },
      FieldWriter{json});
  json["worst"] = Json::array();
  for (const JointRef& w : a.worst) json["worst"].push_back(internal::fields_json([&](auto&& v) { visit_worst(w, v); }));
  return json;
}

}  // namespace

std::string audit_json_text(const AuditSummary& audit, LengthUnit units, const std::optional<std::string>& layout_note,
                            int indent) {
  const std::string text = audit_object(audit, units, layout_note).dump(indent);
  return indent < 0 ? text : text + "\n";
}

AuditSummary read_audit_json(const std::string& path, const RepeatShare& repeat_fallback) {
  const JsonReader reader{path};
  const Json json = reader.parse_file();
  if (!json.is_object()) reader.fail("not a JSON object");
  AuditSummary a;
  visit_audit(
      a, LengthUnit::m,
      [&](const char* name, auto&& fields, Presence presence) {
        if (presence == Presence::optional && !json.contains(name)) return;
        const Json& object = reader.at(json, name, "");
        if (!object.is_object()) reader.fail("'" + std::string(name) + "' is not an object");
        fields(FieldReader{reader, object, std::string(name) + "."});
      },
      FieldReader{reader, json, ""});
  if (!json["counts"].contains("types_repeated")) a.repeat = repeat_fallback;
  a.diagonal = a.tolerance_relative > 0 ? a.tolerance_absolute / a.tolerance_relative : 0.0;
  const Json& worst = reader.at(json, "worst", "");
  if (!worst.is_array()) reader.fail("'worst' is not an array");
  for (size_t i = 0; i < worst.size(); ++i) {
    JointRef w;
    visit_worst(w, FieldReader{reader, worst[i], "worst[" + std::to_string(i) + "]."});
    a.worst.push_back(std::move(w));
  }
  return a;
}

}  // namespace tessella
