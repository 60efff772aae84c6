#include "fabricate/cutting_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <tbb/parallel_for.h>

#include "core/errors.h"
#include "fabricate/internal/plane_geometry.h"
#include "fabricate/internal/sheet_cuts.h"
#include "fabricate/internal/strip_packer.h"

namespace tessella {

namespace {

using internal::Rigid;
using internal::Tri;
using internal::Vec2;
using internal::triangle_area;

std::string mm_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

std::string stock_text(const std::vector<StockSize>& stock) {
  std::string text;
  for (const StockSize& s : stock) text += (text.empty() ? "" : ", ") + mm_text(s.width_mm) + " x " + mm_text(s.height_mm);
  return text + " mm";
}

void check_job(const JobInfo& job, const CuttingPlanOptions& options) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (job.stock_sizes.empty()) throw InvalidInput("stock sizes: give at least one sheet size");
  for (const StockSize& s : job.stock_sizes)
    if (!finite(s.width_mm) || !finite(s.height_mm) || s.width_mm <= 0 || s.height_mm <= 0)
      throw InvalidInput("sheet size " + mm_text(s.width_mm) + " x " + mm_text(s.height_mm) + " mm must be positive");
  if (!finite(job.kerf_mm) || job.kerf_mm < 0)
    throw InvalidInput("kerf " + mm_text(job.kerf_mm) + " mm must not be negative");
  for (const StockSize& s : job.stock_sizes)
    if (!finite(options.edge_margin_mm) || options.edge_margin_mm < 0 ||
        2 * options.edge_margin_mm >= std::min(s.width_mm, s.height_mm))
      throw InvalidInput("sheet edge margin " + mm_text(options.edge_margin_mm) +
                         " mm must be non-negative and leave room on every sheet size");
}

std::string sheet_id(int number) {
  char text[16];
  std::snprintf(text, sizeof text, "S%02d", number);
  return text;
}

/// Every type's panels in the order they are handed to the sheets: front panels first, then
/// back panels, each in sequence order, as the drawings list them.
std::vector<std::vector<int>> panel_queues(const Package& package) {
  std::vector<std::vector<int>> queues(package.types.size());
  for (size_t t = 0; t < package.types.size(); ++t) {
    for (const int i : package.types[t].panels)
      if (!package.panels.at(i).is_back) queues[t].push_back(i);
    for (const int i : package.types[t].panels)
      if (package.panels.at(i).is_back) queues[t].push_back(i);
  }
  return queues;
}

struct StockSheet {
  int stock = 0;
  internal::PackedSheet packed;
};

/// Packs `remaining` on sheets of `stock`, jumbo first: the first size that takes a part.
std::vector<StockSheet> pack_all(internal::StripPacker& packer, std::vector<int> remaining,
                                 const std::vector<StockSize>& stock, double margin, const std::vector<int>& sizes) {
  std::vector<StockSheet> sheets;
  const auto any_left = [&] { return std::any_of(remaining.begin(), remaining.end(), [](int n) { return n > 0; }); };
  while (any_left()) {
    bool placed = false;
    for (const int s : sizes) {
      internal::PackedSheet packed = packer.fill_sheet(remaining, stock[s].width_mm, stock[s].height_mm, margin);
      if (packed.parts == 0) continue;
      sheets.push_back({s, std::move(packed)});
      placed = true;
      break;
    }
    if (!placed) return {};  // a part fits none of `sizes`
  }
  return sheets;
}

double stock_area(const StockSize& s) { return s.width_mm * s.height_mm; }

/// The last sheet's parts on the smallest smaller size that holds them on fewer square metres.
void shrink_last_sheet(internal::StripPacker& packer, std::vector<StockSheet>& sheets,
                       const std::vector<StockSize>& stock, double margin) {
  if (sheets.empty() || stock.size() < 2) return;
  const StockSheet& last = sheets.back();
  std::vector<int> parts(packer.type_count(), 0);
  for (const auto& strip : last.packed.strips)
    for (const auto& slot : strip.slots) ++parts[slot.type];
  std::vector<int> smaller;
  for (int s = 0; s < static_cast<int>(stock.size()); ++s)
    if (stock_area(stock[s]) < stock_area(stock[last.stock])) smaller.push_back(s);
  std::stable_sort(smaller.begin(), smaller.end(),
                   [&](int a, int b) { return stock_area(stock[a]) < stock_area(stock[b]); });
  for (const int s : smaller) {
    std::vector<StockSheet> trial = pack_all(packer, parts, stock, margin, {s});
    if (trial.empty() || trial.size() * stock_area(stock[s]) >= stock_area(stock[last.stock])) continue;
    sheets.pop_back();
    for (StockSheet& sheet : trial) sheets.push_back(std::move(sheet));
    return;
  }
}

double degrees_in_turn(double angle_rad) {
  double deg = std::fmod(angle_rad * 180.0 / std::numbers::pi, 360.0);
  if (deg < 0) deg += 360.0;
  if (deg >= 360.0 - 1e-9) deg = 0.0;
  return deg;
}

std::string layout_text(const internal::PackedSheet& packed, int types) {
  std::string heights;
  for (const auto& strip : packed.strips) heights += (heights.empty() ? "" : ", ") + mm_text(strip.height);
  return std::to_string(packed.strips.size()) + " strips along " + (packed.along_y ? "y" : "x") + " (" +
         mm_text(packed.length) + " mm), heights " + heights + " mm; " + std::to_string(packed.parts) +
         " parts of " + std::to_string(types) + " types";
}

Rigid direction_to_sheet(const internal::PackedSheet& packed, const StockSize& size) {
  // Sheet-direction frame → sheet: strips along y are the frame turned a quarter counter-clockwise.
  return packed.along_y ? Rigid{std::numbers::pi / 2, Vec2(size.width_mm, 0.0)} : Rigid{};
}

/// The cut sequence of a packed sheet, in sheet mm.
std::vector<Cut> sheet_cut_sequence(const internal::StripPacker& packer, const StockSheet& sheet,
                                    const StockSize& size, double margin) {
  const Rigid to_sheet = direction_to_sheet(sheet.packed, size);
  std::vector<Cut> cuts;
  for (const internal::Segment& s : internal::sheet_cuts(sheet.packed, packer, margin))
    cuts.push_back({to_sheet(s.a), to_sheet(s.b)});
  return cuts;
}

/// The sheet layout of a packed sheet: parts handed their panels, figures (the cuts come apart).
SheetLayout sheet_layout(const Package& package, const internal::StripPacker& packer, const StockSheet& sheet,
                         const StockSize& size, std::vector<std::vector<int>>& queues,
                         std::vector<size_t>& next) {
  SheetLayout layout;
  layout.stock = sheet.stock;
  layout.width_mm = size.width_mm, layout.height_mm = size.height_mm;
  const Rigid to_sheet = direction_to_sheet(sheet.packed, size);
  std::vector<bool> has_type(package.types.size(), false);
  for (const auto& strip : sheet.packed.strips)
    for (const auto& slot : strip.slots) {
      Rigid motion = packer.slot_motion(slot, strip.height);
      motion.t.y() += strip.v0;
      motion = compose(to_sheet, motion);
      const int panel_index = queues[slot.type].at(next[slot.type]++);
      const Panel& panel = package.panels.at(panel_index);
      PlacedPart part;
      part.panel = panel_index;
      part.panel_id = panel.id;
      part.type = slot.type;
      part.type_id = package.types[slot.type].id;
      part.is_back = panel.is_back;
      part.corners_mm = moved(packer.cut_triangle(slot.type), motion);
      part.rotation_deg = degrees_in_turn(motion.angle_rad);
      part.translation_mm = motion.t;
      layout.used_area_mm2 += packer.cut_area(slot.type);
      has_type[slot.type] = true;
      layout.parts.push_back(std::move(part));
    }
  layout.yield_pct = 100.0 * layout.used_area_mm2 / stock_area(size);
  layout.layout = layout_text(sheet.packed, static_cast<int>(std::count(has_type.begin(), has_type.end(), true)));
  return layout;
}

}  // namespace

CutTriangle cut_triangle(const PanelType& type, const JobInfo& job) {
  const double mm = metres_per_unit(job.units) * 1000.0;
  const CanonicalTriangle& c = type.shape;
  if (!std::isfinite(c.x1) || !std::isfinite(c.x2) || !std::isfinite(c.y2) || c.x1 <= 0 ||
      c.y2 <= 0)
    throw InvalidInput("type " + type.id +
                       ": canonical triangle must be finite with x1 > 0 and y2 > 0");
  if (!std::isfinite(job.joint_width_mm) || job.joint_width_mm < 0)
    throw InvalidInput("joint width " + mm_text(job.joint_width_mm) + " mm must not be negative");
  CutTriangle t;
  t.nominal_mm = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(c.x1 * mm, 0.0),
                  Eigen::Vector2d(c.x2 * mm, c.y2 * mm)};
  const auto& p = t.nominal_mm;
  const double a = (p[2] - p[1]).norm(), b = (p[0] - p[2]).norm(), cc = (p[1] - p[0]).norm();
  const double perimeter = a + b + cc;
  t.nominal_area_mm2 = triangle_area(p);
  const double r = 2.0 * t.nominal_area_mm2 / perimeter;
  t.incenter_mm = (a * p[0] + b * p[1] + cc * p[2]) / perimeter;
  t.inset_mm = job.joint_width_mm / 2.0;
  if (t.inset_mm >= r)
    throw InvalidInput("type " + type.id + ": joint width " + mm_text(job.joint_width_mm) +
                       " mm leaves nothing to cut (the triangle's incircle diameter is " +
                       mm_text(2 * r) + " mm)");
  // Scaling about the incenter by (r − d)/r moves every edge line inward by exactly d.
  const double scale = (r - t.inset_mm) / r;
  for (int k = 0; k < 3; ++k) t.cut_mm[k] = t.incenter_mm + scale * (p[k] - t.incenter_mm);
  t.cut_area_mm2 = t.nominal_area_mm2 * scale * scale;
  t.cut_inradius_mm = r - t.inset_mm;
  return t;
}

bool cut_triangle_fits_sheet(const Eigen::Matrix3d& corners, const JobInfo& job, double edge_margin_mm) {
  const Eigen::Vector3d c0 = corners.row(0), c1 = corners.row(1), c2 = corners.row(2);
  const double x1 = (c1 - c0).norm();
  if (!(x1 > 0)) return false;
  const Eigen::Vector3d along = (c1 - c0) / x1;
  const double x2 = (c2 - c0).dot(along), y2 = ((c2 - c0) - x2 * along).norm();
  PanelType type;
  type.id = "face";
  type.shape = {.x1 = x1, .x2 = x2, .y2 = y2};
  CutTriangle cut;
  try {
    cut = cut_triangle(type, job);
  } catch (const InvalidInput&) {
    return false;  // degenerate, or the joint is wider than the triangle
  }
  const internal::StripPacker packer({cut.cut_mm}, job.kerf_mm);
  for (const StockSize& s : job.stock_sizes)
    if (packer.fits(0, s.width_mm, s.height_mm, edge_margin_mm)) return true;
  return false;
}

CuttingPlan cutting_plan(const Package& package, const CuttingPlanOptions& options) {
  const JobInfo& job = package.job;
  check_job(job, options);
  const double margin = options.edge_margin_mm;
  CuttingPlan plan;
  plan.stock = job.stock_sizes;
  plan.kerf_mm = job.kerf_mm;
  plan.edge_margin_mm = margin;
  std::vector<Tri> cuts;
  std::vector<int> remaining;
  for (int t = 0; t < static_cast<int>(package.types.size()); ++t) {
    const PanelType& type = package.types[t];
    TypeCutting tc{.type = t, .type_id = type.id, .cut = cut_triangle(type, job), .sheets = {}};
    cuts.push_back(tc.cut.cut_mm);
    remaining.push_back(static_cast<int>(type.panels.size()));
    plan.types.push_back(std::move(tc));
  }
  internal::StripPacker packer(cuts, job.kerf_mm);
  for (int t = 0; t < static_cast<int>(cuts.size()); ++t) {
    bool fits = false;
    for (const StockSize& s : job.stock_sizes) fits = fits || packer.fits(t, s.width_mm, s.height_mm, margin);
    if (!fits && remaining[t] > 0) {
      const auto& q = cuts[t];
      throw InvalidInput("type " + package.types[t].id + ": cut triangle with edges " + mm_text((q[1] - q[0]).norm()) +
                         " x " + mm_text((q[2] - q[1]).norm()) + " x " + mm_text((q[0] - q[2]).norm()) +
                         " mm does not fit any of the stock sheets " + stock_text(job.stock_sizes) +
                         (margin > 0 ? " less their " + mm_text(margin) + " mm edge trim" : ""));
    }
  }
  std::vector<int> sizes(job.stock_sizes.size());
  for (size_t s = 0; s < sizes.size(); ++s) sizes[s] = static_cast<int>(s);
  std::vector<StockSheet> sheets = pack_all(packer, remaining, job.stock_sizes, margin, sizes);
  shrink_last_sheet(packer, sheets, job.stock_sizes, margin);

  std::vector<std::vector<int>> queues = panel_queues(package);
  std::vector<size_t> next(queues.size(), 0);
  plan.sheets_per_stock.assign(job.stock_sizes.size(), 0);
  for (const StockSheet& sheet : sheets) {
    SheetLayout layout = sheet_layout(package, packer, sheet, job.stock_sizes[sheet.stock], queues, next);
    layout.number = static_cast<int>(plan.sheets.size()) + 1;
    layout.id = sheet_id(layout.number);
    for (const PlacedPart& part : layout.parts) {
      std::vector<int>& on = plan.types[part.type].sheets;
      if (on.empty() || on.back() != layout.number - 1) on.push_back(layout.number - 1);
    }
    ++plan.sheets_per_stock[sheet.stock];
    plan.glass_area_mm2 += layout.used_area_mm2;
    plan.stock_area_mm2 += stock_area(job.stock_sizes[sheet.stock]);
    plan.sheets.push_back(std::move(layout));
  }
  // Each sheet's cuts depend on its own layout only.
  tbb::parallel_for(size_t{0}, sheets.size(), [&](size_t i) {
    plan.sheets[i].cuts = sheet_cut_sequence(packer, sheets[i], job.stock_sizes[sheets[i].stock], margin);
  });
  if (plan.stock_area_mm2 > 0) plan.yield_pct = 100.0 * plan.glass_area_mm2 / plan.stock_area_mm2;
  const StockSize& jumbo = job.stock_sizes.front();
  const double trimmed = (jumbo.width_mm - 2 * margin) * (jumbo.height_mm - 2 * margin);
  plan.area_bound_sheets = static_cast<int>(std::ceil(plan.glass_area_mm2 / trimmed - 1e-9));
  return plan;
}

PartIncircle part_incircle(const PlacedPart& part) {
  const auto& t = part.corners_mm;
  const double a = (t[2] - t[1]).norm(), b = (t[0] - t[2]).norm(), c = (t[1] - t[0]).norm();
  const double area = 0.5 * std::abs((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
  return {(a * t[0] + b * t[1] + c * t[2]) / (a + b + c), 2 * area / (a + b + c)};
}

}  // namespace tessella
