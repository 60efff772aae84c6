#include <cstdio>
#include <set>

#include "formats/internal/draw_model.h"
#include "formats/internal/pdf_pages.h"

namespace tessella::internal {

namespace {

std::vector<std::string> general_notes(const SetContext& set) {
  const JobInfo& job = set.package.job;
  std::set<int> zones;
  int closing = 0;
  for (const Panel& panel : set.package.panels) zones.insert(panel.zone), closing += panel.is_closing ? 1 : 0;
  const AuditSummary& a = set.package.audit;
  const double mm = metres_per_unit(job.units) * 1000.0;
  std::vector<std::string> notes = {
      "All dimensions in millimetres. Do not scale from the drawings; work to figured dimensions.",
      "Glass make-up: " + glass_makeup(job) + ".",
      "Joint width " + fixed(job.joint_width_mm, 1) + " mm: every panel is cut to its nominal outline inset by " +
          fixed(job.joint_width_mm / 2, 1) + " mm on each edge (cut sizes on the type sheets).",
      "Stock sheets " + stock_sizes_text(job) + ", saw kerf " +
          fixed(job.kerf_mm, 1) + " mm.",
      std::to_string(a.panels) + " panels of " + std::to_string(a.types) + " types, " + std::to_string(a.joints) +
          " joints. Joint deviation max " + fixed(a.dev_max * mm, 2) + " mm against tolerance " +
          fixed(a.tolerance_absolute * mm, 2) + " mm: " + (a.pass ? "PASS" : "FAIL") + ".",
      mirror_policy(job),
      "Installation: panels are placed in sequence order, in " + std::to_string(zones.size()) +
          " zones, starting at the supported edge marked START Z1 on the key plans; every panel after the "
          "first is set against a placed neighbour. " + std::to_string(closing) + " closing panels. "
      "Closing panels (marked *) are fitted between placed panels on all three sides: survey their openings "
      "before they are installed.",
      "Panel IDs Tnn-mmmm: type and number within the type in installation order; full schedule in "
      "schedule.xlsx.",
  };
  // A remeshed run's first note: what the layout is, and what its figures are measured against.
  if (set.package.run.layout)
    notes.insert(notes.begin(), "The panels follow a remeshed layout of the design surface (" + set.package.run.layout->note +
                                    "), not the architect's triangles; surface deviations are measured against the "
                                    "design surface. report.html sets both layouts side by side.");
  return notes;
}

std::string edge_list(const std::array<Eigen::Vector2d, 3>& p) {
  std::string text;
  for (int k = 0; k < 3; ++k) text += (k ? " / " : "") + fixed((p[(k + 1) % 3] - p[k]).norm(), 1);
  return text;
}

// Column stops of the register's tables, as shares of the column width.
constexpr std::array<double, 3> sheet_stops{0.0, 0.16, 0.88};
constexpr std::array<double, 7> type_stops{0.0, 0.09, 0.17, 0.24, 0.31, 0.59, 0.87};

void draw_register_row(Canvas& canvas, const SetContext& set, const RegisterRow& row, double x, double y, double w,
                       double size) {
  const auto cell = [&](double stop, const std::string& text, bool bold = false, double room = 1.0) {
    double fit = size;
    while (fit > 0.7 * size && canvas.text_width(text, fit, bold) > room * w - 1.0) fit -= 0.1;
    canvas.text({x + stop * w, y}, fit, text, Anchor::left, bold);
  };
  switch (row.kind) {
    case RegisterRow::Kind::heading:
      if (row.index < 0) return;  // the blank line before a list
      canvas.text({x, y}, 1.25 * size,
                  std::string(row.index == 0 ? "Drawing list" : "Types") + (row.continued ? " (continued)" : ""),
                  Anchor::left, true);
      return;
    case RegisterRow::Kind::sheet: {
      const SetSheet& sheet = set.sheets[row.index];
      cell(sheet_stops[0], sheet.number);
      cell(sheet_stops[1], sheet.title, false, sheet_stops[2] - sheet_stops[1]);
      cell(sheet_stops[2], sheet.scale.empty() ? "as noted" : sheet.scale);
      return;
    }
    case RegisterRow::Kind::type_header: {
      const std::array<const char*, 7> head{"Type", "Qty", "F", "B", "Nominal l0 / l1 / l2", "Cut l0 / l1 / l2",
                                            "Sheet"};
      for (size_t c = 0; c < head.size(); ++c) cell(type_stops[c], head[c], true);
      return;
    }
    case RegisterRow::Kind::type: {
      const PanelType& type = set.package.types[row.index];
      const CutTriangle& cut = set.plan.types[row.index].cut;
      canvas.fill_polygon({{x - 4, y - 0.75 * size}, {x - 1, y - 0.75 * size}, {x - 1, y}, {x - 4, y}},
                          type_colour(row.index));
      const std::array<std::string, 7> cells{type.id,
                                             std::to_string(type.count),
                                             std::to_string(type.front_count),
                                             std::to_string(type.back_count),
                                             edge_list(cut.nominal_mm),
                                             edge_list(cut.cut_mm),
                                             set.sheets[set.sheet_of_type[row.index]].number};
      for (size_t c = 0; c < cells.size(); ++c) cell(type_stops[c], cells[c]);
      return;
    }
  }
}

void draw_register_columns(Canvas& canvas, const SetContext& set, const RegisterGeometry& g, int page,
                           int first_column, double top) {
  const auto& columns = set.register_pages[page];
  for (size_t c = 0; c < columns.size(); ++c) {
    const double x = set.area_x + (first_column + c) * (g.column_w_mm + g.gap_mm);
    double y = top;
    for (const RegisterRow& row : columns[c]) {
      draw_register_row(canvas, set, row, x, y, g.column_w_mm, g.text_mm);
      y += g.row_mm;
    }
  }
}

double cover_header_mm(const SetContext& set) {
  const bool large = set.format.width_mm > 600;
  return (large ? 36.0 : 24.0) + (set.package.run.layout ? (large ? 7.0 : 4.5) : 0.0);
}

}  // namespace

RegisterGeometry register_geometry(const SetContext& set) {
  RegisterGeometry g;
  g.text_mm = set.format.width_mm > 600 ? 3.0 : 2.2;
  g.row_mm = 1.5 * g.text_mm;
  // A column holds a type row (ID, counts, two edge lists, sheet) at this text size.
  const double least_w = 64.0 * g.text_mm;
  g.columns = std::max(2, static_cast<int>((set.area_w + g.gap_mm) / (least_w + g.gap_mm)));
  g.column_w_mm = (set.area_w - (g.columns - 1) * g.gap_mm) / g.columns;
  g.cover_top_mm = set.area_y + cover_header_mm(set) + g.row_mm;
  g.sheet_top_mm = set.area_y + 2.5 * g.row_mm;
  const double bottom = set.area_y + set.area_h;
  g.cover_rows = static_cast<int>((bottom - g.cover_top_mm) / g.row_mm) + 1;
  g.sheet_rows = static_cast<int>((bottom - g.sheet_top_mm) / g.row_mm) + 1;
  return g;
}

namespace {

// The rows flowed down columns of `cover_rows` on the cover (its first column is the notes'),
// then of g.sheet_rows on register sheets.
RegisterPages flow(const std::vector<RegisterRow>& rows, const RegisterGeometry& g, int cover_rows) {
  using Kind = RegisterRow::Kind;
  RegisterPages pages(1);
  int room = 0;  // rows left in the current column
  const auto new_column = [&] {
    const bool cover = pages.size() == 1;
    if (static_cast<int>(pages.back().size()) == (cover ? g.columns - 1 : g.columns)) pages.emplace_back();
    pages.back().emplace_back();
    room = pages.size() == 1 ? cover_rows : g.sheet_rows;
  };
  new_column();
  for (const RegisterRow& row : rows) {
    // A heading keeps its table header and first row with it, after a blank line unless it opens
    // the column; a table row at a column's top gets its heading (and header) again.
    const bool blank_before = row.kind == Kind::heading && !pages.back().back().empty();
    const int needs = (row.kind == Kind::heading ? (row.index == 1 ? 3 : 2) : 1) + (blank_before ? 1 : 0);
    if (room < needs) {
      new_column();
      if (row.kind == Kind::sheet) pages.back().back().push_back({Kind::heading, 0, true}), --room;
      if (row.kind == Kind::type)
        pages.back().back().push_back({Kind::heading, 1, true}),
            pages.back().back().push_back({Kind::type_header, 0, true}), room -= 2;
    }
    if (row.kind == Kind::heading && !pages.back().back().empty()) {
      pages.back().back().push_back({Kind::heading, -1});  // the blank line
      --room;
    }
    pages.back().back().push_back(row);
    --room;
  }
  return pages;
}

}  // namespace

RegisterPages register_pages(const SetContext& set, const RegisterGeometry& g) {
  using Kind = RegisterRow::Kind;
  std::vector<RegisterRow> rows{{Kind::heading, 0}};
  for (size_t i = 0; i < set.sheets.size(); ++i) rows.push_back({Kind::sheet, static_cast<int>(i)});
  rows.push_back({Kind::heading, 1});
  rows.push_back({Kind::type_header, 0});
  for (size_t t = 0; t < set.package.types.size(); ++t) rows.push_back({Kind::type, static_cast<int>(t)});
  RegisterPages pages = flow(rows, g, g.cover_rows);
  if (pages.size() > 1) return pages;
  // All on the cover: columns balanced, the shortest column height that still holds it.
  int low = 1, high = g.cover_rows;
  while (low < high) {
    const int mid = (low + high) / 2;
    if (flow(rows, g, mid).size() == 1) high = mid; else low = mid + 1;
  }
  return flow(rows, g, low);
}

void draw_register_sheet(Canvas& canvas, const SetContext& set, int page) {
  const RegisterGeometry g = register_geometry(set);
  canvas.text({set.area_x, set.area_y + 1.2 * g.row_mm}, 1.5 * g.text_mm,
              "Drawing register, continued from " + set.sheets[0].number + " (sheet " + std::to_string(page + 1) +
                  " of the register)",
              Anchor::left, true);
  draw_register_columns(canvas, set, g, page, 0, g.sheet_top_mm);
}

void draw_cover(Canvas& canvas, const SetContext& set) {
  const JobInfo& job = set.package.job;
  const bool large = set.format.width_mm > 600;
  const double x = set.area_x;
  double y = set.area_y + (large ? 12 : 8);
  canvas.text({x, y}, large ? 12 : 7, job.project_name, Anchor::left, true);
  y += large ? 9 : 6;
  canvas.text({x, y}, large ? 5 : 3.5,
              "Glass panel drawing set" + std::string(job.client.empty() ? "" : " for " + job.client) + ", revision " +
                  job.revision + ", " + job.status + ", issued " + job.issue_date,
              Anchor::left);
  y += large ? 7 : 4.5;
  const size_t count = set.sheets.size();
  canvas.text({x, y}, large ? 4 : 2.8,
              "This set: " + std::to_string(count) + " sheets, " + set.sheets.front().number + " to " +
                  set.sheets.back().number + ", listed in the drawing register below",
              Anchor::left, true);
  // A remeshed run says so under the project lines: its panels are not the architect's triangles.
  if (set.package.run.layout) {
    y += large ? 7 : 4.5;
    canvas.text({x, y}, large ? 4 : 2.8, set.package.run.layout->note, Anchor::left, true, blue);
  }

  // Column 1: general notes and the key plan legend; the register flows down the others.
  const RegisterGeometry g = register_geometry(set);
  const double size = g.text_mm, w1 = g.column_w_mm;
  y = g.cover_top_mm - g.row_mm;
  canvas.text({x, y}, 1.25 * size, "General notes", Anchor::left, true);
  y += g.row_mm * 1.3;
  int n = 1;
  for (const std::string& note : general_notes(set)) {
    canvas.text({x, y}, size, std::to_string(n++) + ".");
    y = draw_wrapped(canvas, {x + 2.2 * size, y}, w1 - 2.2 * size, size, note) + 0.4 * size;
  }
  y += g.row_mm;
  canvas.text({x, y}, 1.25 * size, "Key plan legend", Anchor::left, true);
  y += g.row_mm * 1.3;
  draw_wrapped(canvas, {x, y}, w1, size,
               "Fill colour = panel type (see Types); first line the panel ID, second line the installation sequence "
               "number and the face mark F (front face out) or B (back face out, turned over); * marks a closing "
               "panel; heavy lines are zone boundaries; START marks each zone's first panel. A panel across a match "
               "line is labelled on both sheets.");
  draw_register_columns(canvas, set, g, 0, 1, g.cover_top_mm);

  const Strip strip = notes_strip(set);
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, large ? 2.5 : 2.0,
               "The drawing register lists every sheet of this set and every panel type with the sheet it is drawn "
               "on" + std::string(set.register_pages.size() > 1 ? "; it continues on the register sheets that follow "
                                                                  "this cover. "
                                                                : ". ") + mirror_policy(job));
}

}  // namespace tessella::internal
