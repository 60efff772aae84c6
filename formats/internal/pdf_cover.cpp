#include <cstdio>
#include <set>

#include "formats/internal/draw_model.h"
#include "formats/internal/pdf_pages.h"

namespace tessella::internal {

namespace {

// One row of the drawing list; the cutting sheets of a type share one row (their numbers a range).
struct ListRow {
  std::string number, title, scale;
};

std::vector<ListRow> drawing_list(const SetContext& set) {
  std::vector<ListRow> rows;
  for (size_t i = 0; i < set.sheets.size(); ++i) {
    const SetSheet& s = set.sheets[i];
    if (s.kind != SetSheet::Kind::cutting) {
      rows.push_back({s.number, s.title, s.scale.empty() ? "as noted" : s.scale});
      continue;
    }
    size_t j = i;
    while (j + 1 < set.sheets.size() && set.sheets[j + 1].kind == SetSheet::Kind::cutting) ++j;
    const size_t count = j - i + 1;
    rows.push_back({j > i ? s.number + " to " + set.sheets[j].number : s.number,
                    "Cutting plans: " + std::to_string(count) + " stock sheet" + (count == 1 ? "" : "s"), "as noted"});
    i = j;
  }
  return rows;
}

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

}  // namespace

void draw_cover(Canvas& canvas, const SetContext& set) {
  const JobInfo& job = set.package.job;
  const bool large = set.format.width_mm > 600;
  const double x = set.area_x, y0 = set.area_y, w = set.area_w;
  const double size = large ? 3.0 : 2.2, row_h = 1.5 * size;
  double y = y0 + (large ? 12 : 8);
  canvas.text({x, y}, large ? 12 : 7, job.project_name, Anchor::left, true);
  y += large ? 9 : 6;
  canvas.text({x, y}, large ? 5 : 3.5,
              "Glass panel drawing set" + std::string(job.client.empty() ? "" : " for " + job.client) + ", revision " +
                  job.revision + ", issued " + job.issue_date,
              Anchor::left);
  // A remeshed run says so under the project line: its panels are not the architect's triangles.
  if (set.package.run.layout) {
    y += large ? 7 : 4.5;
    canvas.text({x, y}, large ? 4 : 2.8, set.package.run.layout->note, Anchor::left, true, blue);
  }
  y += large ? 10 : 6;
  const double top = y;

  // Column 1: the drawing list.
  const double col_w = w * 0.52;
  canvas.text({x, y}, 1.3 * size, "Drawing list", Anchor::left, true);
  y += row_h * 1.3;
  const double number_w = canvas.text_width("TS-0000 to TS-0000", size) + 4;
  double scale_x = x + col_w - 18;
  for (const ListRow& row : drawing_list(set)) {
    if (y > set.area_y + set.area_h - row_h) {
      canvas.text({x, y}, size, "(list continues in the PDF's page order)", Anchor::left, false, grey);
      break;
    }
    canvas.text({x, y}, size, row.number);
    canvas.text({x + number_w, y}, size, row.title);
    canvas.text({scale_x, y}, size, row.scale);
    y += row_h;
  }

  // Column 2: notes, legend and the type summary.
  const double x2 = x + col_w + 8, w2 = w - col_w - 8;
  y = top;
  canvas.text({x2, y}, 1.3 * size, "General notes", Anchor::left, true);
  y += row_h * 1.3;
  int n = 1;
  for (const std::string& note : general_notes(set)) {
    canvas.text({x2, y}, size, std::to_string(n++) + ".");
    y = draw_wrapped(canvas, {x2 + 2.2 * size, y}, w2 - 2.2 * size, size, note) + 0.4 * size;
  }
  y += row_h;
  canvas.text({x2, y}, 1.3 * size, "Types", Anchor::left, true);
  y += row_h * 1.3;
  const std::array<const char*, 7> head{"Type", "Qty", "Front", "Back", "Nominal l0 / l1 / l2", "Cut l0 / l1 / l2", ""};
  const std::array<double, 6> col{0, 0.09, 0.17, 0.26, 0.35, 0.67};
  for (size_t c = 0; c < col.size(); ++c) canvas.text({x2 + col[c] * w2, y}, size, head[c], Anchor::left, true);
  y += row_h;
  for (size_t t = 0; t < set.package.types.size(); ++t) {
    if (y > set.area_y + set.area_h - row_h) {
      canvas.text({x2, y}, size, "(more types on their own sheets)", Anchor::left, false, grey);
      break;
    }
    const PanelType& type = set.package.types[t];
    const CutTriangle& cut = set.plan.types[t].cut;
    canvas.fill_polygon({{x2 - 4, y - 0.75 * size}, {x2 - 1, y - 0.75 * size}, {x2 - 1, y}, {x2 - 4, y}}, type_colour(static_cast<int>(t)));
    std::string nominal, cut_text;
    for (int k = 0; k < 3; ++k) {
      nominal += (k ? " / " : "") + fixed((cut.nominal_mm[(k + 1) % 3] - cut.nominal_mm[k]).norm(), 1);
      cut_text += (k ? " / " : "") + fixed((cut.cut_mm[(k + 1) % 3] - cut.cut_mm[k]).norm(), 1);
    }
    const std::array<std::string, 6> cells{type.id, std::to_string(type.count), std::to_string(type.front_count),
                                           std::to_string(type.back_count), nominal, cut_text};
    for (size_t c = 0; c < cells.size(); ++c) canvas.text({x2 + col[c] * w2, y}, size, cells[c]);
    y += row_h;
  }

  const Strip strip = notes_strip(set);
  draw_wrapped(canvas, {strip.x + 3, strip.y + 6}, strip.w - 6, large ? 2.5 : 2.0,
               "Key plan legend: fill colour = panel type (see Types); first line the panel ID, second line the "
               "installation sequence number and the face mark F (front face out) or B (back face out, turned "
               "over); * marks a closing panel; heavy lines are zone boundaries; START marks each zone's first "
               "panel. " + mirror_policy(job));
}

}  // namespace tessella::internal
