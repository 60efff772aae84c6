#include "formats/write_report_html.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "core/units.h"
#include "io/atomic_output.h"
#include "formats/internal/export_colours.h"
#include "formats/internal/number_text.h"
#include "formats/internal/package_preconditions.h"
#include "formats/internal/report_convergence.h"
#include "formats/internal/report_glass_order.h"
#include "formats/internal/report_layouts.h"
#include "formats/internal/report_text.h"
#include "formats/internal/xml_text.h"

namespace tessella {
namespace {

using internal::exact;
using internal::fixed;
using internal::nice_ticks;
using internal::px;
using internal::tick_label;

std::string escape(const std::string& text) { return internal::xml_escape(text); }

// The largest 1, 2 or 5 × 10^k at or below `value` (> 0): a scale bar length.
double nice_floor(double value) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(value)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * magnitude <= value * (1.0 + 1e-12)) return m * magnitude;
  return magnitude;
}

struct Marker {
  double x;
  std::string label;
};

struct Histogram {
  std::string key;       // data-key of the figure
  std::string x_label;
  double lo = 0.0, hi = 1.0;
  int bins = 24;
  double limit = 0.0;    // bins whose centre lies beyond ±limit are drawn as failures
  std::vector<Marker> markers;
};

std::string histogram_svg(const std::vector<double>& values, const Histogram& h) {
  std::vector<int> counts(h.bins, 0);
  const double width = h.hi - h.lo;
  for (double v : values) {
    // Bins are (from, to]: a joint exactly at ε counts with the joints that pass.
    const int bin = static_cast<int>(std::ceil((v - h.lo) / width * h.bins - 1e-9)) - 1;
    ++counts[std::clamp(bin, 0, h.bins - 1)];
  }
  const int top_count = std::max(1, *std::max_element(counts.begin(), counts.end()));
  const double W = 760, H = 262, left = 52, right = 16, top = 30, bottom = 44;
  const double plot_w = W - left - right, plot_h = H - top - bottom;
  auto x_of = [&](double v) { return left + (v - h.lo) / width * plot_w; };
  auto y_of = [&](double c) { return top + plot_h - c / top_count * plot_h; };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"figure\" viewBox=\"0 0 " << W << ' ' << H
    << "\" width=\"" << W << "\" height=\"" << H << "\" role=\"img\" data-key=\"" << h.key
    << "\" data-count=\"" << values.size() << "\" data-from-mm=\"" << exact(h.lo) << "\" data-to-mm=\""
    << exact(h.hi) << "\">\n";
  for (double t : nice_ticks(0, top_count, 4)) {
    if (t != std::floor(t)) continue;  // counts are whole
    s << "<line class=\"grid\" x1=\"" << px(left) << "\" x2=\"" << px(W - right) << "\" y1=\"" << px(y_of(t))
      << "\" y2=\"" << px(y_of(t)) << "\"/><text class=\"tick\" x=\"" << px(left - 6) << "\" y=\""
      << px(y_of(t) + 4) << "\" text-anchor=\"end\">" << tick_label(t) << "</text>\n";
  }
  for (int b = 0; b < h.bins; ++b) {
    const double from = h.lo + width * b / h.bins, to = h.lo + width * (b + 1) / h.bins;
    const bool beyond = std::fabs(0.5 * (from + to)) > h.limit;
    s << "<rect class=\"" << (beyond ? "bar fail" : "bar") << "\" x=\"" << px(x_of(from) + 0.5)
      << "\" y=\"" << px(y_of(counts[b])) << "\" width=\"" << px(std::max(0.5, x_of(to) - x_of(from) - 1.0))
      << "\" height=\"" << px(plot_h - (y_of(counts[b]) - top)) << "\" data-from-mm=\"" << exact(from)
      << "\" data-to-mm=\"" << exact(to) << "\" data-count=\"" << counts[b] << "\"/>\n";
  }
  s << "<line class=\"axis\" x1=\"" << px(left) << "\" x2=\"" << px(W - right) << "\" y1=\""
    << px(top + plot_h) << "\" y2=\"" << px(top + plot_h) << "\"/>\n";
  for (double t : nice_ticks(h.lo, h.hi, 8))
    s << "<line class=\"axis\" x1=\"" << px(x_of(t)) << "\" x2=\"" << px(x_of(t)) << "\" y1=\""
      << px(top + plot_h) << "\" y2=\"" << px(top + plot_h + 4) << "\"/><text class=\"tick\" x=\""
      << px(x_of(t)) << "\" y=\"" << px(top + plot_h + 16) << "\" text-anchor=\"middle\">" << tick_label(t)
      << "</text>\n";
  for (const Marker& m : h.markers)
    s << "<line class=\"limit\" x1=\"" << px(x_of(m.x)) << "\" x2=\"" << px(x_of(m.x)) << "\" y1=\""
      << px(top - 10) << "\" y2=\"" << px(top + plot_h) << "\"/><text class=\"limit-label\" x=\""
      << px(x_of(m.x)) << "\" y=\"" << px(top - 14) << "\" text-anchor=\"middle\">" << escape(m.label)
      << "</text>\n";
  s << "<text class=\"axis-label\" x=\"" << px(left + plot_w / 2) << "\" y=\"" << px(H - 6)
    << "\" text-anchor=\"middle\">" << escape(h.x_label) << "</text>\n";
  s << "<text class=\"axis-label\" transform=\"translate(14 " << px(top + plot_h / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">joints</text>\n</svg>\n";
  return s.str();
}

class ReportWriter {
 public:
  ReportWriter(const Package& package, const ReportOptions& options)
      : p_(package), o_(options), a_(package.audit) {
    mm_ = 1000.0 * metres_per_unit(package.job.units);
    m2_ = metres_per_unit(package.job.units) * metres_per_unit(package.job.units);
    eps_mm_ = a_.tolerance_absolute * mm_;
    // Only the worst joints are looked up: a map of every joint ID cost seconds at 1M panels.
    for (const JointRef& ref : a_.worst) joint_of_id_[ref.joint_id] = -1;
    for (size_t j = 0; j < p_.joints.size(); ++j) {
      const auto found = joint_of_id_.find(p_.joints[j].id);
      if (found != joint_of_id_.end()) found->second = static_cast<int>(j);
    }
  }

  void write(std::ostream& s) {
    s << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
      << "<meta charset=\"utf-8\"/>\n<meta name=\"generator\" content=\"tessella "
      << escape(p_.job.tool_version) << "\"/>\n<title>Tolerance audit — " << escape(p_.job.project_name)
      << "</title>\n<style>\n" << css() << "</style>\n</head>\n<body>\n";
    header(s);
    banner(s);
    input_warnings(s);
    checks(s);
    internal::write_layouts_section(s, p_, units());
    definitions(s);
    summary(s);
    histograms(s);
    heat_map(s);
    surface_heat_map(s);
    sweep(s);
    types(s);
    worst(s);
    internal::write_convergence_section(s, p_, units());
    if (o_.cutting_plan) internal::write_glass_order_section(s, *o_.cutting_plan);
    drawings(s);
    sign_off(s);
    s << "<footer>tessella " << escape(p_.job.tool_version) << " · input SHA-256 "
      << escape(p_.job.input_sha256) << "</footer>\n</body>\n</html>\n";
  }

 private:
  internal::ReportUnits units() const { return {.mm = mm_, .m2 = m2_, .eps_mm = eps_mm_}; }

  std::string css() const {
    std::string page = o_.paper == "A3" ? "A3" : "A4";
    return "@page { size: " + page + R"( portrait; margin: 14mm 12mm 16mm 12mm; }
:root { --ink: #1d2430; --muted: #5a6472; --rule: #d3d9e1; --pass: #1c7c3a; --fail: #b3261e; }
* { box-sizing: border-box; }
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: var(--ink);
  max-width: 1120px; margin: 0 auto; padding: 24px 28px; font-size: 13.5px; line-height: 1.45; }
h1 { font-size: 24px; margin: 0 0 2px 0; }
h2 { font-size: 17px; border-bottom: 2px solid var(--ink); padding-bottom: 3px; margin: 26px 0 10px 0; }
p.lead { color: var(--muted); margin: 0 0 12px 0; }
table { border-collapse: collapse; width: 100%; }
th, td { border-bottom: 1px solid var(--rule); padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #eef1f5; font-weight: 600; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.meta th { width: 30%; background: none; color: var(--muted); font-weight: normal; }
table.meta td { font-weight: 600; }
code, .mono { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 12px; word-break: break-all; }
.banner { margin: 18px 0; padding: 14px 18px; border-radius: 6px; color: #fff; font-size: 16px; }
.banner .verdict { font-size: 28px; font-weight: 700; letter-spacing: 2px; margin-right: 16px; }
.banner.pass { background: var(--pass); }
.banner.fail { background: var(--fail); }
dl.definitions { display: grid; grid-template-columns: 11em 1fr; gap: 4px 14px; margin: 0; }
dl.definitions dt { font-weight: 600; }
dl.definitions dd { margin: 0; }
.figure { display: block; width: 100%; height: auto; max-width: 100%; margin: 4px 0 2px 0; }
.figure text { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 11px; fill: var(--ink); }
.figure .tick { fill: var(--muted); }
.figure .axis { stroke: var(--ink); stroke-width: 1; }
.figure .grid { stroke: #e3e7ec; stroke-width: 1; }
.figure .bar { fill: #4a77b4; }
.figure .bar.fail { fill: var(--fail); }
.figure .limit { stroke: #111; stroke-width: 1.5; stroke-dasharray: 5 3; }
.figure .limit-label { fill: var(--fail); font-weight: 600; }
.figure .face { fill: #edf0f4; stroke: #c4ccd6; stroke-width: 0.4; }
.figure .joint { stroke-linecap: round; fill: none; }
.figure .series-max { fill: none; stroke: #b3261e; stroke-width: 2; }
.figure .series-mean { fill: none; stroke: #2f5fa8; stroke-width: 2; stroke-dasharray: 6 3; }
.figure .point-max { fill: #b3261e; }
.figure .point-mean { fill: #2f5fa8; }
.figure .epsilon { stroke: var(--pass); stroke-width: 1.5; stroke-dasharray: 4 3; }
.figure .epsilon-label { fill: var(--pass); font-weight: 600; }
.figure .kept { stroke: var(--muted); stroke-width: 1; stroke-dasharray: 2 3; }
.figure .marker { fill: none; stroke: #111; stroke-width: 1.5; }
.caption { color: var(--muted); font-size: 12px; margin: 0 0 8px 0; }
.swatch { display: inline-block; width: 14px; height: 14px; border-radius: 3px; border: 1px solid #0003;
  vertical-align: -2px; }
.status-pass { color: var(--pass); font-weight: 600; }
.status-fail { color: var(--fail); font-weight: 600; }
.two { display: grid; grid-template-columns: 1fr 1fr; gap: 0 24px; }
ul.links { columns: 4; margin: 0; padding-left: 18px; }
table.signoff td { height: 46px; }
table.signoff th:first-child { width: 16%; }
footer { margin-top: 28px; color: var(--muted); font-size: 11px; border-top: 1px solid var(--rule); padding-top: 6px; }
section { break-inside: avoid; page-break-inside: avoid; }
section.new-page { break-before: page; page-break-before: always; }
@media print {
  body { max-width: none; padding: 0; font-size: 10pt; }
  .banner, th, .swatch, .figure { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
  a { color: inherit; text-decoration: none; }
  h2 { break-after: avoid; page-break-after: avoid; }
  tr { break-inside: avoid; page-break-inside: avoid; }
}
)" + (p_.run.layout ? layout_css() : std::string());
  }

  // Only a remeshed run's report has the layout note and the side by side (the others keep their bytes).
  static std::string layout_css() {
    return R"(p.layout-note { margin: 6px 0 10px 0; padding: 8px 12px; border-left: 4px solid #2f5fa8; background: #eef3fa; }
p.layout-note strong { font-size: 15px; }
.muted { color: var(--muted); }
table.layouts td.num, table.layouts th.num { width: 27%; }
table.layouts tr.group th { background: none; border-bottom: 1px solid var(--ink); padding-top: 10px; }
table.layouts td.not-compared { text-align: center; vertical-align: middle; color: var(--muted); }
)";
  }

  std::string mm_cell(const std::string& key, double value_model, int decimals = 3) const {
    const double value = value_model * mm_;
    return "<td class=\"num\" data-key=\"" + key + "\" data-value=\"" + exact(value) +
           "\" data-unit=\"mm\">" + fixed(value, decimals) + "</td>";
  }

  void header(std::ostream& s) const {
    const JobInfo& job = p_.job;
    s << "<header>\n<h1>Tolerance audit report</h1>\n" << layout_note() << "<p class=\"lead\">" << escape(job.project_name)
      << " — panel joints checked against the tolerance ε</p>\n<table class=\"meta\">\n"
      << drawing_issue_rows()
      << "<tr><th>Input</th><td class=\"mono\" data-key=\"input\">" << escape(job.input_path) << "</td></tr>\n"
      << "<tr><th>Input SHA-256</th><td class=\"mono\" data-key=\"input_sha256\">" << escape(job.input_sha256)
      << "</td></tr>\n<tr><th>Tool version</th><td data-key=\"tool_version\">tessella "
      << escape(job.tool_version) << "</td></tr>\n<tr><th>Model units</th><td data-key=\"units\">"
      << escape(unit_name(job.units)) << "</td></tr>\n"
      << "<tr><th>Tolerance ε</th><td><span data-key=\"tolerance_mm\" data-value=\"" << exact(eps_mm_)
      << "\">" << fixed(eps_mm_, 3) << " mm</span> = <span data-key=\"tolerance_relative_pct\" data-value=\""
      << exact(a_.tolerance_relative * 100.0) << "\">" << fixed(a_.tolerance_relative * 100.0, 4)
      << " %</span> of the bounding-box diagonal (" << fixed(a_.diagonal * mm_, 1) << " mm)</td></tr>\n"
      << "<tr><th>Surface tolerance</th><td data-key=\"surface_tolerance_mm\" data-value=\""
      << exact(a_.surface_tolerance * mm_) << "\">"
      << (a_.surface_tolerance > 0 ? fixed(a_.surface_tolerance * mm_, 1) + " mm from the design surface (every node and panel corner; boundary nodes from the design boundary)"
                                   : std::string("none stated: the surface was free to move"))
      << "</td></tr>\n"
      << "<tr><th>Joint width</th><td data-key=\"joint_width_mm\" data-value=\"" << exact(job.joint_width_mm)
      << "\">" << fixed(job.joint_width_mm, 1) << " mm nominal; glass to glass " << fixed(a_.joint_min * mm_, 1) << "–"
      << fixed(a_.joint_max * mm_, 1) << " mm allowed</td></tr>\n"
      << "<tr><th>Glass thickness</th><td data-key=\"glass_thickness_mm\" data-value=\""
      << exact(job.glass_thickness_mm) << "\">" << fixed(job.glass_thickness_mm, 1) << " mm</td></tr>\n"
      << "<tr><th>Panels · types · joints</th><td><span data-key=\"panels\" data-value=\"" << a_.panels << "\">"
      << a_.panels << "</span> panels · <span data-key=\"types\" data-value=\"" << a_.types << "\">" << a_.types
      << "</span> types · <span data-key=\"joints\" data-value=\"" << a_.joints << "\">" << a_.joints
      << "</span> joints</td></tr>\n"
      << repeat_row()
      << "<tr><th>Mirror policy</th><td data-key=\"mirror_policy\">" << escape(mirror_policy()) << "</td></tr>\n"
      << "</table>\n</header>\n";
  }

  // A signed audit must be tied to the drawing issue it audits: the project, the set and its
  // revision and issue date, as the title blocks of drawings/set.pdf state them.
  std::string drawing_issue_rows() const {
    const JobInfo& job = p_.job;
    std::string rows = "<tr><th>Project</th><td data-key=\"project\">" + escape(job.project_name) + "</td></tr>\n";
    if (!job.client.empty()) rows += "<tr><th>Client</th><td data-key=\"client\">" + escape(job.client) + "</td></tr>\n";
    const std::string set = o_.drawings_folder + "/set.pdf";
    rows += "<tr><th>Drawing set</th><td><a data-key=\"drawing_set\" href=\"" + escape(set) + "\">" + escape(set) +
            "</a>, " + sheet_range() + ", revision <span data-key=\"revision\">" + escape(job.revision) +
            "</span>" + (job.status.empty() ? std::string() : ", " + escape(job.status)) + ", issued <span data-key=\"issue_date\">" + escape(job.issue_date) +
            "</span></td></tr>\n";
    return rows;
  }

  // "23 sheets TS-001 to TS-023", or the first number only when the count was not given.
  std::string sheet_range() const {
    const JobInfo& job = p_.job;
    const std::string prefix = job.drawing_prefix.empty() ? "" : job.drawing_prefix + "-";
    const int n = o_.drawing_set_sheets;
    if (n <= 0) return "drawings " + escape(prefix) + "001 onward";
    char last[16];
    std::snprintf(last, sizeof last, n >= 1000 ? "%04d" : "%03d", n);
    return "<span data-key=\"drawing_set_sheets\" data-value=\"" + std::to_string(n) + "\">" + std::to_string(n) +
           "</span> sheets " + escape(prefix) + (n >= 1000 ? "0001" : "001") + " to " + escape(prefix) + last;
  }

  // A remeshed run says so on the first line under the title: its panels are not the architect's.
  std::string layout_note() const {
    if (!p_.run.layout) return "";
    return "<p class=\"layout-note\"><strong data-key=\"layout_note\">" + escape(p_.run.layout->note) +
           "</strong><br/>The panels are a new triangulation of the design surface, not the architect's triangles; "
           "every surface deviation in this report is measured against the design surface. " +
           (p_.run.layout->architect ? "Both layouts are compared in "
                                 : "The architect's layout was not rationalized for comparison; the remeshed one's "
                                   "figures are in ") +
           "<a href=\"#layouts\">Layouts side by side</a>.</p>\n";
  }

  // Beside the type count: how much of it repeats, which is what makes the panels cheap (issue 27).
  std::string repeat_row() const {
    const RepeatShare& r = a_.repeat;
    const double percent = r.repeat_share * 100.0;
    return "<tr><th>Repetition</th><td><span data-key=\"types_repeated\" data-value=\"" +
           std::to_string(r.types_repeated) + "\">" + std::to_string(r.types_repeated) + "</span> " +
           (r.types_repeated == 1 ? "type" : "types") + " with two or more panels · <span data-key=\"unique_panels\" " +
           "data-value=\"" + std::to_string(r.unique_panels) + "\">" + std::to_string(r.unique_panels) + "</span> " +
           (r.unique_panels == 1 ? "unique panel" : "unique panels") + " · <span data-key=\"repeat_share_pct\" " +
           "data-value=\"" + exact(percent) + "\">" + fixed(percent, 1) + " %</span> of panels repeat</td></tr>\n";
  }

  // The same policy the drawings and the schedule state.
  std::string mirror_policy() const {
    int back = 0;
    for (const PanelType& type : p_.types) back += type.back_count;
    if (!p_.job.allow_mirror)
      return "No turned-over panels: the run used --no-mirror; every panel is installed front face out.";
    return std::to_string(back) + " of " + std::to_string(a_.panels) +
           " panels are installed turned over (back face out). That is acceptable only for uncoated monolithic "
           "glass; for coated, laminated or insulating glass re-run rationalize with --no-mirror.";
  }

  // What reading the input found: an open seam's joints are in no check, so the signer must see it.
  void input_warnings(std::ostream& s) const {
    if (p_.run.open_seam_edges == 0 && p_.run.input_warnings.empty()) return;
    s << "<section id=\"input-warnings\">\n<h2>Input warnings</h2>\n";
    if (p_.run.open_seam_edges > 0)
      s << "<p class=\"warning\" data-key=\"open_seam_edges\" data-value=\"" << p_.run.open_seam_edges << "\">"
        << p_.run.open_seam_edges << " boundary edges of the input lie along another boundary edge (an open seam): "
        << "the joints across them are not joints of the mesh, and no check of this report covers them.</p>\n";
    if (!p_.run.input_warnings.empty()) {
      s << "<ul class=\"input-warnings\">\n";
      for (const std::string& warning : p_.run.input_warnings) s << "<li>" << escape(warning) << "</li>\n";
      s << "</ul>\n";
    }
    s << "</section>\n";
  }

  void banner(std::ostream& s) const {
    const std::string eps = fixed(eps_mm_, 3) + " mm";
    s << "<div class=\"banner " << (a_.pass ? "pass" : "fail") << "\" data-key=\"pass\" data-value=\""
      << (a_.pass ? "true" : "false") << "\"><span class=\"verdict\">" << (a_.pass ? "PASS" : "FAIL")
      << "</span>";
    if (a_.pass)
      s << "all " << a_.joints << " joints within ε = " << eps;
    else if (a_.violations > 0)
      s << a_.violations << " of " << a_.joints << " joints exceed ε = " << eps;
    else
      s << "every joint within ε = " << eps << ", but " << failed_checks();
    s << " · worst joint deviation " << fixed(a_.dev_max * mm_, 3) << " mm ("
      << fixed(a_.dev_max / a_.tolerance_absolute, 2) << " ε)";
    if (p_.run.open_seam_edges > 0) s << " · " << p_.run.open_seam_edges << " open-seam edges not checked (see Input warnings)";
    s << "</div>\n";
  }

  void definitions(std::ostream& s) const {
    s << "<section id=\"definitions\">\n<h2>Definitions</h2>\n<dl class=\"definitions\">\n"
      << "<dt>Joint deviation</dt><dd>For an interior edge (u, v) shared by panels A and B with placed "
         "corners A<sub>u</sub>, A<sub>v</sub>, B<sub>u</sub>, B<sub>v</sub>: dev = max(|A<sub>u</sub> − "
         "B<sub>u</sub>|, |A<sub>v</sub> − B<sub>v</sub>|). The package passes when every joint has dev ≤ ε."
         "</dd>\n"
      << "<dt>Gap</dt><dd>The separation d = B − A at the worse end, across the joint in the surface's "
         "tangent plane: positive opens the joint, negative is an overlap (the panels would clash).</dd>\n"
      << "<dt>Slip</dt><dd>The component of d along the joint: the panels are shifted against each other "
         "along the edge.</dd>\n"
      << "<dt>Step</dt><dd>The component of d along the surface normal: one panel stands proud of its "
         "neighbour.</dd>\n"
      << "<dt>Corner deviation</dt><dd>Distance from a placed panel corner to the surface vertex it stands "
         "for.</dd>\n"
      << "<dt>Surface deviation</dt><dd>Distance from the optimized surface (its nodes and the placed panel "
         "corners) to the input design surface; boundary nodes are also measured to the design boundary. Sliding "
         "along the surface does not count: it does not change the design.</dd>\n"
      << "<dt>Joint width</dt><dd>Each panel is cut inset by half the joint width on every edge, so the glass-to-glass "
         "width at a joint end is the joint width plus the gap. Panels clash where that is below zero.</dd>\n"
      << "<dt>Tolerance ε</dt><dd>" << fixed(eps_mm_, 3) << " mm absolute, "
      << fixed(a_.tolerance_relative * 100.0, 4) << " % of the input's bounding-box diagonal.</dd>\n"
      << "</dl>\n</section>\n";
  }

  void summary(std::ostream& s) const {
    struct Row {
      const char* key;
      const char* label;
      double value;
    };
    const Row rows[] = {{"dev_max", "Joint deviation, max", a_.dev_max},
                        {"dev_mean", "Joint deviation, mean", a_.dev_mean},
                        {"dev_rms", "Joint deviation, RMS", a_.dev_rms},
                        {"dev_p95", "Joint deviation, 95th percentile", a_.dev_p95},
                        {"max_opening", "Gap, max opening", a_.max_opening},
                        {"max_overlap", "Gap, max overlap", a_.max_overlap},
                        {"max_slip", "Slip, max", a_.max_slip},
                        {"max_step", "Step, max", a_.max_step},
                        {"corner_dev_max", "Corner deviation, max", a_.corner_dev_max},
                        {"corner_dev_mean", "Corner deviation, mean", a_.corner_dev_mean},
                        {"corner_dev_rms", "Corner deviation, RMS", a_.corner_dev_rms},
                        {"surface_dev_max", "Surface deviation, max", a_.surface_dev_max},
                        {"surface_dev_mean", "Surface deviation, mean", a_.surface_dev_mean}};
    s << "<section id=\"summary\">\n<h2>Summary figures</h2>\n<table class=\"figures\">\n<tr><th>Figure</th>"
         "<th class=\"num\">Value [mm]</th><th class=\"num\">Of diagonal [%]</th><th class=\"num\">Of ε [-]</th>"
         "</tr>\n";
    for (const Row& row : rows)
      s << "<tr><td>" << row.label << "</td>" << mm_cell(row.key, row.value) << "<td class=\"num\">"
        << fixed(a_.diagonal > 0 ? row.value / a_.diagonal * 100.0 : 0.0, 5) << "</td><td class=\"num\">"
        << fixed(row.value / a_.tolerance_absolute, 3) << "</td></tr>\n";
    s << "<tr><td>Joints over ε</td><td class=\"num\" data-key=\"violations\" data-value=\"" << a_.violations
      << "\">" << a_.violations << "</td><td class=\"num\"></td><td class=\"num\"></td></tr>\n</table>\n</section>\n";
  }

  void histograms(std::ostream& s) const {
    std::vector<double> devs, gaps;
    double dev_top = eps_mm_, gap_top = eps_mm_;
    for (const Joint& joint : p_.joints) {
      devs.push_back(joint.dev * mm_);
      gaps.push_back(joint.gap * mm_);
      dev_top = std::max(dev_top, joint.dev * mm_);
      gap_top = std::max(gap_top, std::fabs(joint.gap * mm_));
    }
    const std::string eps = "ε = " + fixed(eps_mm_, 3) + " mm";
    // Bins of width ε/m put ±ε on a bin edge, so the red bars are exactly the joints beyond it;
    // when the spread dwarfs ε that would take too many bins, and plain bins are used.
    const int target = o_.histogram_bins;
    auto bin_width = [&](double extent) {
      const int m = std::max(1, static_cast<int>(std::lround(target * eps_mm_ / extent)));
      const double width = eps_mm_ / m;
      return extent / width > 4.0 * target ? extent / target : width;
    };
    const double dev_extent = dev_top * 1.05;
    const double dev_width = bin_width(dev_extent);
    const int dev_bins = std::max(1, static_cast<int>(std::ceil(dev_extent / dev_width - 1e-9)));
    Histogram dev{.key = "dev_histogram",
                  .x_label = "joint deviation [mm]",
                  .lo = 0.0,
                  .hi = dev_bins * dev_width,
                  .bins = dev_bins,
                  .limit = eps_mm_,
                  .markers = {{eps_mm_, eps}}};
    const double gap_extent = gap_top * 1.05;
    const double gap_width = bin_width(2.0 * gap_extent);
    const int half = std::max(1, static_cast<int>(std::ceil(gap_extent / gap_width - 1e-9)));
    Histogram gap{.key = "gap_histogram",
                  .x_label = "gap [mm]   (− overlap · + opening)",
                  .lo = -half * gap_width,
                  .hi = half * gap_width,
                  .bins = 2 * half,
                  .limit = eps_mm_,
                  .markers = {{-eps_mm_, "−ε"}, {eps_mm_, "+ε"}}};
    s << "<section id=\"histograms\">\n<h2>Joint deviation and gap</h2>\n<p class=\"caption\">Number of "
         "joints per bin; red bins lie beyond ε. "
      << p_.joints.size() << " joints.</p>\n" << histogram_svg(devs, dev) << histogram_svg(gaps, gap)
      << "</section>\n";
  }

  // The drawing frame of the heat maps: a plan view unless the surface faces sideways (a wall),
  // then the elevation it faces; fitted into a 760 px wide figure.
  struct Projection {
    int ax = 0, ay = 1;
    std::string view;
    double lo_a = 0, hi_a = 1, lo_b = 0, hi_b = 1, span_a = 1, span_b = 1;
    double W = 760, margin = 16, legend = 64, scale = 1, H = 1;
    double x(const Eigen::RowVector3d& p) const { return margin + (p[ax] - lo_a) * scale + (W - 2 * margin - span_a * scale) / 2; }
    double y(const Eigen::RowVector3d& p) const { return margin + (hi_b - p[ay]) * scale; }
  };

  Projection projection() const {
    const Mesh& surface = p_.panelization.surface;
    Eigen::Vector3d projected = Eigen::Vector3d::Zero();
    for (int f = 0; f < surface.F.rows(); ++f) {
      const Eigen::Matrix3d c = face_corners(surface, f);
      projected += (c.row(1) - c.row(0)).cross(c.row(2) - c.row(0)).cwiseAbs().transpose();
    }
    Projection P;
    P.view = "Plan view (from above, x → right, y ↑)";
    if (projected.z() < 0.5 * std::max(projected.x(), projected.y())) {
      if (projected.y() >= projected.x()) {
        P.ax = 0, P.ay = 2, P.view = "Elevation (x → right, z ↑); the surface faces sideways, so no plan view";
      } else {
        P.ax = 1, P.ay = 2, P.view = "Elevation (y → right, z ↑); the surface faces sideways, so no plan view";
      }
    }
    if (surface.V.rows() > 0) {
      P.lo_a = surface.V.col(P.ax).minCoeff(), P.hi_a = surface.V.col(P.ax).maxCoeff();
      P.lo_b = surface.V.col(P.ay).minCoeff(), P.hi_b = surface.V.col(P.ay).maxCoeff();
    }
    P.span_a = std::max(P.hi_a - P.lo_a, 1e-12), P.span_b = std::max(P.hi_b - P.lo_b, 1e-12);
    P.scale = std::min((P.W - 2 * P.margin) / P.span_a, 560.0 / P.span_b);
    P.H = P.span_b * P.scale + 2 * P.margin + P.legend;
    return P;
  }

  // The scale bar in metres at the legend's right.
  void scale_bar(std::ostream& s, const Projection& P, double ly) const {
    const double metres = metres_per_unit(p_.job.units);
    const double bar_m = nice_floor(P.span_a * metres * 0.25);
    const double bar_px = bar_m / metres * P.scale, bx = P.W - P.margin - bar_px;
    s << "<line class=\"axis\" x1=\"" << px(bx) << "\" x2=\"" << px(P.W - P.margin) << "\" y1=\"" << px(ly + 7)
      << "\" y2=\"" << px(ly + 7) << "\" stroke-width=\"3\"/><text class=\"tick\" x=\"" << px(bx + bar_px / 2)
      << "\" y=\"" << px(ly + 24) << "\" text-anchor=\"middle\">" << tick_label(bar_m) << " m</text>\n";
  }

  std::string failed_checks() const {
    std::string text;
    auto add = [&](bool failed, const std::string& what) {
      if (failed) text += (text.empty() ? "" : "; ") + what;
    };
    add(!a_.surface_pass, "surface tolerance not met");
    add(a_.clashes > 0, std::to_string(a_.clashes) + " joints clash");
    add(a_.out_of_range > 0, std::to_string(a_.out_of_range) + " joints out of the allowed width");
    return text;
  }

  // One row per check the package is judged on: what, the limit, the figure, the verdict.
  void checks(std::ostream& s) const {
    struct Check {
      const char* key;
      std::string what, limit, figure;
      bool pass;
    };
    std::vector<Check> rows;
    rows.push_back({"joint_tolerance", "Joint deviation (every joint)", "≤ ε = " + fixed(eps_mm_, 3) + " mm",
                    fixed(a_.dev_max * mm_, 3) + " mm max; " + std::to_string(a_.violations) + " over", a_.violations == 0});
    if (a_.surface_tolerance > 0)
      rows.push_back({"surface_tolerance", "Surface deviation from the design",
                      "≤ " + fixed(a_.surface_tolerance * mm_, 1) + " mm", fixed(a_.surface_dev_max * mm_, 1) + " mm max",
                      a_.surface_pass});
    if (a_.joint_width > 0) {
      rows.push_back({"joint_clash", "Panels clash (overlap wider than the joint)",
                      "overlap < " + fixed(a_.joint_width * mm_, 1) + " mm",
                      fixed(a_.max_overlap * mm_, 2) + " mm max overlap; " + std::to_string(a_.clashes) + " clashes",
                      a_.clashes == 0});
      rows.push_back({"joint_range", "Glass-to-glass joint width",
                      fixed(a_.joint_min * mm_, 1) + "–" + fixed(a_.joint_max * mm_, 1) + " mm",
                      fixed((a_.joint_width - a_.max_overlap) * mm_, 2) + "–" +
                          fixed((a_.joint_width + a_.max_opening) * mm_, 2) + " mm; " +
                          std::to_string(a_.out_of_range) + " out of range",
                      a_.out_of_range == 0});
    }
    s << "<section id=\"checks\">\n<h2>Checks</h2>\n<table class=\"checks\">\n<tr><th>Check</th><th>Limit</th>"
         "<th>Figure</th><th>Result</th></tr>\n";
    for (const Check& c : rows)
      s << "<tr data-key=\"check_" << c.key << "\" data-value=\"" << (c.pass ? "pass" : "fail") << "\"><td>"
        << escape(c.what) << "</td><td>" << escape(c.limit) << "</td><td>" << escape(c.figure) << "</td><td class=\""
        << (c.pass ? "status-pass\">PASS" : "status-fail\">FAIL") << "</td></tr>\n";
    if (a_.surface_tolerance <= 0)
      s << "<tr data-key=\"check_surface_tolerance\" data-value=\"none\"><td>Surface deviation from the design</td>"
           "<td>none stated</td><td>" << fixed(a_.surface_dev_max * mm_, 1) << " mm max</td><td>not checked</td></tr>\n";
    s << "</table>\n</section>\n";
  }

  // Faces coloured by their nodes' mean distance to the design surface, over the surface tolerance
  // (or over the largest deviation when none is stated).
  void surface_heat_map(std::ostream& s) const {
    const std::vector<double>& dev = p_.run.vertex_surface_dev;
    const Mesh& surface = p_.panelization.surface;
    if (dev.size() != static_cast<size_t>(surface.V.rows()) || dev.empty()) return;
    const Projection P = projection();
    const double reference = a_.surface_tolerance > 0 ? a_.surface_tolerance : std::max(*std::max_element(dev.begin(), dev.end()), 1e-300);
    const std::string ref_label = a_.surface_tolerance > 0 ? "tolerance " + fixed(reference * mm_, 1) + " mm"
                                                           : "max " + fixed(reference * mm_, 1) + " mm";
    s << "<section id=\"surface-heatmap\" class=\"new-page\">\n<h2>Heat map of surface deviation</h2>\n<p class=\"caption\">"
      << escape(P.view) << ". Each panel is drawn in the colour of its nodes' mean distance to the design surface, over the "
      << escape(ref_label) << ".</p>\n";
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"figure\" viewBox=\"0 0 " << P.W << ' ' << px(P.H)
      << "\" width=\"" << P.W << "\" height=\"" << px(P.H) << "\" role=\"img\" data-key=\"surface_heat_map\" data-faces=\""
      << surface.F.rows() << "\">\n<defs><linearGradient id=\"surface-scale\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">";
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0})
      s << "<stop offset=\"" << t << "\" stop-color=\"" << internal::css_hex(internal::deviation_colour(t)) << "\"/>";
    s << "</linearGradient></defs>\n<g class=\"surface-dev\">\n";
    for (int f = 0; f < surface.F.rows(); ++f) {
      double mean = 0.0;
      for (int k = 0; k < 3; ++k) mean += dev[surface.F(f, k)] / 3.0;
      s << "<polygon points=\"";
      for (int k = 0; k < 3; ++k) {
        const Eigen::RowVector3d v = surface.V.row(surface.F(f, k));
        s << (k ? " " : "") << px(P.x(v)) << ',' << px(P.y(v));
      }
      s << "\" fill=\"" << internal::css_hex(internal::deviation_colour(mean / reference)) << "\" stroke=\"none\" data-dev-mm=\""
        << exact(mean * mm_) << "\"/>\n";
    }
    const double ly = P.H - P.legend + 18, lx = P.margin + 40, lw = 260;
    s << "</g>\n<text x=\"" << px(P.margin) << "\" y=\"" << px(ly + 11) << "\">dev</text><rect x=\"" << px(lx) << "\" y=\""
      << px(ly) << "\" width=\"" << lw << "\" height=\"14\" fill=\"url(#surface-scale)\"/>\n";
    for (double t : {0.0, 0.5, 1.0})
      s << "<text class=\"tick\" x=\"" << px(lx + t * lw) << "\" y=\"" << px(ly + 28) << "\" text-anchor=\"middle\">"
        << fixed(t * reference * mm_, 1) << " mm</text>\n";
    scale_bar(s, P, ly);
    s << "</svg>\n</section>\n";
  }

  // The surface-tolerance sweep: classes against the surface deviation reached at each bound. No
  // wall-clock times: the same run gives the same report (rationalization.json's sweep has them).
  void sweep(std::ostream& s) const {
    if (p_.run.sweep.empty()) return;
    s << "<section id=\"sweep\">\n<h2>Trade-off: panel types against surface tolerance</h2>\n<p class=\"caption\">The "
         "rationalization run at each surface tolerance for the same ε; the package holds the run marked kept.</p>\n"
         "<table class=\"sweep\">\n<tr><th>Surface tolerance [mm]</th><th class=\"num\">Types</th>"
         "<th class=\"num\">Max joint dev [mm]</th><th class=\"num\">Surface dev max [mm]</th><th>Met</th>"
         "<th class=\"num\">Iterations</th><th></th></tr>\n";
    int most = 1;
    double widest = 1e-300;
    for (const SweepRecord& r : p_.run.sweep) most = std::max(most, r.types), widest = std::max(widest, r.surface_dev_max);
    for (const SweepRecord& r : p_.run.sweep)
      s << "<tr data-key=\"sweep_row\"><td>" << (r.surface_tolerance > 0 ? fixed(r.surface_tolerance * mm_, 1) : "none")
        << "</td><td class=\"num\">" << r.types << "</td><td class=\"num\">" << fixed(r.max_joint_dev * mm_, 3)
        << "</td><td class=\"num\">" << fixed(r.surface_dev_max * mm_, 1) << "</td><td class=\""
        << (r.met_tolerance ? "status-pass\">yes" : "status-fail\">no") << "</td><td class=\"num\">" << r.iterations
        << "</td><td>" << (r.kept ? "kept" : "") << "</td></tr>\n";
    s << "</table>\n";
    const double W = 520, H = 300, left = 56, bottom = 40, top = 24, right = 100;
    auto X = [&](double dev) { return left + dev / widest * (W - left - right); };
    auto Y = [&](int types) { return H - bottom - static_cast<double>(types) / most * (H - bottom - top); };
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"figure\" style=\"max-width: " << W << "px\" viewBox=\"0 0 "
      << W << ' ' << H << "\" width=\"" << W << "\" height=\"" << H << "\" role=\"img\" data-key=\"sweep_plot\">\n<line class=\"axis\" x1=\"" << left << "\" y1=\""
      << H - bottom << "\" x2=\"" << W - right << "\" y2=\"" << H - bottom << "\"/><line class=\"axis\" x1=\"" << left
      << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << H - bottom << "\"/>\n";
    for (const SweepRecord& r : p_.run.sweep) {
      const std::string label = r.surface_tolerance > 0 ? fixed(r.surface_tolerance * mm_, 0) + " mm" : "none";
      s << "<circle cx=\"" << px(X(r.surface_dev_max)) << "\" cy=\"" << px(Y(r.types)) << "\" r=\"5\" fill=\""
        << (r.met_tolerance ? "#1c7c3a" : "#b3261e") << "\"/><text class=\"tick\" x=\"" << px(X(r.surface_dev_max) + 8)
        << "\" y=\"" << px(Y(r.types) - 6) << "\">" << escape(label) << " · " << r.types << "</text>\n";
    }
    s << "<text class=\"tick\" x=\"" << px((W + left) / 2) << "\" y=\"" << H - 8
      << "\" text-anchor=\"middle\">surface deviation reached, max [mm] (0–" << fixed(widest * mm_, 1)
      << ")</text><text class=\"tick\" x=\"14\" y=\"" << px(H / 2) << "\" transform=\"rotate(-90 14 " << px(H / 2)
      << ")\" text-anchor=\"middle\">panel types (0–" << most << ")</text>\n</svg>\n</section>\n";
  }

  void heat_map(std::ostream& s) const {
    const Mesh& surface = p_.panelization.surface;
    const Projection P = projection();
    const double W = P.W, H = P.H, margin = P.margin, legend = P.legend, scale = P.scale;
    const std::string& view = P.view;
    auto X = [&](const Eigen::RowVector3d& p) { return P.x(p); };
    auto Y = [&](const Eigen::RowVector3d& p) { return P.y(p); };

    double edge_px = 0.0;
    for (const Joint& joint : p_.joints) edge_px += joint.length * scale;
    edge_px = p_.joints.empty() ? 10.0 : edge_px / p_.joints.size();
    const double stroke = std::clamp(0.12 * edge_px, 0.6, 3.5);

    s << "<section id=\"heatmap\" class=\"new-page\">\n<h2>Heat map of joint deviation</h2>\n<p class=\"caption\">"
      << escape(view) << ". Each joint is drawn in the colour of its deviation over ε; the worst joints lie on "
                         "top. The circle marks the worst joint.</p>\n";
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"figure\" viewBox=\"0 0 " << W << ' ' << px(H)
      << "\" width=\"" << W << "\" height=\"" << px(H) << "\" role=\"img\" data-key=\"heat_map\" data-joints=\""
      << p_.joints.size() << "\">\n<defs><linearGradient id=\"deviation-scale\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">";
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0})
      s << "<stop offset=\"" << t << "\" stop-color=\"" << internal::css_hex(internal::deviation_colour(t)) << "\"/>";
    s << "</linearGradient></defs>\n<g class=\"faces\">\n";
    for (int f = 0; f < surface.F.rows(); ++f) {
      s << "<polygon class=\"face\" points=\"";
      for (int k = 0; k < 3; ++k) {
        const Eigen::RowVector3d v = surface.V.row(surface.F(f, k));
        s << (k ? " " : "") << px(X(v)) << ',' << px(Y(v));
      }
      s << "\"/>\n";
    }
    s << "</g>\n<g class=\"joints\">\n";
    std::vector<int> order(p_.joints.size());
    for (size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p_.joints[a].dev < p_.joints[b].dev; });
    for (int j : order) {
      const Joint& joint = p_.joints[j];
      const Eigen::RowVector3d u = surface.V.row(joint.node_u), v = surface.V.row(joint.node_v);
      const double ratio = joint.dev / a_.tolerance_absolute;
      s << "<line class=\"joint\" x1=\"" << px(X(u)) << "\" y1=\"" << px(Y(u)) << "\" x2=\"" << px(X(v))
        << "\" y2=\"" << px(Y(v)) << "\" stroke=\"" << internal::css_hex(internal::deviation_colour(ratio))
        << "\" stroke-width=\"" << px(joint.pass ? stroke : 1.6 * stroke) << "\" data-joint=\"" << escape(joint.id)
        << "\" data-dev-mm=\"" << exact(joint.dev * mm_) << "\"/>\n";
    }
    s << "</g>\n";
    if (!order.empty()) {
      const Joint& joint = p_.joints[order.back()];
      const Eigen::RowVector3d m = 0.5 * (surface.V.row(joint.node_u) + surface.V.row(joint.node_v));
      s << "<circle class=\"marker\" cx=\"" << px(X(m)) << "\" cy=\"" << px(Y(m)) << "\" r=\""
        << px(std::clamp(0.15 * edge_px, 7.0, 14.0)) << "\" data-joint=\"" << escape(joint.id) << "\"/>\n";
    }
    // Legend: the colour scale from 0 to ε, and a scale bar in metres.
    const double ly = H - legend + 18, lx = margin + 40, lw = 260;
    s << "<text x=\"" << px(margin) << "\" y=\"" << px(ly + 11) << "\">dev</text><rect x=\"" << px(lx) << "\" y=\""
      << px(ly) << "\" width=\"" << lw << "\" height=\"14\" fill=\"url(#deviation-scale)\"/>\n";
    for (double t : {0.0, 0.5, 1.0})
      s << "<text class=\"tick\" x=\"" << px(lx + t * lw) << "\" y=\"" << px(ly + 28) << "\" text-anchor=\"middle\">"
        << (t == 0.0 ? std::string("0") : t == 0.5 ? "ε/2" : "ε = " + fixed(eps_mm_, 3) + " mm") << "</text>\n";
    s << "<text class=\"tick\" x=\"" << px(lx + lw + 10) << "\" y=\"" << px(ly + 11) << "\">red: ε and over</text>\n";
    scale_bar(s, P, ly);
    s << "</svg>\n</section>\n";
  }

  void types(std::ostream& s) const {
    s << "<section id=\"types\">\n<h2>Panel types</h2>\n<table class=\"types\">\n<tr><th></th><th>Type</th>"
         "<th class=\"num\">Quantity</th><th class=\"num\">Front</th><th class=\"num\">Back</th>"
         "<th class=\"num\">Area [m²]</th><th class=\"num\">l0 [mm]</th><th class=\"num\">l1 [mm]</th>"
         "<th class=\"num\">l2 [mm]</th><th class=\"num\">Template dev [mm]</th><th>Drawing</th></tr>\n";
    int total = 0;
    double total_area = 0.0;
    for (size_t t = 0; t < p_.types.size(); ++t) {
      const PanelType& type = p_.types[t];
      const std::string link = o_.drawings_folder + "/" + type.id + ".svg";
      s << "<tr data-type=\"" << escape(type.id) << "\"><td><span class=\"swatch\" style=\"background:"
        << internal::css_hex(internal::type_colour(static_cast<int>(t))) << "\"></span></td><td>" << escape(type.id)
        << "</td><td class=\"num\" data-key=\"count\" data-value=\"" << type.count << "\">" << type.count
        << "</td><td class=\"num\" data-key=\"front_count\" data-value=\"" << type.front_count << "\">"
        << type.front_count << "</td><td class=\"num\" data-key=\"back_count\" data-value=\"" << type.back_count
        << "\">" << type.back_count << "</td><td class=\"num\" data-key=\"area_m2\" data-value=\""
        << exact(type.area * m2_) << "\">" << fixed(type.area * m2_, 4) << "</td>";
      for (int k = 0; k < 3; ++k) s << mm_cell("l" + std::to_string(k), type.edge_lengths[k], 1);
      s << mm_cell("template_deviation", type.template_deviation) << "<td><a href=\"" << escape(link) << "\">"
        << escape(type.id) << ".svg</a></td></tr>\n";
      total += type.count;
      total_area += type.count * type.area * m2_;
    }
    s << "<tr class=\"total\"><th></th><th>Total</th><th class=\"num\" data-key=\"total_count\" data-value=\""
      << total << "\">" << total << "</th><th></th><th></th><th class=\"num\" data-key=\"total_area_m2\" "
      << "data-value=\"" << exact(total_area) << "\">" << fixed(total_area, 3)
      << "</th><th></th><th></th><th></th><th></th><th></th></tr>\n</table>\n</section>\n";
  }

  void worst(std::ostream& s) const {
    const int rows = std::min<int>(o_.worst_joints, static_cast<int>(a_.worst.size()));
    s << "<section id=\"worst\">\n<h2>Worst joints</h2>\n<table class=\"worst\">\n<tr><th class=\"num\">#</th>"
         "<th>Joint</th><th>Panel A</th><th>Panel B</th><th class=\"num\">Dev [mm]</th><th class=\"num\">Of ε</th>"
         "<th class=\"num\">Gap [mm]</th><th class=\"num\">Slip [mm]</th><th class=\"num\">Step [mm]</th>"
         "<th>Status</th></tr>\n";
    for (int i = 0; i < rows; ++i) {
      const JointRef& ref = a_.worst[i];
      const auto found = joint_of_id_.find(ref.joint_id);
      const Joint* joint = found == joint_of_id_.end() || found->second < 0 ? nullptr : &p_.joints[found->second];
      const bool pass = ref.dev <= a_.tolerance_absolute;
      s << "<tr data-joint=\"" << escape(ref.joint_id) << "\"><td class=\"num\">" << i + 1 << "</td><td>"
        << escape(ref.joint_id) << "</td><td>" << escape(ref.panel_a) << "</td><td>" << escape(ref.panel_b)
        << "</td>" << mm_cell("dev", ref.dev) << "<td class=\"num\">" << fixed(ref.dev / a_.tolerance_absolute, 3)
        << "</td>";
      if (joint != nullptr)
        s << mm_cell("gap", joint->gap) << mm_cell("slip", joint->slip) << mm_cell("step", joint->step);
      else
        s << "<td></td><td></td><td></td>";
      s << "<td class=\"" << (pass ? "status-pass" : "status-fail") << "\">" << (pass ? "PASS" : "FAIL")
        << "</td></tr>\n";
    }
    s << "</table>\n</section>\n";
  }

  void drawings(std::ostream& s) const {
    s << "<section id=\"drawings\">\n<h2>Drawings and package files</h2>\n<p class=\"caption\">Links are relative "
         "to this report's folder.</p>\n<ul class=\"links\">\n";
    for (const PanelType& type : p_.types) {
      const std::string base = o_.drawings_folder + "/" + type.id;
      s << "<li><a class=\"drawing\" href=\"" << escape(base) << ".svg\">" << escape(type.id) << ".svg</a> · <a href=\""
        << escape(base) << ".dxf\">dxf</a></li>\n";
    }
    s << "</ul>\n<p><a href=\"" << escape(o_.drawings_folder) << "/set.pdf\">" << escape(o_.drawings_folder)
      << "/set.pdf</a> (the drawing set) · <a href=\"schedule.xlsx\">schedule.xlsx</a> · <a href=\"assembly.glb\">assembly.glb</a> · ";
    if (o_.links_ifc) s << "<a href=\"assembly.ifc\">assembly.ifc</a> · ";
    s << "<a href=\"audit.json\">audit.json</a> · <a href=\"joints.csv\">joints.csv</a> · <a href=\"panels.csv\">"
         "panels.csv</a> · <a href=\"cutting/plan.csv\">cutting/plan.csv</a></p>\n</section>\n";
  }

  void sign_off(std::ostream& s) const {
    s << "<section id=\"signoff\">\n<h2>Sign-off</h2>\n<p>Audit result: <strong class=\""
      << (a_.pass ? "status-pass" : "status-fail") << "\">" << (a_.pass ? "PASS" : "FAIL")
      << "</strong> against ε = " << fixed(eps_mm_, 3) << " mm. ☐ Accepted  ☐ Accepted with comments  ☐ Rejected"
      << "</p>\n<table class=\"signoff\">\n<tr><th>Role</th><th>Name</th><th>Signature</th><th>Date</th></tr>\n";
    for (const char* role : {"Prepared by", "Checked by", "Approved by"})
      s << "<tr><th>" << role << "</th><td></td><td></td><td></td></tr>\n";
    s << "</table>\n<p class=\"caption\">Comments:</p>\n<table class=\"signoff\"><tr><td></td></tr><tr><td></td></tr>"
         "</table>\n</section>\n";
  }

  const Package& p_;
  const ReportOptions& o_;
  const AuditSummary& a_;
  double mm_ = 1000.0, m2_ = 1.0, eps_mm_ = 0.0;
  std::map<std::string, int> joint_of_id_;  // the worst joints' IDs → index, −1 when absent
};

void check_inputs(const Package& package, const ReportOptions& options) {
  if (options.paper != "A4" && options.paper != "A3")
    throw InvalidInput("report: paper size '" + options.paper + "' is not A4 or A3");
  if (options.histogram_bins < 2 || options.histogram_bins > 400)
    throw InvalidInput("report: histogram bins must be 2 to 400");
  internal::check_tolerance_positive(package, "report");
  internal::check_package_references(package, "report");
}

}  // namespace

void write_report_html(const std::string& path, const Package& package, const ReportOptions& options) {
  check_inputs(package, options);
  ReportWriter writer(package, options);
  // Streamed into the file: a 1M-panel report is hundreds of MB of SVG.
  write_file_atomically(path, [&](std::ostream& out) { writer.write(out); }, true);
}

}  // namespace tessella
