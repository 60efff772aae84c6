#include "fabricate/cutting_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <Eigen/Geometry>

#include "core/errors.h"

namespace tessella {

namespace {

using Tri = std::array<Eigen::Vector2d, 3>;

std::string mm_text(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::Matrix2d rotation(double angle_rad) {
  Eigen::Matrix2d r;
  r << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  return r;
}

/// p ↦ R(angle) p + t.
struct Rigid {
  double angle_rad = 0.0;
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const { return rotation(angle_rad) * p + t; }
};

/// a ∘ b.
Rigid compose(const Rigid& a, const Rigid& b) { return {a.angle_rad + b.angle_rad, a(b.t)}; }

Tri moved(const Tri& tri, const Rigid& motion) {
  return {motion(tri[0]), motion(tri[1]), motion(tri[2])};
}

/// The largest s at which B + base + s·u still comes closer than `gap` to A (touches A when
/// gap = 0), or −∞ when it never does. A + (−B) is the convex hull of the 9 corner differences;
/// B + t stays ≥ gap from A iff t keeps ≥ gap from that hull. The hull grown by `gap` is the union
/// of the discs around its corners and the bands along its edges, and every segment between two
/// difference points lies inside the hull, so the far end of the line's intersection with all 9
/// discs and all 36 segments (moved by ±gap along their normals) is the far end of the line's
/// intersection with the grown hull: exact, no search.
double last_contact(const Tri& A, const Tri& B, const Eigen::Vector2d& base,
                    const Eigen::Vector2d& u, double gap) {
  std::array<Eigen::Vector2d, 9> d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d[3 * i + j] = A[i] - B[j] - base;
  const Eigen::Vector2d n(-u.y(), u.x());
  double best = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : d) {
    const double off = n.dot(p);
    if (std::abs(off) <= gap) best = std::max(best, u.dot(p) + std::sqrt(gap * gap - off * off));
  }
  for (int i = 0; i < 9; ++i)
    for (int j = i + 1; j < 9; ++j) {
      const Eigen::Vector2d e = d[j] - d[i];
      const double length = e.norm();
      if (length <= 0.0) continue;
      const Eigen::Vector2d normal = Eigen::Vector2d(-e.y(), e.x()) / length;
      // The segment itself lies inside the grown bands when gap > 0: only its offsets count.
      for (const double side : gap > 0.0 ? std::array{-1.0, 1.0} : std::array{0.0, 0.0}) {
        const Eigen::Vector2d p = d[i] + side * gap * normal;
        // Line s·u meets p + λ·e: s·u − λ·e = p.
        const double det = cross(u, -e);
        if (std::abs(det) < 1e-14 * length) continue;
        const double s = cross(p, -e) / det;
        const double lambda = cross(u, p) / det;
        if (lambda >= -1e-12 && lambda <= 1.0 + 1e-12) best = std::max(best, s);
      }
    }
  return best;
}

/// One way of laying the cut triangle in strips along +x of a strip frame: U parts (edge `edge`
/// on the strip's bottom line) at x = k·pitch, D parts (U turned by 180°) at x = k·pitch + offset,
/// both in the band 0 ≤ y ≤ height; strip order U0 D0 U1 D1 …; every part ≥ kerf from the others.
struct StripGeometry {
  int edge = 0;
  Rigid place_u, place_d;           ///< drawing frame → strip frame, for k = 0
  double pitch = 0.0;               ///< along the strip, U_k → U_k+1
  double height = 0.0;              ///< band height of the strip
  double u_max = 0.0, d_max = 0.0;  ///< largest x of U0 and D0 (the smallest of both is 0)
};

StripGeometry strip_geometry(const Tri& cut, int edge, double kerf) {
  const Eigen::Vector2d a = cut[edge], b = cut[(edge + 1) % 3];
  const double angle = -std::atan2(b.y() - a.y(), b.x() - a.x());
  const Rigid level{angle, -(rotation(angle) * a)};  // edge on the x axis, from the origin
  const Tri U = moved(cut, level);
  double height = 0.0;
  for (const auto& p : U) height = std::max(height, p.y());
  const Rigid turn{std::numbers::pi, Eigen::Vector2d(0.0, height)};  // D band = U band
  const Tri D0 = moved(U, turn);
  const Eigen::Vector2d x_axis = Eigen::Vector2d::UnitX();
  const double offset = last_contact(U, D0, Eigen::Vector2d::Zero(), x_axis, kerf);
  const Tri D = moved(D0, Rigid{0.0, Eigen::Vector2d(offset, 0.0)});
  const double pitch = std::max(last_contact(U, U, Eigen::Vector2d::Zero(), x_axis, kerf),
                                last_contact(D, U, Eigen::Vector2d::Zero(), x_axis, kerf));
  double u_min = U[0].x(), u_max = U[0].x(), d_min = D[0].x(), d_max = D[0].x();
  for (int k = 0; k < 3; ++k) {
    u_min = std::min(u_min, U[k].x()), u_max = std::max(u_max, U[k].x());
    d_min = std::min(d_min, D[k].x()), d_max = std::max(d_max, D[k].x());
  }
  const double shift = -std::min(u_min, d_min);
  StripGeometry g;
  g.edge = edge;
  g.place_u = compose(Rigid{0.0, Eigen::Vector2d(shift, 0.0)}, level);
  g.place_d = compose(Rigid{0.0, Eigen::Vector2d(shift + offset, 0.0)}, compose(turn, level));
  g.pitch = pitch;
  g.height = height;
  g.u_max = u_max + shift;
  g.d_max = d_max + shift;
  return g;
}

constexpr double fit_slack_mm = 1e-7;  // rounding of the placed corners, far below any tolerance

struct StripCount {
  int parts = 0;
  double used = 0.0;  ///< largest x of the parts laid
};

StripCount strip_count(const StripGeometry& g, double length) {
  const auto last_index = [&](double extent) {
    return extent > length + fit_slack_mm
               ? -1
               : static_cast<int>(std::floor((length + fit_slack_mm - extent) / g.pitch));
  };
  const int k_u = last_index(g.u_max), k_d = last_index(g.d_max);
  StripCount c;
  c.parts = std::min(2 * (k_u + 1), 2 * (k_d + 1) + 1);
  if (c.parts <= 0) return {0, 0.0};
  const int m_u = (c.parts + 1) / 2, m_d = c.parts / 2;  // U parts and D parts laid
  c.used = (m_u - 1) * g.pitch + g.u_max;
  if (m_d > 0) c.used = std::max(c.used, (m_d - 1) * g.pitch + g.d_max);
  return c;
}

/// A rectangle region filled by rows of strips and, recursively, its two left-over bands.
struct Fill {
  int count = 0;
  int geometry = -1;     ///< index into the strip geometries; −1: empty
  bool along_y = false;  ///< strips run along the region's y
  int rows = 0;
  int per_strip = 0;
  bool end_full_band = false;  ///< guillotine variant: the end band spans the full band height
  double used = 0.0;           ///< strip length taken by the parts
};

class SheetFiller {
 public:
  SheetFiller(std::vector<StripGeometry> strips, double kerf)
      : strips_(std::move(strips)), kerf_(kerf) {
    min_height_ = std::numeric_limits<double>::infinity();
    for (const auto& g : strips_) min_height_ = std::min(min_height_, g.height);
  }

  Fill best(double width, double height, int depth) const {
    Fill best_fill;
    if (std::min(width, height) + fit_slack_mm < min_height_) return best_fill;
    for (int g = 0; g < static_cast<int>(strips_.size()); ++g)
      for (const bool along_y : {false, true}) {
        const double length = along_y ? height : width, band = along_y ? width : height;
        const StripGeometry& s = strips_[g];
        const int max_rows =
            s.height > band + fit_slack_mm
                ? 0
                : static_cast<int>(std::floor((band + kerf_ + fit_slack_mm) / (s.height + kerf_)));
        const StripCount strip = strip_count(s, length);
        if (max_rows == 0 || strip.parts == 0) continue;
        for (int rows = max_rows; rows >= std::max(1, max_rows - 1); --rows) {
          for (const bool end_full_band : {false, true}) {
            Fill f{rows * strip.parts, g, along_y, rows, strip.parts, end_full_band, strip.used};
            if (depth > 0) {
              const auto [top, end] = leftovers(f, width, height);
              f.count +=
                  best(top[0], top[1], depth - 1).count + best(end[0], end[1], depth - 1).count;
            }
            if (f.count > best_fill.count) best_fill = f;
            if (depth == 0) break;  // variants differ only in their left-overs
          }
          if (depth == 0) break;
        }
      }
    return best_fill;
  }

  /// Places the parts of the best fill of a width × height region whose frame is `frame`.
  void emit(double width, double height, int depth, const Rigid& frame, std::vector<Rigid>& out,
            std::vector<std::string>& description) const {
    const Fill f = best(width, height, depth);
    if (f.geometry < 0) return;
    const StripGeometry& s = strips_[f.geometry];
    const double band = f.along_y ? width : height;
    // Strip frame (u along the strips, v across) → region frame: identity, or a quarter turn.
    const Rigid strip_frame =
        f.along_y ? Rigid{std::numbers::pi / 2, Eigen::Vector2d(band, 0.0)} : Rigid{};
    const Rigid to_outer = compose(frame, strip_frame);
    for (int row = 0; row < f.rows; ++row)
      for (int k = 0; k < f.per_strip; ++k) {
        const Rigid& base = k % 2 == 0 ? s.place_u : s.place_d;
        const Rigid step{0.0, Eigen::Vector2d((k / 2) * s.pitch, row * (s.height + kerf_))};
        out.push_back(compose(to_outer, compose(step, base)));
      }
    // Described in sheet terms: region frames are quarter turns of the sheet's.
    const bool quarter = std::abs(std::sin(frame.angle_rad)) > 0.5;
    Eigen::Vector2d corner = frame(Eigen::Vector2d::Zero());
    for (const auto& c :
         {Eigen::Vector2d(width, 0), Eigen::Vector2d(0, height), Eigen::Vector2d(width, height)})
      corner = corner.cwiseMin(frame(c));
    description.push_back(std::to_string(f.rows) + " x " + std::to_string(f.per_strip) + " on l" +
                          std::to_string(s.edge) + " along " + (f.along_y != quarter ? "y" : "x") +
                          " in " + mm_text(quarter ? height : width) + " x " +
                          mm_text(quarter ? width : height) + " mm at " + mm_text(corner.x()) +
                          "," + mm_text(corner.y()));
    if (depth == 0) return;
    const auto [top, end] = leftovers(f, width, height);
    const auto [top_origin, end_origin] = leftover_origins(f);
    emit(top[0], top[1], depth - 1, compose(to_outer, Rigid{0.0, top_origin}), out, description);
    emit(end[0], end[1], depth - 1, compose(to_outer, Rigid{0.0, end_origin}), out, description);
  }

 private:
  using Size = std::array<double, 2>;  // along the strips, across them

  /// The band above the rows and the band past the strips' ends, in strip-frame sizes (u, v).
  std::pair<Size, Size> leftovers(const Fill& f, double width, double height) const {
    const StripGeometry& s = strips_[f.geometry];
    const double length = f.along_y ? height : width, band = f.along_y ? width : height;
    const double rows_band = f.rows * (s.height + kerf_);  // next free v, kerf included
    const double used = f.used + kerf_;
    const double top_v = std::max(0.0, band - rows_band);
    const double end_u = std::max(0.0, length - used);
    if (f.end_full_band) return {Size{std::max(0.0, used - kerf_), top_v}, Size{end_u, band}};
    return {Size{length, top_v}, Size{end_u, std::max(0.0, rows_band - kerf_)}};
  }

  std::pair<Eigen::Vector2d, Eigen::Vector2d> leftover_origins(const Fill& f) const {
    return {Eigen::Vector2d(0.0, f.rows * (strips_[f.geometry].height + kerf_)),
            Eigen::Vector2d(f.used + kerf_, 0.0)};
  }

  std::vector<StripGeometry> strips_;
  double kerf_;
  double min_height_ = 0.0;
};

double triangle_area(const Tri& t) { return 0.5 * cross(t[1] - t[0], t[2] - t[0]); }

void check_job(const JobInfo& job, const CuttingPlanOptions& options) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(job.sheet_width_mm) || !finite(job.sheet_height_mm) || job.sheet_width_mm <= 0 ||
      job.sheet_height_mm <= 0)
    throw InvalidInput("sheet size " + mm_text(job.sheet_width_mm) + " x " +
                       mm_text(job.sheet_height_mm) + " mm must be positive");
  if (!finite(job.kerf_mm) || job.kerf_mm < 0)
    throw InvalidInput("kerf " + mm_text(job.kerf_mm) + " mm must not be negative");
  if (!finite(options.edge_margin_mm) || options.edge_margin_mm < 0 ||
      2 * options.edge_margin_mm >= std::min(job.sheet_width_mm, job.sheet_height_mm))
    throw InvalidInput("sheet edge margin " + mm_text(options.edge_margin_mm) +
                       " mm must be non-negative and leave room on the sheet");
  if (options.guillotine_depth < 0) throw InvalidInput("guillotine depth must not be negative");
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
  const double w = job.sheet_width_mm - 2 * edge_margin_mm, h = job.sheet_height_mm - 2 * edge_margin_mm;
  for (int e = 0; e < 3; ++e) {
    // The cut outline in the frame of edge e: its extent along the edge and across it.
    const Eigen::Vector2d a = cut.cut_mm[e], b = cut.cut_mm[(e + 1) % 3];
    const Eigen::Vector2d u = (b - a).normalized(), v(-u.y(), u.x());
    double low = 0, high = 0, across = 0;
    for (const Eigen::Vector2d& q : cut.cut_mm) {
      low = std::min(low, (q - a).dot(u));
      high = std::max(high, (q - a).dot(u));
      across = std::max(across, std::abs((q - a).dot(v)));
    }
    const double along_extent = high - low;
    if ((along_extent <= w + fit_slack_mm && across <= h + fit_slack_mm) ||
        (along_extent <= h + fit_slack_mm && across <= w + fit_slack_mm))
      return true;
  }
  return false;
}

CuttingPlan cutting_plan(const Package& package, const CuttingPlanOptions& options) {
  const JobInfo& job = package.job;
  check_job(job, options);
  const double margin = options.edge_margin_mm;
  const double usable_w = job.sheet_width_mm - 2 * margin,
               usable_h = job.sheet_height_mm - 2 * margin;
  const double sheet_area = job.sheet_width_mm * job.sheet_height_mm;
  CuttingPlan plan;
  for (int type_index = 0; type_index < static_cast<int>(package.types.size()); ++type_index) {
    const PanelType& type = package.types[type_index];
    TypeCuttingPlan tp;
    tp.type = type_index;
    tp.type_id = type.id;
    tp.cut = cut_triangle(type, job);
    tp.sheet_width_mm = job.sheet_width_mm;
    tp.sheet_height_mm = job.sheet_height_mm;
    tp.kerf_mm = job.kerf_mm;
    tp.edge_margin_mm = margin;

    std::vector<StripGeometry> strips;
    for (int e = 0; e < 3; ++e) strips.push_back(strip_geometry(tp.cut.cut_mm, e, job.kerf_mm));
    const SheetFiller filler(strips, job.kerf_mm);
    std::vector<Rigid> slots;
    std::vector<std::string> description;
    filler.emit(usable_w, usable_h, options.guillotine_depth,
                Rigid{0.0, Eigen::Vector2d(margin, margin)}, slots, description);
    if (slots.empty()) {
      const auto& q = tp.cut.cut_mm;
      throw InvalidInput("type " + type.id + ": cut triangle with edges " +
                         mm_text((q[1] - q[0]).norm()) + " x " + mm_text((q[2] - q[1]).norm()) +
                         " x " + mm_text((q[0] - q[2]).norm()) + " mm does not fit the " +
                         mm_text(job.sheet_width_mm) + " x " + mm_text(job.sheet_height_mm) +
                         " mm sheet" +
                         (margin > 0 ? " less its " + mm_text(margin) + " mm edge margin" : ""));
    }
    tp.parts_per_sheet = static_cast<int>(slots.size());
    for (size_t i = 0; i < description.size(); ++i) tp.layout += (i ? " + " : "") + description[i];
    tp.full_sheet_yield_pct = 100.0 * tp.parts_per_sheet * tp.cut.cut_area_mm2 / sheet_area;

    // Front panels first, then back panels, each in sequence order: a sheet holds one hand
    // wherever the counts allow, and back panels are listed apart as on the drawings.
    std::vector<int> order;
    for (const int i : type.panels)
      if (!package.panels.at(i).is_back) order.push_back(i);
    for (const int i : type.panels)
      if (package.panels.at(i).is_back) order.push_back(i);

    for (size_t start = 0; start < order.size(); start += slots.size()) {
      SheetLayout sheet;
      sheet.number = static_cast<int>(tp.sheets.size()) + 1;
      for (size_t j = 0; j < slots.size() && start + j < order.size(); ++j) {
        const Panel& panel = package.panels[order[start + j]];
        PlacedPart part;
        part.panel = order[start + j];
        part.panel_id = panel.id;
        part.is_back = panel.is_back;
        part.corners_mm = moved(tp.cut.cut_mm, slots[j]);
        double deg = std::fmod(slots[j].angle_rad * 180.0 / std::numbers::pi, 360.0);
        if (deg < 0) deg += 360.0;
        if (deg >= 360.0 - 1e-9) deg = 0.0;
        part.rotation_deg = deg;
        part.translation_mm = slots[j].t;
        sheet.parts.push_back(part);
      }
      sheet.used_area_mm2 = static_cast<double>(sheet.parts.size()) * tp.cut.cut_area_mm2;
      sheet.yield_pct = 100.0 * sheet.used_area_mm2 / sheet_area;
      tp.sheets.push_back(std::move(sheet));
    }
    tp.sheet_count = static_cast<int>(tp.sheets.size());
    if (tp.sheet_count > 0)
      tp.yield_pct = 100.0 * static_cast<double>(order.size()) * tp.cut.cut_area_mm2 /
                     (tp.sheet_count * sheet_area);
    plan.types.push_back(std::move(tp));
  }
  return plan;
}

}  // namespace tessella
