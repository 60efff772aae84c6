#include "formats/write_drawing_set_pdf.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "core/errors.h"
#include "io/atomic_output.h"
#include "formats/internal/draw_model.h"
#include "formats/internal/package_preconditions.h"
#include "formats/internal/pdf_pages.h"

namespace tessella {

namespace {

using internal::Anchor;
using internal::Canvas;
using internal::SetContext;
using internal::SetSheet;

constexpr double points_per_mm = 72.0 / 25.4;
constexpr double frame_left_mm = 20.0, frame_mm = 10.0, clearance_mm = 5.0;
constexpr double title_w_mm = 180.0, title_h_mm = 50.0;

std::string drawing_number(const JobInfo& job, int index, int count) {
  char digits[16];
  std::snprintf(digits, sizeof digits, count >= 1000 ? "%04d" : "%03d", index);
  return (job.drawing_prefix.empty() ? "" : job.drawing_prefix + "-") + digits;
}

std::string scale_text(int scale) { return "1:" + std::to_string(scale); }

std::string type_range(const Package& package, const std::vector<int>& types) {
  const std::string& first = package.types[types.front()].id;
  if (types.size() == 1) return "Panel type " + first + ": shop drawing";
  return "Panel types " + first + " to " + package.types[types.back()].id + ": shop drawings";
}

// Every sheet but the register's continuation sheets, in set order, numbers not yet given.
std::vector<SetSheet> drawing_sheets(const Package& package, const CuttingPlan& plan, const KeyPlan& key,
                                     const internal::TypeGrid& grid, const internal::CuttingGrid& cutting) {
  std::vector<SetSheet> sheets;
  sheets.push_back({SetSheet::Kind::cover, 0, 0, "", "Cover sheet and drawing register", "NTS"});
  for (size_t v = 0; v < key.views.size(); ++v) {
    const KeyPlanView& view = key.views[v];
    const std::string name = key_view_name(view.view);
    int tiles = 0;
    for (const KeyPlanSheet& s : key.sheets) tiles += s.view == view.view ? 1 : 0;
    if (tiles > 1)
      sheets.push_back({SetSheet::Kind::key_overview, static_cast<int>(v), 0, "",
                        "Key plan: " + name + ", zones and sheet grid", scale_text(view.overview_scale)});
    for (size_t s = 0; s < key.sheets.size(); ++s) {
      if (key.sheets[s].view != view.view) continue;
      const KeyPlanSheet& ks = key.sheets[s];
      std::string title = "Key plan: " + name;
      if (tiles > 1)
        title += ", sheet " + std::string(1, static_cast<char>('A' + ks.tile_row % 26)) +
                 std::to_string(ks.tile_column + 1);
      sheets.push_back({SetSheet::Kind::key_tile, static_cast<int>(s), 0, "", title, scale_text(view.scale)});
    }
  }
  for (size_t g = 0; g < grid.sheets.size(); ++g)
    sheets.push_back({SetSheet::Kind::types, static_cast<int>(g), 0, "", type_range(package, grid.sheets[g]),
                      grid.scales[g] > 0 ? scale_text(grid.scales[g]) : ""});
  const int per_page = std::max(1, cutting.columns * cutting.rows);
  const int stock = static_cast<int>(plan.sheets.size());
  for (int first = 0; first < stock; first += per_page) {
    const int count = std::min(per_page, stock - first);
    sheets.push_back({SetSheet::Kind::cutting, first, count, "",
                      count == 1 ? "Cutting plan, stock sheet " + plan.sheets[first].id + " of " + std::to_string(stock)
                                 : "Cutting plans, stock sheets " + plan.sheets[first].id + " to " +
                                       plan.sheets[first + count - 1].id + " of " + std::to_string(stock),
                      scale_text(cutting.scale)});
  }
  return sheets;
}

// Per type, the numbers of the key plan sheets that label its panels, runs of consecutive sheets
// as "TS-003 to TS-006".
std::vector<std::string> key_sheets_of_types(const SetContext& set) {
  std::vector<std::vector<int>> sheets(set.package.types.size());
  for (int i = 0; i < static_cast<int>(set.sheets.size()); ++i) {
    if (set.sheets[i].kind != SetSheet::Kind::key_tile) continue;
    for (const int p : set.key.sheets[set.sheets[i].a].panels) {
      std::vector<int>& of_type = sheets[set.package.panels[p].type];
      if (of_type.empty() || of_type.back() != i) of_type.push_back(i);
    }
  }
  std::vector<std::string> texts;
  for (const std::vector<int>& list : sheets) {
    std::string text;
    for (size_t j = 0; j < list.size();) {
      size_t k = j;
      while (k + 1 < list.size() && list[k + 1] == list[k] + 1) ++k;
      text += (text.empty() ? "" : ", ") + set.sheets[list[j]].number +
              (k > j ? (k > j + 1 ? " to " : ", ") + set.sheets[list[k]].number : "");
      j = k + 1;
    }
    texts.push_back(text);
  }
  return texts;
}

// The register sheets the register needs after the cover: as many as its rows take, counting
// their own rows (each sheet is a row of the drawing list).
void add_register_sheets(SetContext& set) {
  const internal::RegisterGeometry geometry = internal::register_geometry(set);
  for (int continued = 0;; ++continued) {
    set.register_pages = internal::register_pages(set, geometry);
    if (static_cast<int>(set.register_pages.size()) - 1 <= continued) break;
    const int page = continued + 1;
    set.sheets.insert(set.sheets.begin() + page,
                      {SetSheet::Kind::register_continued, page, 0, "",
                       "Drawing register, continued (" + std::to_string(page + 1) + ")", "NTS"});
  }
  const int count = static_cast<int>(set.sheets.size());
  for (int i = 0; i < count; ++i) set.sheets[i].number = drawing_number(set.package.job, i + 1, count);
  set.key_sheets_of_type = key_sheets_of_types(set);
  set.sheet_of_type.assign(set.package.types.size(), 0);
  for (int i = 0; i < count; ++i)
    if (set.sheets[i].kind == SetSheet::Kind::types)
      for (const int t : set.type_grid.sheets[set.sheets[i].a]) set.sheet_of_type[t] = i;
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void draw_page(Canvas& canvas, const SetContext& set, int i) {
  const SetSheet& sheet = set.sheets[i];
  std::string scale;
  switch (sheet.kind) {
    case SetSheet::Kind::cover:
      internal::draw_cover(canvas, set);
      break;
    case SetSheet::Kind::key_overview:
      internal::draw_key_overview(canvas, set, sheet.a);
      break;
    case SetSheet::Kind::key_tile:
      internal::draw_key_tile(canvas, set, sheet.a);
      break;
    case SetSheet::Kind::register_continued:
      internal::draw_register_sheet(canvas, set, sheet.a);
      break;
    case SetSheet::Kind::types:
      scale = internal::draw_type_sheet(canvas, set, sheet.a);
      break;
    case SetSheet::Kind::cutting:
      scale = internal::draw_cutting_sheet(canvas, set, sheet.a, sheet.b);
      break;
  }
  internal::draw_sheet_frame(canvas, set, i, scale);
}

}  // namespace

SheetFormat sheet_format(SheetSize size) {
  switch (size) {
    case SheetSize::a0:
      return {"A0", 1189.0, 841.0};
    case SheetSize::a1:
      return {"A1", 841.0, 594.0};
    case SheetSize::a2:
      return {"A2", 594.0, 420.0};
    case SheetSize::a3:
      return {"A3", 420.0, 297.0};
  }
  return {};
}

std::array<double, 2> drawing_area_mm(SheetSize size) {
  const SheetFormat f = sheet_format(size);
  return {f.width_mm - frame_left_mm - frame_mm - 2 * clearance_mm,
          f.height_mm - 2 * frame_mm - title_h_mm - 2 * clearance_mm};
}

namespace internal {

// The revision history's box: the right end of the band left of the title block.
double revision_box_w_mm(const SheetFormat& f) { return f.width_mm > 600 ? 150.0 : 100.0; }

Strip notes_strip(const SetContext& set) {
  const double right = set.format.width_mm - frame_mm - title_w_mm - revision_box_w_mm(set.format);
  return {frame_left_mm, set.format.height_mm - frame_mm - title_h_mm, right - frame_left_mm, title_h_mm};
}

std::vector<Revision> revision_history(const JobInfo& job) {
  if (!job.revisions.empty()) return job.revisions;
  return {{job.revision, job.issue_date, job.status}};
}

// Revision, date and description of every issue, oldest first, in the box left of the title
// block; when more are listed than fit, the latest that fit.
void draw_revision_box(Canvas& canvas, const SetContext& set) {
  const SheetFormat& f = set.format;
  const double w = revision_box_w_mm(f), x = f.width_mm - frame_mm - title_w_mm - w;
  const double y = f.height_mm - frame_mm - title_h_mm;
  const bool large = f.width_mm > 600;
  const double size = large ? 2.5 : 2.0, row = 1.6 * size;
  canvas.rectangle(x, y, w, title_h_mm, 0.35, black);
  const std::vector<Revision> history = revision_history(set.package.job);
  const int room = static_cast<int>((title_h_mm - 2.3 * row) / row);
  const size_t first = history.size() > static_cast<size_t>(room) ? history.size() - room : 0;
  canvas.text({x + 1.5, y + 1.2 * row}, size, first > 0 ? "Revision history (latest " + std::to_string(room) + " of " +
                                                               std::to_string(history.size()) + ")"
                                                         : "Revision history",
              Anchor::left, true);
  const double c1 = x + 1.5, c2 = x + 0.13 * w, c3 = x + 0.36 * w;
  double by = y + 2.2 * row;
  canvas.text({c1, by}, size, "Rev", Anchor::left, false, grey);
  canvas.text({c2, by}, size, "Date", Anchor::left, false, grey);
  canvas.text({c3, by}, size, "Description", Anchor::left, false, grey);
  canvas.line({x, by + 0.35 * row}, {x + w, by + 0.35 * row}, 0.2, black);
  for (size_t i = first; i < history.size(); ++i) {
    by += row;
    const Revision& r = history[i];
    canvas.text({c1, by}, size, r.revision, Anchor::left, true);
    canvas.text({c2, by}, size, r.date);
    double text = size;
    while (text > 0.6 * size && canvas.text_width(r.description, text) > x + w - c3 - 1.5) text -= 0.1;
    canvas.text({c3, by}, text, r.description);
  }
}

void draw_sheet_frame(Canvas& canvas, const SetContext& set, int index, const std::string& scale) {
  const SheetFormat& f = set.format;
  const JobInfo& job = set.package.job;
  const SetSheet& sheet = set.sheets[index];
  canvas.rectangle(frame_left_mm, frame_mm, f.width_mm - frame_left_mm - frame_mm, f.height_mm - 2 * frame_mm,
                   0.7, black);
  const double x = f.width_mm - frame_mm - title_w_mm, y = f.height_mm - frame_mm - title_h_mm;
  canvas.rectangle(x, y, title_w_mm, title_h_mm, 0.5, black);
  const Strip strip = notes_strip(set);
  canvas.line({strip.x, strip.y}, {x, strip.y}, 0.35, black);
  draw_revision_box(canvas, set);
  // Rows of cells: {label, value, width share}; the widths of a row add up to the block's.
  struct Cell {
    const char* label;
    std::string value;
    double width;
  };
  const std::vector<std::vector<Cell>> rows{
      {{"Project", job.project_name, 110}, {"Client", job.client, 70}},
      {{"Title", sheet.title, 180}},
      {{"Drawing No.", sheet.number, 48}, {"Rev", job.revision, 17}, {"Status", job.status, 75}, {"Date", job.issue_date, 40}},
      {{"Drawn", job.drawn_by, 55}, {"Checked", job.checked_by, 55}, {"Scale", !scale.empty() ? scale : sheet.scale.empty() ? "NTS" : sheet.scale, 70}},
      {{"Sheet", std::to_string(index + 1) + " of " + std::to_string(set.sheets.size()), 55},
       {"Size", std::string(f.name) + " landscape", 55},
       {"Units", "mm; tessella " + job.tool_version, 70}}};
  const double row_h = title_h_mm / rows.size();
  for (size_t r = 0; r < rows.size(); ++r) {
    double cx = x;
    const double cy = y + r * row_h;
    if (r > 0) canvas.line({x, cy}, {x + title_w_mm, cy}, 0.25, black);
    for (size_t c = 0; c < rows[r].size(); ++c) {
      const Cell& cell = rows[r][c];
      if (c > 0) canvas.line({cx, cy}, {cx, cy + row_h}, 0.25, black);
      canvas.text({cx + 1.2, cy + 2.6}, 1.8, cell.label, Anchor::left, false, grey);
      double size = r <= 1 ? 3.5 : 3.0;
      while (size > 1.8 && canvas.text_width(cell.value, size, r <= 2) > cell.width - 3) size -= 0.25;
      canvas.text({cx + 1.5, cy + row_h - 1.8}, size, cell.value, Anchor::left, r <= 2);
      cx += cell.width;
    }
  }
}

Rgb type_colour(int type) {
  static constexpr std::array<Rgb, 12> palette{{{0.65, 0.81, 0.89},
                                                {0.98, 0.75, 0.44},
                                                {0.70, 0.87, 0.54},
                                                {0.98, 0.60, 0.60},
                                                {0.79, 0.70, 0.84},
                                                {1.00, 1.00, 0.60},
                                                {0.55, 0.83, 0.78},
                                                {0.99, 0.80, 0.90},
                                                {0.85, 0.85, 0.85},
                                                {0.80, 0.92, 0.77},
                                                {1.00, 0.93, 0.44},
                                                {0.74, 0.73, 0.86}}};
  const Rgb c = palette[type % palette.size()];
  // Past twelve types the palette repeats darker, so neighbours in T01 … order still differ.
  const double k = 1.0 - 0.15 * static_cast<double>((type / palette.size()) % 3);
  return {c.r * k, c.g * k, c.b * k};
}

Rgb zone_colour(int zone) { return type_colour(zone * 5 + 1); }

std::string glass_makeup(const JobInfo& job) {
  if (!job.glass_makeup.empty()) return job.glass_makeup;
  return fixed(job.glass_thickness_mm, 1) + " mm monolithic glass (make-up not specified: set glass_makeup)";
}

std::string mirror_policy(const JobInfo& job) {
  if (!job.allow_mirror)
    return "Mirror policy: no turned-over panels (run with --no-mirror); every panel is installed front face out.";
  return "Mirror policy: panels marked B are installed turned over (back face out). That is acceptable only for "
         "uncoated monolithic glass; for coated, laminated, fritted or insulating glass re-run with --no-mirror.";
}

}  // namespace internal

int write_drawing_set_pdf(const std::filesystem::path& path, const Package& package, const CuttingPlan& plan,
                           const KeyPlan& key, const DrawingSetOptions& options) {
  internal::check_package_references(package, "drawing set");
  const SheetFormat format = sheet_format(options.sheet);
  const auto area = drawing_area_mm(options.sheet);
  std::vector<CutTriangle> cuts;
  for (const auto& type : plan.types) cuts.push_back(type.cut);
  internal::TypeGrid grid = internal::type_grid(cuts, area[0], area[1], options.type_sheets == TypeSheets::packed,
                                                internal::type_cell_room(format));
  const internal::CuttingGrid cutting = internal::cutting_grid(plan, format, area[0], area[1]);
  SetContext set{package, plan, key, format, frame_left_mm + clearance_mm, frame_mm + clearance_mm, area[0], area[1],
                 drawing_sheets(package, plan, key, grid, cutting), std::move(grid), cutting, {}, {}, {}};
  add_register_sheets(set);
  std::string bytes;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_pdf_surface_create_for_stream(append, &bytes, format.width_mm * points_per_mm,
                                          format.height_mm * points_per_mm),
      cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw IoError(path.string() + ": cairo cannot create a PDF surface");
  // Fixed dates: cairo would otherwise stamp the clock into the document.
  const std::string date = package.job.issue_date.empty() ? "2000-01-01" : package.job.issue_date;
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, (date + "T00:00:00Z").c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, (date + "T00:00:00Z").c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE,
                                 (package.job.project_name + " drawing set").c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR,
                                 ("tessella " + package.job.tool_version).c_str());
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_scale(cr.get(), points_per_mm, points_per_mm);
  cairo_set_line_join(cr.get(), CAIRO_LINE_JOIN_ROUND);
  Canvas canvas(cr.get());
  for (int i = 0; i < static_cast<int>(set.sheets.size()); ++i) {
    draw_page(canvas, set, i);
    cairo_show_page(cr.get());
  }
  cr.reset();
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw IoError(path.string() + ": cairo failed writing the PDF: " +
                  cairo_status_to_string(cairo_surface_status(surface.get())));
  surface.reset();
  write_file_atomically(path, bytes);
  return static_cast<int>(set.sheets.size());
}

}  // namespace tessella
