#include "formats/internal/report_convergence.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "formats/internal/number_text.h"

namespace tessella::internal {
namespace {

// The plot's frame in px: iterations first … last across, log10 of the deviation in mm from
// log_lo to log_hi (whole decades) up.
struct ConvergencePlot {
  static constexpr double W = 760, H = 280, left = 64, right = 110, top = 16, bottom = 40;
  static constexpr double plot_w = W - left - right, plot_h = H - top - bottom;
  int first = 0, last = 1;
  double log_lo = 0.0, log_hi = 1.0;
  double x_of(int it) const { return left + double(it - first) / (last - first) * plot_w; }
  double y_of(double v) const {
    const double l = std::log10(std::max(v, std::pow(10.0, log_lo)));
    return top + plot_h - (l - log_lo) / (log_hi - log_lo) * plot_h;
  }
};

// Decades covering ε and every positive deviation of the history; at least one iteration across.
ConvergencePlot convergence_plot(const std::vector<IterationRecord>& history,
                                 const ReportUnits& units) {
  double lo = units.eps_mm, hi = units.eps_mm;
  for (const IterationRecord& r : history)
    for (double v : {r.max_joint_dev * units.mm, r.mean_joint_dev * units.mm})
      if (v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
  ConvergencePlot plot;
  plot.log_lo = std::floor(std::log10(lo));
  plot.log_hi = std::max(std::ceil(std::log10(hi)), plot.log_lo + 1);
  plot.first = history.front().iteration;
  plot.last = std::max(history.back().iteration, plot.first + 1);
  return plot;
}

// A grid line and label per decade, whole iterations along the bottom, the two axes.
void write_axes(std::ostream& s, const ConvergencePlot& P) {
  const double left = P.left, top = P.top, plot_w = P.plot_w, plot_h = P.plot_h;
  for (double d = P.log_lo; d <= P.log_hi + 1e-9; d += 1.0) {
    const double y = P.y_of(std::pow(10.0, d));
    s << "<line class=\"grid\" x1=\"" << px(left) << "\" x2=\"" << px(left + plot_w) << "\" y1=\""
      << px(y) << "\" y2=\"" << px(y) << "\"/><text class=\"tick\" x=\"" << px(left - 6)
      << "\" y=\"" << px(y + 4) << "\" text-anchor=\"end\">" << tick_label(std::pow(10.0, d))
      << "</text>\n";
  }
  for (double t : nice_ticks(P.first, P.last, 8)) {
    if (t != std::floor(t)) continue;
    s << "<text class=\"tick\" x=\"" << px(P.x_of(static_cast<int>(t))) << "\" y=\""
      << px(top + plot_h + 16) << "\" text-anchor=\"middle\">" << tick_label(t) << "</text>\n";
  }
  s << "<line class=\"axis\" x1=\"" << px(left) << "\" x2=\"" << px(left + plot_w) << "\" y1=\""
    << px(top + plot_h) << "\" y2=\"" << px(top + plot_h) << "\"/><line class=\"axis\" x1=\""
    << px(left) << "\" x2=\"" << px(left) << "\" y1=\"" << px(top) << "\" y2=\"" << px(top + plot_h)
    << "\"/>\n";
}

// The max and mean polylines, then a point per iteration carrying its figures.
void write_series(std::ostream& s, const ConvergencePlot& P,
                  const std::vector<IterationRecord>& history, double mm) {
  for (const char* series : {"max", "mean"}) {
    const bool is_max = series[1] == 'a';
    s << "<polyline class=\"series-" << series << "\" points=\"";
    for (size_t i = 0; i < history.size(); ++i) {
      const IterationRecord& r = history[i];
      s << (i ? " " : "") << px(P.x_of(r.iteration)) << ','
        << px(P.y_of((is_max ? r.max_joint_dev : r.mean_joint_dev) * mm));
    }
    s << "\"/>\n";
  }
  for (const IterationRecord& r : history)
    s << "<circle class=\"point-max\" cx=\"" << px(P.x_of(r.iteration)) << "\" cy=\""
      << px(P.y_of(r.max_joint_dev * mm)) << "\" r=\"3\" data-iteration=\"" << r.iteration
      << "\" data-types=\"" << r.types << "\" data-max-mm=\"" << exact(r.max_joint_dev * mm)
      << "\" data-mean-mm=\"" << exact(r.mean_joint_dev * mm) << "\"/>"
      << "<circle class=\"point-mean\" cx=\"" << px(P.x_of(r.iteration)) << "\" cy=\""
      << px(P.y_of(r.mean_joint_dev * mm)) << "\" r=\"2.5\"/>\n";
}

// The iteration whose panels the package holds: with class merging, the iterations after it
// tried fewer classes and did not meet ε.
const IterationRecord& kept_iteration(const Package& package) {
  const IterationRecord* kept = &package.run.history.back();
  for (const IterationRecord& r : package.run.history)
    if (r.iteration == package.run.result_iteration) kept = &r;
  return *kept;
}

// End labels for the two series and ε, pushed apart vertically so they never overlap.
void write_end_labels(std::ostream& s, const ConvergencePlot& P, const IterationRecord& end,
                      const ReportUnits& units) {
  struct Label {
    double y;
    std::string css, text;
  };
  const double mm = units.mm;
  std::vector<Label> labels = {
      {P.y_of(end.max_joint_dev * mm), "tick", "max " + fixed(end.max_joint_dev * mm, 3)},
      {P.y_of(end.mean_joint_dev * mm), "tick", "mean " + fixed(end.mean_joint_dev * mm, 3)},
      {P.y_of(units.eps_mm), "epsilon-label", "ε = " + fixed(units.eps_mm, 3) + " mm"}};
  std::stable_sort(labels.begin(), labels.end(),
                   [](const Label& a, const Label& b) { return a.y < b.y; });
  for (size_t i = 1; i < labels.size(); ++i)
    labels[i].y = std::max(labels[i].y, labels[i - 1].y + 13.0);
  const double overflow = labels.back().y - (P.top + P.plot_h + 4);
  for (Label& label : labels) label.y -= std::max(0.0, overflow);
  for (const Label& label : labels)
    s << "<text class=\"" << label.css << "\" x=\"" << px(P.left + P.plot_w + 6) << "\" y=\""
      << px(label.y + 4) << "\">" << label.text << "</text>\n";
}

void write_plot(std::ostream& s, const Package& package, const ReportUnits& units,
                const IterationRecord& end, bool kept_before_end) {
  const ConvergencePlot P = convergence_plot(package.run.history, units);
  s << "<p class=\"caption\">Maximum (solid) and mean (dashed) joint deviation per iteration, "
       "logarithmic "
       "scale, with the tolerance ε.</p>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "class=\"figure\" viewBox=\"0 0 "
    << P.W << ' ' << P.H << "\" width=\"" << P.W << "\" height=\"" << P.H
    << "\" role=\"img\" data-key=\"convergence\" "
    << "data-iterations=\"" << package.run.history.size() << "\">\n";
  write_axes(s, P);
  const double ey = P.y_of(units.eps_mm);
  s << "<line class=\"epsilon\" x1=\"" << px(P.left) << "\" x2=\"" << px(P.left + P.plot_w)
    << "\" y1=\"" << px(ey) << "\" y2=\"" << px(ey) << "\"/>\n";
  write_series(s, P, package.run.history, units.mm);
  if (kept_before_end)
    s << "<line class=\"kept\" x1=\"" << px(P.x_of(end.iteration)) << "\" x2=\""
      << px(P.x_of(end.iteration)) << "\" y1=\"" << px(P.top) << "\" y2=\"" << px(P.top + P.plot_h)
      << "\" data-key=\"kept_iteration\" data-value=\"" << end.iteration << "\"/>\n";
  write_end_labels(s, P, end, units);
  s << "<text class=\"axis-label\" x=\"" << px(P.left + P.plot_w / 2) << "\" y=\"" << px(P.H - 6)
    << "\" text-anchor=\"middle\">iteration</text>\n<text class=\"axis-label\" "
    << "transform=\"translate(16 " << px(P.top + P.plot_h / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">joint "
    << "deviation [mm]</text>\n</svg>\n";
}

// When the joints miss ε: which of the rationalization's caps ended it (none recorded: nothing).
std::string ending_of_unmet_run(const Package& package, const IterationRecord& end) {
  if (package.audit.violations == 0) return "";
  if (package.run.max_iterations > 0 &&
      static_cast<int>(package.run.history.size()) >= package.run.max_iterations)
    return "; ε was not met: the run used all " + std::to_string(package.run.max_iterations) +
           " iterations of its cap, at " + std::to_string(end.types) + " types";
  if (package.run.max_types > 0 && end.types >= package.run.max_types)
    return "; ε was not met: the run reached its class cap of " +
           std::to_string(package.run.max_types) +
           " types, so this geometry needs more freedom than the tolerances give it (more types, "
           "custom panels, "
           "or looser joint or surface tolerances)";
  return "";
}

// How the run went: its iterations and types, where it started, and when the kept iteration is not
// the last.
void write_caption(std::ostream& s, const Package& package, const IterationRecord& end,
                   bool kept_before_end) {
  s << "<p class=\"caption\">" << package.run.history.size() << " iterations; "
    << package.run.history.front().types << " → " << end.types << " types";
  if (package.run.design_classes > 0)
    s << "; the run started from the " << package.run.design_classes
      << " classes in which the design's own, unmoved triangles already met ε, and merged from "
         "there";
  if (package.run.start_classes > 0)
    s << "; the run grew from " << package.run.start_classes
      << " classes of the design's own, unmoved triangles (the best of the starts below the count "
         "at which they"
      << " met ε)";
  if (kept_before_end) {
    int most = 0;
    for (const IterationRecord& r : package.run.history) most = std::max(most, r.types);
    if (package.run.start_classes > 0)
      s << ", up to " << most << " while growing, then merged";
    else if (package.run.design_classes == 0)
      s << " (up to " << most << " while growing, then merged)";
    s << "; the panels are those of iteration " << end.iteration
      << " (marked), the last to meet ε — the iterations after it tried fewer types";
  }
  s << ending_of_unmet_run(package, end) << ".</p>\n";
}

}  // namespace

void write_convergence_section(std::ostream& s, const Package& package, const ReportUnits& units) {
  s << "<section id=\"convergence\">\n<h2>Convergence of the rationalization</h2>\n";
  if (package.run.history.empty()) {
    s << "<p class=\"caption\" data-key=\"history\" data-value=\"0\">No rationalize history in the "
         "package.</p>\n</section>\n";
    return;
  }
  const IterationRecord& end = kept_iteration(package);
  const bool kept_before_end = &end != &package.run.history.back();
  write_plot(s, package, units, end, kept_before_end);
  write_caption(s, package, end, kept_before_end);
  s << "</section>\n";
}

}  // namespace tessella::internal
