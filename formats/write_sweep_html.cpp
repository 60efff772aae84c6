#include "formats/write_sweep_html.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "formats/internal/number_text.h"
#include "formats/internal/report_text.h"
#include "formats/internal/xml_text.h"
#include "io/atomic_output.h"

namespace tessella {
namespace {

using internal::exact;
using internal::fixed;
using internal::px;
using internal::tick_label;

std::string escape(const std::string& text) { return internal::xml_escape(text); }

// The header shows this many hex digits of the input's SHA-256: enough to tell inputs apart at a
// glance; the footer has the whole digest.
constexpr std::size_t kShortShaDigits = 12;

// Columns of a row with figures, between the status and the front marker: types, unique panels,
// panels, ε, max joint dev, surface tolerance, surface dev max, (glass m², stock sheets, yield),
// seconds. A failed row's message spans them.
constexpr int kFigureColumns = 8;
constexpr int kGlassColumns = 3;

constexpr const char* kDash = "—";  // a figure the run did not produce

bool is_failed(const SweepReportRow& row) { return !row.has_figures; }

bool any_glass_figures(const SweepReport& report) {
  return std::any_of(report.rows.begin(), report.rows.end(), [](const SweepReportRow& row) {
    return row.glass_m2 || row.stock_sheets || row.yield_pct;
  });
}

// A status as a CSS class name: "not met" → "not-met"; anything unforeseen gets one name.
std::string status_class(const std::string& status) {
  if (status == "met") return "met";
  if (status == "not met") return "not-met";
  if (status == "failed") return "failed";
  if (status == "not run") return "not-run";
  return "other";
}

struct StatusCounts {
  int met = 0, not_met = 0, failed = 0, not_run = 0;
};

StatusCounts count_statuses(const SweepReport& report) {
  StatusCounts counts;
  for (const SweepReportRow& row : report.rows) {
    counts.met += row.status == "met";
    counts.not_met += row.status == "not met";
    counts.failed += row.status == "failed";
    counts.not_run += row.status == "not run";
  }
  return counts;
}

// ---------------------------------------------------------------------------------------------
// Page frame

std::string page_css() {
  return R"(@page { size: A4 landscape; margin: 10mm 10mm 12mm 10mm; }
:root { --ink: #1d2430; --muted: #5a6472; --rule: #d3d9e1; --pass: #1c7c3a; --warn: #a35a00;
  --fail: #b3261e; --front: #2f5fa8; }
* { box-sizing: border-box; }
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: var(--ink);
  max-width: 1360px; margin: 0 auto; padding: 20px 24px; font-size: 13px; line-height: 1.4; }
h1 { font-size: 22px; margin: 0 0 4px 0; }
h2 { font-size: 16px; border-bottom: 2px solid var(--ink); padding-bottom: 3px; margin: 22px 0 8px 0; }
h3 { font-size: 13px; margin: 0 0 2px 0; }
p.lead { color: var(--muted); margin: 0 0 10px 0; }
code, .mono { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 12px; }
pre { background: #f3f5f8; border: 1px solid var(--rule); border-radius: 4px; padding: 8px 12px;
  white-space: pre-wrap; word-break: break-all; }
table.sweep { border-collapse: collapse; width: 100%; }
table.sweep th, table.sweep td { border-bottom: 1px solid var(--rule); padding: 3px 6px; text-align: left;
  vertical-align: top; }
table.sweep th { background: #eef1f5; font-weight: 600; }
table.sweep .num { text-align: right; font-variant-numeric: tabular-nums; }
table.sweep td.num, table.sweep td.name, table.sweep td.status, table.sweep th.axis { white-space: nowrap; }
table.sweep div.message { white-space: normal; min-width: 16em; }
table.sweep tr.pareto td { background: #eaf1fb; }
table.sweep tr.pareto td.front { color: var(--front); font-weight: 700; white-space: nowrap; }
table.sweep td.message, table.sweep div.message { color: var(--muted); font-size: 12px; }
table.sweep td.message { font-style: italic; }
.status-met { color: var(--pass); font-weight: 600; }
.status-not-met { color: var(--warn); font-weight: 600; }
.status-failed { color: var(--fail); font-weight: 600; }
.plots { display: grid; grid-template-columns: 1fr 1fr; gap: 12px 24px; }
.plot { break-inside: avoid; page-break-inside: avoid; }
.figure { display: block; width: 100%; height: auto; }
.figure text { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 11px; fill: var(--ink); }
.figure .tick { fill: var(--muted); }
.figure .axis { stroke: var(--ink); stroke-width: 1; }
.figure .grid { stroke: #e3e7ec; stroke-width: 1; }
.figure circle { fill: #fff; stroke: #6b7686; stroke-width: 1.5; }
.figure circle.pareto { fill: var(--front); stroke: var(--front); }
.figure .front-line { fill: none; stroke: var(--front); stroke-width: 1.5; stroke-dasharray: 5 3; }
.figure .point-label { fill: var(--front); font-size: 10px; }
.figure .empty { fill: var(--muted); font-style: italic; }
.caption { color: var(--muted); font-size: 12px; margin: 4px 0 8px 0; }
footer { margin-top: 24px; color: var(--muted); font-size: 11px; border-top: 1px solid var(--rule); padding-top: 6px; }
@media print {
  body { max-width: none; padding: 0; font-size: 9pt; }
  table.sweep { font-size: 8pt; }
  table.sweep th, table.sweep td { padding: 2px 4px; }
  table.sweep tr { break-inside: avoid; page-break-inside: avoid; }
  table.sweep thead { display: table-header-group; }
  th, tr.pareto td, .figure { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
  a { color: inherit; text-decoration: none; }
  h2 { break-after: avoid; page-break-after: avoid; }
  section.plots-section { break-before: page; page-break-before: always; }
  /* Two rows of plots on one landscape page: 2 × 74 mm of figure, their headings and the section's. */
  .figure { max-height: 74mm; }
}
)";
}

void write_header(std::ostream& s, const SweepReport& report) {
  const StatusCounts counts = count_statuses(report);
  const std::string short_sha = report.input_sha256.substr(0, kShortShaDigits);
  s << "<header>\n<h1>Design sweep — " << escape(report.input) << "</h1>\n<p class=\"lead\">"
    << "Input SHA-256 <span class=\"mono\" data-key=\"input_sha256\" title=\"" << escape(report.input_sha256)
    << "\">" << escape(short_sha) << "</span> · tessella <span data-key=\"tool_version\">"
    << escape(report.tool_version) << "</span> · <span data-key=\"variants\">" << report.rows.size()
    << "</span> variants: <span data-key=\"met\">" << counts.met << "</span> met · <span data-key=\"not_met\">"
    << counts.not_met << "</span> not met · <span data-key=\"failed\">" << counts.failed << "</span> failed";
  // A stopped sweep says so at the top: its front is of the variants that ran.
  if (counts.not_run > 0)
    s << " · <span data-key=\"not_run\">" << counts.not_run << "</span> not run (the sweep was stopped; run it again to finish)";
  s << "</p>\n</header>\n";
}

// ---------------------------------------------------------------------------------------------
// The trade-off table

void write_table_head(std::ostream& s, const SweepReport& report, bool glass) {
  s << "<thead>\n<tr><th>Variant</th>";
  for (const std::string& axis : report.axes) s << "<th class=\"axis\">" << escape(axis) << "</th>";
  s << "<th>Status</th><th class=\"num\">Types</th><th class=\"num\">Unique panels</th>"
       "<th class=\"num\">Panels</th><th class=\"num\">ε [mm]</th><th class=\"num\">Max joint dev [mm]</th>"
       "<th class=\"num\">Surface tolerance [mm]</th><th class=\"num\">Surface dev max [mm]</th>";
  if (glass)
    s << "<th class=\"num\">Glass [m²]</th><th class=\"num\">Stock sheets</th><th class=\"num\">Yield [%]</th>";
  s << "<th class=\"num\">Time [s]</th><th>Front</th></tr>\n</thead>\n";
}

// The row's figures as data attributes, printed to 12 significant digits so that tools reading the
// page get the numbers back, not the rounded cells. A failed row's are empty: they are not known.
std::string row_attributes(const SweepReportRow& row) {
  const bool known = row.has_figures;
  auto number = [&](double value) { return known ? exact(value) : std::string(); };
  auto whole = [&](int value) { return known ? std::to_string(value) : std::string(); };
  std::string classes = status_class(row.status);
  if (row.pareto) classes += " pareto";
  return "class=\"" + classes + "\" data-variant=\"" + escape(row.name) + "\" data-pareto=\"" +
         (row.pareto ? "true" : "false") + "\" data-status=\"" + escape(row.status) + "\" data-types=\"" +
         whole(row.types) + "\" data-unique-panels=\"" + whole(row.unique_panels) + "\" data-panels=\"" +
         whole(row.panels) + "\" data-tolerance-mm=\"" + number(row.tolerance_mm) +
         "\" data-max-joint-dev-mm=\"" + number(row.max_joint_dev_mm) + "\" data-surface-dev-mm=\"" +
         number(row.surface_dev_max_mm) + "\" data-seconds=\"" + number(row.seconds) + "\"";
}

// The name links to the variant's record beside this page; a failed variant wrote none. What fell
// short of a not-met variant stands under its name.
void write_name_cell(std::ostream& s, const SweepReportRow& row) {
  s << "<td class=\"name\">";
  if (is_failed(row))
    s << escape(row.name);
  else
    s << "<a href=\"" << escape(row.name) << "/rationalization.json\">" << escape(row.name) << "</a>";
  if (!is_failed(row) && !row.message.empty()) s << "<div class=\"message\">" << escape(row.message) << "</div>";
  s << "</td>";
}

std::string num_cell(const std::string& text) { return "<td class=\"num\">" + text + "</td>"; }

void write_glass_cells(std::ostream& s, const SweepReportRow& row) {
  s << num_cell(row.glass_m2 ? fixed(*row.glass_m2, 2) : kDash)
    << num_cell(row.stock_sheets ? std::to_string(*row.stock_sheets) : kDash)
    << num_cell(row.yield_pct ? fixed(*row.yield_pct, 1) : kDash);
}

void write_figure_cells(std::ostream& s, const SweepReportRow& row, bool glass) {
  s << num_cell(std::to_string(row.types)) << num_cell(std::to_string(row.unique_panels))
    << num_cell(std::to_string(row.panels)) << num_cell(fixed(row.tolerance_mm, 3))
    << num_cell(fixed(row.max_joint_dev_mm, 3))
    << num_cell(row.surface_tolerance_mm > 0 ? fixed(row.surface_tolerance_mm, 1) : "none")
    << num_cell(fixed(row.surface_dev_max_mm, 1));
  if (glass) write_glass_cells(s, row);
  s << num_cell(fixed(row.seconds, 2));
}

void write_row(std::ostream& s, const SweepReport& report, const SweepReportRow& row, bool glass) {
  s << "<tr " << row_attributes(row) << ">";
  write_name_cell(s, row);
  for (std::size_t a = 0; a < report.axes.size(); ++a)
    s << "<td>" << (a < row.values.size() ? escape(row.values[a]) : std::string(kDash)) << "</td>";
  s << "<td class=\"status status-" << status_class(row.status) << "\">" << escape(row.status) << "</td>";
  if (is_failed(row))
    s << "<td class=\"message\" colspan=\"" << kFigureColumns + (glass ? kGlassColumns : 0) << "\">"
      << escape(row.message) << "</td>";
  else
    write_figure_cells(s, row, glass);
  s << "<td class=\"front\">" << (row.pareto ? "★ front" : "") << "</td></tr>\n";
}

void write_table(std::ostream& s, const SweepReport& report) {
  const bool glass = any_glass_figures(report);
  s << "<section id=\"variants\">\n<h2>Trade-off table</h2>\n<p class=\"caption\">One row per variant in the "
       "order of the sweep. ★ marks the trade-off front: no other variant is at least as good in every "
       "respect and better in one. Each name links to the variant's rationalization.json.</p>\n"
       "<table class=\"sweep\">\n";
  write_table_head(s, report, glass);
  s << "<tbody>\n";
  for (const SweepReportRow& row : report.rows) write_row(s, report, row, glass);
  s << "</tbody>\n</table>\n</section>\n";
}

// ---------------------------------------------------------------------------------------------
// Scatter plots

// One SVG plot's size and the margins that hold the tick labels and axis titles, in px.
constexpr double kPlotW = 560, kPlotH = 330;
constexpr double kLeft = 62, kRight = 18, kTop = 18, kBottom = 46;
// About this many tick intervals per axis (internal::nice_ticks rounds to 1-2-5 steps).
constexpr int kTickTarget = 5;
constexpr double kFrontRadius = 6.0, kOtherRadius = 4.0;  // front points stand out, larger

struct PlotAxis {
  const char* title;
  double (*value)(const SweepReportRow&);
  bool whole;  ///< counts: only whole-number ticks
};

struct PlotSpec {
  const char* key;  ///< data-key of the svg
  const char* heading;
  PlotAxis x, y;
  bool front_line;  ///< draw the front as a step line through its points, sorted by x
};

double types_of(const SweepReportRow& r) { return r.types; }
double unique_panels_of(const SweepReportRow& r) { return r.unique_panels; }
double tolerance_of(const SweepReportRow& r) { return r.tolerance_mm; }
double surface_dev_of(const SweepReportRow& r) { return r.surface_dev_max_mm; }
double seconds_of(const SweepReportRow& r) { return r.seconds; }

const PlotSpec kPlots[] = {
    {"types_vs_tolerance", "Panel types against ε", {"ε [mm]", tolerance_of, false},
     {"panel types", types_of, true}, true},
    {"types_vs_surface_dev", "Panel types against surface deviation",
     {"surface deviation, max [mm]", surface_dev_of, false}, {"panel types", types_of, true}, false},
    {"unique_panels_vs_tolerance", "Unique panels against ε", {"ε [mm]", tolerance_of, false},
     {"unique panels", unique_panels_of, true}, false},
    {"seconds_vs_types", "Run time against panel types", {"panel types", types_of, true},
     {"run time [s]", seconds_of, false}, false},
};

// An axis from 0 (or the least value, when negative) to one tick step past the greatest value, so
// no point sits on the frame. Empty or zero ranges become 0…1: never a division by zero.
struct AxisScale {
  double lo = 0.0, hi = 1.0;
  std::vector<double> ticks;
};

AxisScale axis_scale(const std::vector<double>& values, bool whole) {
  AxisScale a;
  double top = 0.0;
  for (double v : values) a.lo = std::min(a.lo, v), top = std::max(top, v);
  if (!(top > a.lo)) top = a.lo + 1.0;
  std::vector<double> ticks = internal::nice_ticks(a.lo, top, kTickTarget);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : top - a.lo;
  a.hi = (std::floor(top / step + 1e-9) + 1.0) * step;
  ticks.push_back(a.hi);
  for (double t : ticks)
    if (!(whole && t != std::floor(t)) && (a.ticks.empty() || t > a.ticks.back())) a.ticks.push_back(t);
  return a;
}

struct PlotFrame {
  AxisScale x, y;
  double px_x(double v) const { return kLeft + (v - x.lo) / (x.hi - x.lo) * (kPlotW - kLeft - kRight); }
  double px_y(double v) const { return kPlotH - kBottom - (v - y.lo) / (y.hi - y.lo) * (kPlotH - kTop - kBottom); }
};

struct PlotPoint {
  const SweepReportRow* row;
  double x, y;
};

// Variants with figures whose plotted values are finite: a failed variant has no point.
std::vector<PlotPoint> plot_points(const SweepReport& report, const PlotSpec& spec) {
  std::vector<PlotPoint> points;
  for (const SweepReportRow& row : report.rows) {
    if (is_failed(row)) continue;
    const double x = spec.x.value(row), y = spec.y.value(row);
    if (std::isfinite(x) && std::isfinite(y)) points.push_back({&row, x, y});
  }
  return points;
}

PlotFrame plot_frame(const std::vector<PlotPoint>& points, const PlotSpec& spec) {
  std::vector<double> xs, ys;
  for (const PlotPoint& p : points) xs.push_back(p.x), ys.push_back(p.y);
  return {axis_scale(xs, spec.x.whole), axis_scale(ys, spec.y.whole)};
}

void write_axes(std::ostream& s, const PlotFrame& f, const PlotSpec& spec) {
  const double bottom = kPlotH - kBottom, right = kPlotW - kRight;
  for (double t : f.y.ticks)
    s << "<line class=\"grid\" x1=\"" << px(kLeft) << "\" x2=\"" << px(right) << "\" y1=\"" << px(f.px_y(t))
      << "\" y2=\"" << px(f.px_y(t)) << "\"/><text class=\"tick\" x=\"" << px(kLeft - 6) << "\" y=\""
      << px(f.px_y(t) + 4) << "\" text-anchor=\"end\">" << tick_label(t) << "</text>\n";
  for (double t : f.x.ticks)
    s << "<line class=\"axis\" x1=\"" << px(f.px_x(t)) << "\" x2=\"" << px(f.px_x(t)) << "\" y1=\"" << px(bottom)
      << "\" y2=\"" << px(bottom + 4) << "\"/><text class=\"tick\" x=\"" << px(f.px_x(t)) << "\" y=\""
      << px(bottom + 16) << "\" text-anchor=\"middle\">" << tick_label(t) << "</text>\n";
  s << "<line class=\"axis\" x1=\"" << px(kLeft) << "\" x2=\"" << px(right) << "\" y1=\"" << px(bottom)
    << "\" y2=\"" << px(bottom) << "\"/><line class=\"axis\" x1=\"" << px(kLeft) << "\" x2=\"" << px(kLeft)
    << "\" y1=\"" << px(kTop) << "\" y2=\"" << px(bottom) << "\"/>\n";
  s << "<text class=\"axis-label\" x=\"" << px((kLeft + right) / 2) << "\" y=\"" << px(kPlotH - 8)
    << "\" text-anchor=\"middle\">" << escape(spec.x.title) << "</text>\n<text class=\"axis-label\" "
    << "transform=\"translate(16 " << px((kTop + bottom) / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
    << escape(spec.y.title) << "</text>\n";
}

std::string point_tooltip(const PlotPoint& p, const PlotSpec& spec) {
  auto shown = [](double v, bool whole) { return whole ? tick_label(v) : fixed(v, 3); };
  return p.row->name + ": " + spec.x.title + " " + shown(p.x, spec.x.whole) + ", " + spec.y.title + " " +
         shown(p.y, spec.y.whole) + (p.row->pareto ? " (on the front)" : "");
}

// Others first, then the front's points on top of them, each in the rows' order.
void write_points(std::ostream& s, const std::vector<PlotPoint>& points, const PlotFrame& f, const PlotSpec& spec) {
  for (bool front : {false, true})
    for (const PlotPoint& p : points) {
      if (p.row->pareto != front) continue;
      s << "<circle" << (front ? " class=\"pareto\"" : "") << " cx=\"" << px(f.px_x(p.x)) << "\" cy=\""
        << px(f.px_y(p.y)) << "\" r=\"" << px(front ? kFrontRadius : kOtherRadius) << "\" data-variant=\""
        << escape(p.row->name) << "\"><title>" << escape(point_tooltip(p, spec)) << "</title></circle>\n";
      // Printed pages have no tooltips: the front's points carry their names.
      if (front)
        s << "<text class=\"point-label\" x=\"" << px(f.px_x(p.x) + kFrontRadius + 3) << "\" y=\""
          << px(f.px_y(p.y) - kFrontRadius) << "\">" << escape(p.row->name) << "</text>\n";
    }
}

// The front's best at each x (the fewest types at each ε): a staircase through the lowest front
// point of each x, along at one point's y to the next x, then to that point. The front weighs
// more than these two figures, so its other points lie above the line.
void write_front_line(std::ostream& s, std::vector<PlotPoint> points, const PlotFrame& f) {
  points.erase(std::remove_if(points.begin(), points.end(), [](const PlotPoint& p) { return !p.row->pareto; }),
               points.end());
  std::stable_sort(points.begin(), points.end(),
                   [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end(), [](const PlotPoint& a, const PlotPoint& b) { return a.x == b.x; }),
               points.end());
  if (points.size() < 2) return;
  s << "<path class=\"front-line\" d=\"M" << px(f.px_x(points[0].x)) << ',' << px(f.px_y(points[0].y));
  for (std::size_t i = 1; i < points.size(); ++i)
    s << " H" << px(f.px_x(points[i].x)) << " V" << px(f.px_y(points[i].y));
  s << "\"/>\n";
}

void write_plot(std::ostream& s, const SweepReport& report, const PlotSpec& spec) {
  const std::vector<PlotPoint> points = plot_points(report, spec);
  const PlotFrame frame = plot_frame(points, spec);
  s << "<div class=\"plot\">\n<h3>" << escape(spec.heading) << "</h3>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
    << "class=\"figure\" viewBox=\"0 0 " << kPlotW << ' ' << kPlotH << "\" width=\"" << kPlotW << "\" height=\""
    << kPlotH << "\" role=\"img\" data-key=\"" << spec.key << "\" data-points=\"" << points.size() << "\">\n";
  write_axes(s, frame, spec);
  if (spec.front_line) write_front_line(s, points, frame);
  write_points(s, points, frame, spec);
  if (points.empty())
    s << "<text class=\"empty\" x=\"" << px(frame.px_x(0.5 * (frame.x.lo + frame.x.hi))) << "\" y=\""
      << px(frame.px_y(0.5 * (frame.y.lo + frame.y.hi))) << "\" text-anchor=\"middle\">no variant finished</text>\n";
  s << "</svg>\n</div>\n";
}

void write_plots(std::ostream& s, const SweepReport& report) {
  s << "<section id=\"plots\" class=\"plots-section\">\n<h2>Trade-off plots</h2>\n<p class=\"caption\">Filled "
       "points are on the front, hollow ones are not; failed variants are not plotted. The dashed line in the "
       "first plot joins, at each ε, the fewest types on the front: what each millimetre of joint costs. The "
       "front also weighs surface deviation, panel count (and stock sheets), so some of its points lie above the "
       "line.</p>\n"
       "<div class=\"plots\">\n";
  for (const PlotSpec& spec : kPlots) write_plot(s, report, spec);
  s << "</div>\n</section>\n";
}

// ---------------------------------------------------------------------------------------------

void write_fabricate_section(std::ostream& s, const SweepReport& report) {
  s << "<section id=\"fabricate\">\n<h2>Make a package</h2>\n<p>The folder of any variant that finished (linked "
       "in the table) is a complete run: give it to <code>tessella fabricate</code> to make its fabrication package.";
  if (report.fabricate_example.empty()) {
    s << " No variant finished, so there is none to give yet.</p>\n</section>\n";
    return;
  }
  s << " For the front's first variant:</p>\n<pre><code data-key=\"fabricate_example\">"
    << escape(report.fabricate_example) << "</code></pre>\n</section>\n";
}

void write_page(std::ostream& s, const SweepReport& report) {
  s << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
    << "<meta charset=\"utf-8\"/>\n<meta name=\"generator\" content=\"tessella " << escape(report.tool_version)
    << "\"/>\n<title>Design sweep — " << escape(report.input) << "</title>\n<style>\n"
    << page_css() << "</style>\n</head>\n<body>\n";
  write_header(s, report);
  write_table(s, report);
  write_plots(s, report);
  write_fabricate_section(s, report);
  s << "<footer>tessella " << escape(report.tool_version) << " · input SHA-256 " << escape(report.input_sha256)
    << "</footer>\n</body>\n</html>\n";
}

}  // namespace

void write_sweep_html(const std::filesystem::path& path, const SweepReport& report) {
  write_file_atomically(path, [&](std::ostream& out) { write_page(out, report); }, true);
}

}  // namespace tessella
