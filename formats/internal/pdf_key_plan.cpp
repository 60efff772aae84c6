#include <algorithm>
#include <cmath>
#include <map>

#include "formats/internal/draw_model.h"
#include "formats/internal/pdf_pages.h"

namespace tessella::internal {

namespace {

constexpr double id_text_mm = 3.0;    // font size: cap height ≈ 2.2 mm on paper
constexpr double info_text_mm = 2.8;

// Model mm in a view window → paper mm in the drawing area (y down).
struct ViewToPaper {
  double u0 = 0, v1 = 0, s = 1, x = 0, y = 0;
  PaperPoint operator()(const Eigen::Vector2d& p) const { return {x + (p.x() - u0) * s, y + (v1 - p.y()) * s}; }
};

std::vector<PaperPoint> paper_triangle(const ViewToPaper& map, const std::array<Eigen::Vector2d, 3>& t) {
  return {map(t[0]), map(t[1]), map(t[2])};
}

// Edges of panel p where the zone changes or the surface (or the view) ends: drawn heavy.
std::vector<int> heavy_edges(const Package& package, const KeyPlan& key, int p) {
  const Panel& panel = package.panels[p];
  std::vector<int> edges;
  for (int k = 0; k < 3; ++k) {
    const int u = panel.nodes[k], v = panel.nodes[(k + 1) % 3];
    int across = -1;
    for (const int g : panel.neighbours) {
      const auto& n = package.panels[g].nodes;
      const bool has_u = n[0] == u || n[1] == u || n[2] == u, has_v = n[0] == v || n[1] == v || n[2] == v;
      if (has_u && has_v) across = g;
    }
    if (across < 0 || package.panels[across].zone != panel.zone || key.view_of_panel[across] != key.view_of_panel[p])
      edges.push_back(k);
  }
  return edges;
}

// First panel of every zone (lowest sequence), by zone.
std::map<int, int> zone_starts(const Package& package) {
  std::map<int, int> first;
  for (int p = 0; p < static_cast<int>(package.panels.size()); ++p) {
    auto [it, added] = first.emplace(package.panels[p].zone, p);
    if (!added && package.panels[p].sequence < package.panels[it->second].sequence) it->second = p;
  }
  return first;
}

std::string key_sheet_number(const SetContext& set, KeyView view, int row, int col) {
  for (const SetSheet& s : set.sheets)
    if (s.kind == SetSheet::Kind::key_tile) {
      const KeyPlanSheet& ks = set.key.sheets[s.a];
      if (ks.view == view && ks.tile_row == row && ks.tile_column == col) return s.number;
    }
  return "";
}

// A bar of a round length between 40 and 100 mm on paper, labelled in metres.
void scale_bar(Canvas& canvas, const PaperPoint& at, int scale) {
  double length_mm = 1000.0;
  for (const double m : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0})
    if (m * 1000.0 / scale <= 100.0) length_mm = m * 1000.0;
  const double paper = length_mm / scale;
  for (int i = 0; i < 5; ++i) {
    const double a = at.x() + paper * i / 5, b = at.x() + paper * (i + 1) / 5;
    if (i % 2 == 0) canvas.fill_polygon({{a, at.y()}, {b, at.y()}, {b, at.y() + 1.5}, {a, at.y() + 1.5}}, black);
  }
  canvas.rectangle(at.x(), at.y(), paper, 1.5, 0.2, black);
  canvas.text({at.x(), at.y() - 1.2}, 2.5, "0");
  canvas.text({at.x() + paper, at.y() - 1.2}, 2.5, fixed(length_mm / 1000.0, length_mm < 1000 ? 1 : 0) + " m",
              Anchor::centre);
  canvas.text({at.x() + paper + 6, at.y() + 1.5}, 2.5, "1:" + std::to_string(scale));
}

void north_arrow(Canvas& canvas, const PaperPoint& at) {
  canvas.arrow({at.x(), at.y() + 12}, {at.x(), at.y()}, 0.5, black);
  canvas.text({at.x(), at.y() + 17}, 3.5, "N", Anchor::centre, true);
}

// Inradius of a paper triangle, mm.
double paper_inradius(const std::vector<PaperPoint>& t) {
  const double a = (t[1] - t[0]).norm(), b = (t[2] - t[1]).norm(), c = (t[0] - t[2]).norm();
  const Eigen::Vector2d e = t[1] - t[0], f = t[2] - t[0];
  return a + b + c > 0 ? std::abs(e.x() * f.y() - e.y() * f.x()) / (a + b + c) : 0.0;
}

// The label of a panel whose incircle is smaller than the scale was chosen for is drawn smaller,
// down to a 2.75 mm font (cap height 2 mm), so it overlaps its neighbours less.
void panel_label(Canvas& canvas, const Package& package, int p, const PaperPoint& c, double inradius_mm) {
  const Panel& panel = package.panels[p];
  const double k = std::clamp(inradius_mm / 7.0, 2.75 / id_text_mm, 1.0);
  const double id_text = k * id_text_mm, info_text = std::max(2.75, k * info_text_mm);
  canvas.text({c.x(), c.y() - 0.15}, id_text, panel.id, Anchor::centre, true);
  // Sequence and face mark as two words a clear gap apart (a condensed space is narrower than what
  // text extraction takes for a word break).
  const std::string sequence = std::to_string(panel.sequence);
  const std::string mark = std::string(panel.is_back ? "B" : "F") + (panel.is_closing ? " *" : "");
  const double gap = 0.6 * info_text, w1 = canvas.text_width(sequence, info_text),
               w2 = canvas.text_width(mark, info_text, true);
  const double left = c.x() - 0.5 * (w1 + gap + w2), y = c.y() + 0.85 * id_text + 0.3;
  canvas.text({left, y}, info_text, sequence);
  canvas.text({left + w1 + gap, y}, info_text, mark, Anchor::left, true, panel.is_back ? blue : black);
}

// START Zn where the key plan placed it, clear of every label, with a leader to the panel's label.
void start_mark(Canvas& canvas, const KeyPlanStart& start, const ViewToPaper& map) {
  const PaperPoint at = map(start.text_mm), to = map(start.panel_mm);
  const double size = 3.0;
  canvas.text(at + PaperPoint(0, 0.36 * size), size, "START Z" + std::to_string(start.zone), Anchor::centre, true, red);
  const Eigen::Vector2d d = to - at;
  // Leave the text box (key_start_half_*) and stop short of the label's box.
  const double leave = std::min(key_start_half_w_mm / std::max(std::abs(d.x()), 1e-9),
                                key_start_half_h_mm / std::max(std::abs(d.y()), 1e-9));
  const double arrive = std::min(key_label_half_w_mm / std::max(std::abs(d.x()), 1e-9),
                                 key_label_half_h_mm / std::max(std::abs(d.y()), 1e-9));
  if (leave + arrive < 1.0) canvas.arrow(at + leave * d, to - arrive * d, 0.35, red);
}

void view_notes(Canvas& canvas, const SetContext& set, const std::string& first) {
  const Strip strip = notes_strip(set);
  const double size = set.format.width_mm > 600 ? 2.5 : 2.0;
  draw_wrapped(canvas, {strip.x + 3, strip.y + 5}, strip.w - 6, size,
               first + " Fill colour = panel type. Each panel: ID; below it the installation sequence number and "
                       "the face mark F (front face out) or B (back face out, turned over); * = closing panel "
                       "(placed panels on all three sides); START Zn = first panel of zone n; heavy lines = "
                       "zone boundaries and free edges. " + mirror_policy(set.package.job));
}

}  // namespace

void draw_key_tile(Canvas& canvas, const SetContext& set, int key_sheet) {
  const Package& package = set.package;
  const KeyPlanSheet& ks = set.key.sheets[key_sheet];
  const KeyPlanView* view = nullptr;
  for (const KeyPlanView& v : set.key.views)
    if (v.view == ks.view) view = &v;
  const ViewToPaper map{ks.window_mm[0], ks.window_mm[3], 1.0 / view->scale, set.area_x, set.area_y};
  std::vector<char> labelled(package.panels.size(), 0);
  for (const int p : ks.panels) labelled[p] = 1;

  canvas.clip_to(set.area_x, set.area_y, set.area_w, set.area_h);
  // Fills by colour (the type's; greyed where the panel is labelled on another sheet), then the
  // outlines, the heavy edges and the closing panels' outlines, each in one operation.
  std::map<std::pair<int, bool>, PathBatch> fills;
  PathBatch outlines, heavy, closing;
  for (const int p : ks.drawn) {
    const auto t = paper_triangle(map, set.key.projected_mm[p]);
    fills[{package.panels[p].type, labelled[p] != 0}].add(t, true);
    outlines.add(t, true);
    for (const int k : heavy_edges(package, set.key, p)) heavy.add_line(t[k], t[(k + 1) % 3]);
  }
  for (const auto& [key, batch] : fills) {
    const Rgb fill = type_colour(key.first);
    canvas.fill(batch, key.second ? fill : Rgb{0.5 + 0.5 * fill.r, 0.5 + 0.5 * fill.g, 0.5 + 0.5 * fill.b});
  }
  canvas.stroke(outlines, 0.13, grey);
  canvas.stroke(heavy, 0.6, black);
  for (const int p : ks.panels)
    if (package.panels[p].is_closing) closing.add(paper_triangle(map, set.key.projected_mm[p]), true);
  canvas.stroke(closing, 0.35, red);
  for (size_t i = 0; i < ks.panels.size(); ++i) {
    const int p = ks.panels[i];
    panel_label(canvas, package, p, map(ks.label_mm[i]), paper_inradius(paper_triangle(map, set.key.projected_mm[p])));
  }
  for (const KeyPlanStart& start : ks.starts) start_mark(canvas, start, map);
  canvas.reset_clip();

  // Match lines at the tile's edges to the neighbouring sheets of the same view, named in the
  // band beyond the line (which shows the neighbour's panels, greyed and unlabelled).
  const PaperPoint t0 = map({ks.tile_mm[0], ks.tile_mm[3]}), t1 = map({ks.tile_mm[2], ks.tile_mm[1]});
  const double x0 = set.area_x, y0 = set.area_y, x1 = x0 + set.area_w, y1 = y0 + set.area_h;
  const struct {
    int dr, dc;
  } sides[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (const auto& side : sides) {
    const std::string other = key_sheet_number(set, ks.view, ks.tile_row + side.dr, ks.tile_column + side.dc);
    if (other.empty()) continue;
    const std::string text = "MATCH LINE - continued on " + other;
    if (side.dr == -1) canvas.line({x0, t0.y()}, {x1, t0.y()}, 0.5, red, 6.0), canvas.text({0.5 * (x0 + x1), y0 + 3.5}, 3.0, text, Anchor::centre, true, red);
    if (side.dr == 1) canvas.line({x0, t1.y()}, {x1, t1.y()}, 0.5, red, 6.0), canvas.text({0.5 * (x0 + x1), y1 - 1.2}, 3.0, text, Anchor::centre, true, red);
    if (side.dc == -1) canvas.line({t0.x(), y0}, {t0.x(), y1}, 0.5, red, 6.0), canvas.text({x0 + 3.5, 0.5 * (y0 + y1)}, 3.0, text, Anchor::centre, true, red, 90.0);
    if (side.dc == 1) canvas.line({t1.x(), y0}, {t1.x(), y1}, 0.5, red, 6.0), canvas.text({x1 - 1.2, 0.5 * (y0 + y1)}, 3.0, text, Anchor::centre, true, red, 90.0);
  }
  if (ks.view == KeyView::plan) north_arrow(canvas, {set.area_x + set.area_w - 8, set.area_y + 6});
  const Strip strip = notes_strip(set);
  scale_bar(canvas, {strip.x + strip.w - 140, strip.y + strip.h - 6}, view->scale);
  view_notes(canvas, set,
             std::string(key_view_name(ks.view)) + ": " + std::to_string(ks.panels.size()) + " panels labelled here; " +
                 (ks.view == KeyView::plan ? "panels up to 60 deg slope (steeper ones on the elevations)."
                                           : "panels steeper than 60 deg facing this way."));
}

void draw_key_overview(Canvas& canvas, const SetContext& set, int view_index) {
  const Package& package = set.package;
  const KeyPlanView& view = set.key.views[view_index];
  const double s = 1.0 / view.overview_scale;
  const double cu = 0.5 * (view.extent_mm[0] + view.extent_mm[2]), cv = 0.5 * (view.extent_mm[1] + view.extent_mm[3]);
  const ViewToPaper map{cu - 0.5 * set.area_w / s, cv + 0.5 * set.area_h / s, s, set.area_x, set.area_y};
  std::map<int, std::pair<Eigen::Vector2d, int>> zone_centre;
  std::map<int, PathBatch> fills;  // by zone: one fill per zone colour
  PathBatch heavy;
  for (const int p : view.panels) {
    const Panel& panel = package.panels[p];
    const auto t = paper_triangle(map, set.key.projected_mm[p]);
    fills[panel.zone].add(t, true);
    for (const int k : heavy_edges(package, set.key, p)) heavy.add_line(t[k], t[(k + 1) % 3]);
    auto& [sum, count] = zone_centre.try_emplace(panel.zone, Eigen::Vector2d::Zero(), 0).first->second;
    sum += set.key.label_mm[p];
    ++count;
  }
  for (const auto& [zone, batch] : fills) canvas.fill(batch, zone_colour(zone));
  canvas.stroke(heavy, 0.35, black);
  for (const auto& [zone, centre] : zone_centre)
    canvas.text(map(centre.first / centre.second) + PaperPoint(0, 1.2), 3.5, "Z" + std::to_string(zone),
                Anchor::centre, true);
  const std::map<int, int> starts = zone_starts(package);
  for (const auto& [zone, p] : starts)
    if (set.key.view_of_panel[p] == view.view) {
      const PaperPoint c = map(set.key.label_mm[p]);
      canvas.arrow(c + PaperPoint(-10, 10), c, 0.5, red);
      canvas.text(c + PaperPoint(-11, 14), 3.0, "START Z" + std::to_string(zone), Anchor::right, true, red);
    }
  // The sheet grid: each window with its drawing number.
  for (const SetSheet& sheet : set.sheets) {
    if (sheet.kind != SetSheet::Kind::key_tile || set.key.sheets[sheet.a].view != view.view) continue;
    const auto& w = set.key.sheets[sheet.a].tile_mm;
    const PaperPoint a = map({w[0], w[3]}), b = map({w[2], w[1]});
    canvas.stroke_polyline({a, {b.x(), a.y()}, b, {a.x(), b.y()}}, true, 0.5, blue, 5.0);
    canvas.text(a + PaperPoint(2, 6), 4.0, sheet.number, Anchor::left, true, blue);
  }
  if (view.view == KeyView::plan) north_arrow(canvas, {set.area_x + set.area_w - 8, set.area_y + 6});
  const Strip strip = notes_strip(set);
  scale_bar(canvas, {strip.x + strip.w - 140, strip.y + strip.h - 6}, view.overview_scale);
  view_notes(canvas, set,
             std::string(key_view_name(view.view)) + " overview: fill colour here = installation zone Zn (labelled); "
                 "blue dashed frames = the key plan sheets, numbered. On the numbered sheets:");
}

}  // namespace tessella::internal
