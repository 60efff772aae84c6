#include "formats/internal/report_layouts.h"

#include <functional>
#include <string>
#include <vector>

#include "formats/internal/number_text.h"
#include "formats/internal/xml_text.h"

namespace tessella::internal {
namespace {

// A row's cell for one layout: (outcome, data-key prefix) → <td>.
using LayoutCell = std::function<std::string(const LayoutOutcome&, const std::string&)>;

struct LayoutRow {
  std::string label;
  LayoutCell cell;
};

// A figure with its unit, shown with `decimals`; data-value in the same unit.
std::string figure(const std::string& key, double value, const char* unit, int decimals) {
  return "<span data-key=\"" + key + "\" data-value=\"" + exact(value) + "\" data-unit=\"" + unit +
         "\">" + fixed(value, decimals) + "</span>";
}

LayoutCell count_cell(const char* key, std::function<int(const LayoutOutcome&)> count) {
  return [key, count](const LayoutOutcome& o, const std::string& prefix) {
    return "<td class=\"num\" data-key=\"" + prefix + key + "\" data-value=\"" +
           std::to_string(count(o)) + "\">" + std::to_string(count(o)) + "</td>";
  };
}

LayoutCell figure_cell(const char* key, const char* unit, int decimals,
                       std::function<double(const LayoutOutcome&)> value) {
  return [key, value, unit, decimals](const LayoutOutcome& o, const std::string& prefix) {
    return "<td class=\"num\">" + figure(prefix + key, value(o), unit, decimals) + "</td>";
  };
}

// What the rationalization made of each layout at the run's tolerances.
std::vector<LayoutRow> outcome_rows(double mm) {
  return {
      {"Distinct types", count_cell("types", [](const LayoutOutcome& o) { return o.types; })},
      {"Types with two or more panels",
       count_cell("types_repeated", [](const LayoutOutcome& o) { return o.repeat.types_repeated; })},
      {"Unique panels (alone in their type)",
       count_cell("unique_panels", [](const LayoutOutcome& o) { return o.repeat.unique_panels; })},
      {"Panels that repeat [%]",
       figure_cell("repeat_share_pct", "%", 1,
                   [](const LayoutOutcome& o) { return o.repeat.repeat_share * 100.0; })},
      {"Panels", count_cell("panels", [](const LayoutOutcome& o) { return o.quality.faces; })},
      {"Joint deviation, max [mm]",
       figure_cell("max_joint_dev_mm", "mm", 3,
                   [mm](const LayoutOutcome& o) { return o.max_joint_dev * mm; })},
      {"Surface deviation from the design, max [mm]",
       figure_cell("surface_dev_max_mm", "mm", 1,
                   [mm](const LayoutOutcome& o) { return o.surface_dev_max * mm; })},
      {"Joint and surface tolerances met",
       [](const LayoutOutcome& o, const std::string& prefix) {
         return "<td class=\"num " + std::string(o.met_tolerance ? "status-pass" : "status-fail") +
                "\" data-key=\"" + prefix + "met_tolerance\" data-value=\"" +
                (o.met_tolerance ? "true\">yes" : "false\">no") + "</td>";
       }},
      {"Iterations", count_cell("iterations", [](const LayoutOutcome& o) { return o.iterations; })},
  };
}

// The layouts as they were before the loop: angles, edges, areas and their own deviations.
std::vector<LayoutRow> layout_rows(double mm, double m2) {
  return {
      {"Smallest angle inside [°]",
       figure_cell("min_angle_inside_deg", "deg", 1,
                   [](const LayoutOutcome& o) { return o.quality.min_angle_inside_deg; })},
      {"Smallest angle in the boundary strip [°]",
       [](const LayoutOutcome& o, const std::string& prefix) {
         if (o.quality.strip_faces == 0) return std::string("<td class=\"num\">no strip</td>");
         return "<td class=\"num\">" +
                figure(prefix + "min_angle_strip_deg", o.quality.min_angle_strip_deg, "deg", 1) +
                " <span class=\"muted\">(" + std::to_string(o.quality.strip_faces) +
                " panels)</span></td>";
       }},
      {"Largest angle [°]",
       figure_cell("max_angle_deg", "deg", 1,
                   [](const LayoutOutcome& o) { return o.quality.max_angle_deg; })},
      {"Panel edge, shortest – longest (mean) [mm]",
       [mm](const LayoutOutcome& o, const std::string& prefix) {
         return "<td class=\"num\">" +
                figure(prefix + "edge_min_mm", o.quality.edge_min * mm, "mm", 0) + " – " +
                figure(prefix + "edge_max_mm", o.quality.edge_max * mm, "mm", 0) +
                " <span class=\"muted\">(" +
                figure(prefix + "edge_mean_mm", o.quality.edge_mean * mm, "mm", 0) +
                ")</span></td>";
       }},
      {"Panel area, smallest – largest [m²]",
       [m2](const LayoutOutcome& o, const std::string& prefix) {
         return "<td class=\"num\">" +
                figure(prefix + "area_min_m2", o.quality.area_min * m2, "m2", 3) + " – " +
                figure(prefix + "area_max_m2", o.quality.area_max * m2, "m2", 3) + "</td>";
       }},
      {"Layout's own deviation from the design, max [mm]",
       figure_cell("layout_surface_dev_max_mm", "mm", 1,
                   [mm](const LayoutOutcome& o) { return o.quality.surface_dev_max * mm; })},
      {"Boundary node deviation from the design boundary, max [mm]",
       figure_cell("boundary_dev_max_mm", "mm", 1,
                   [mm](const LayoutOutcome& o) { return o.quality.boundary_dev_max * mm; })},
  };
}

// How the lattice covers the design when a symmetry laid it (docs/design.md §3.8); empty otherwise.
std::string symmetry_phrase(const LayoutRecord& record) {
  if (record.bays > 1) return ", laid on one of the design's " + std::to_string(record.bays) + " equal bays and moved on";
  if (record.symmetry_order > 1)
    return ", laid on one wedge of the design's " + std::to_string(record.symmetry_order) + "-fold symmetry" +
           (record.mirror_symmetric ? ", halved at its mirror plane," : "") + " and turned round";
  return "";
}

void write_caption(std::ostream& s, const LayoutRecord& record, double surface_tolerance,
                   const ReportUnits& units) {
  s << "<p class=\"caption\">"
    << (record.architect ? "The architect's own triangles and the remeshed layout"
                         : "The remeshed layout")
    << " (edge " << fixed(record.edge_length * units.mm, 0) << " mm, lattice at "
    << fixed(record.direction_deg, 1) << "°" << symmetry_phrase(record) << "), " << (record.architect ? "each " : "")
    << "rationalized at ε = " << fixed(units.eps_mm, 3) << " mm with the surface "
    << (surface_tolerance > 0
            ? "within " + fixed(surface_tolerance * units.mm, 1) + " mm of the design"
            : std::string("free to move"))
    << (record.architect ? ""
                         : "; the architect's own triangles were not rationalized for comparison")
    // No wall-clock times: the same run gives the same report (rationalization.json has them).
    << ". This package holds the remeshed layout.</p>\n";
}

// A titled group of rows; without the architect's layout its column is one "not compared" cell.
void write_row_group(std::ostream& s, const char* title, const std::vector<LayoutRow>& rows,
                     const LayoutRecord& record) {
  s << "<tr class=\"group\"><th colspan=\"3\">" << title << "</th></tr>\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    s << "<tr><td>" << xml_escape(rows[i].label) << "</td>";
    if (record.architect)
      s << rows[i].cell(*record.architect, "architect_");
    else if (i == 0)
      s << "<td class=\"num not-compared\" rowspan=\"" << rows.size()
        << "\" data-key=\"architect\" data-value=\"not compared\">not compared<br/><span "
           "class=\"muted\">"
           "(the run was made with --no-compare)</span></td>";
    s << rows[i].cell(record.remeshed, "remeshed_") << "</tr>\n";
  }
}

}  // namespace

void write_layouts_section(std::ostream& s, const Package& package, const ReportUnits& units) {
  if (!package.run.layout) return;
  const LayoutRecord& record = *package.run.layout;
  s << "<section id=\"layouts\">\n<h2>Layouts side by side</h2>\n";
  write_caption(s, record, package.audit.surface_tolerance, units);
  s << "<table class=\"layouts\">\n<tr><th>Figure</th>"
       "<th class=\"num\">Architect's layout</th><th class=\"num\">Remeshed layout (this "
       "package)</th></tr>\n";
  write_row_group(s, "Rationalized at the run's tolerances", outcome_rows(units.mm), record);
  write_row_group(s, "The layout before rationalizing", layout_rows(units.mm, units.m2), record);
  s << "</table>\n</section>\n";
}

}  // namespace tessella::internal
