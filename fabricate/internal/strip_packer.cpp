#include "fabricate/internal/strip_packer.h"

#include <algorithm>
#include <limits>
#include <numbers>

#include <tbb/parallel_invoke.h>

namespace tessella::internal {

namespace {

constexpr double slack_mm = 1e-7;  // rounding of placed corners, far below any tolerance
// The strip heights tried for each new strip: every edge height of the types with most parts left
// (a strip of one type alternating up and down wastes only the kerf), and the tallest part left
// (so that tall parts find room before the sheet's band runs out). Three types gave the same
// sheets as six on the demo and Neumünster, in two thirds of the time.
constexpr int strip_height_types = 3;
// The next part of a strip is chosen among the types whose height on some edge is nearest below
// the strip height, this many (type, edge) pairs that fit, each tried up and down (16 gave the
// same sheets as 8 on the demo and Neumünster).
// At a strip's end, where the nearest no longer fit, smaller parts further down are tried, up to
// this many pairs.
constexpr int part_candidates = 8;
constexpr int part_scan_limit = 64;

/// The right edge of an orientation (the cut that separates the part from the rest of the strip):
/// corner indices into the shape. Up: c_e+1 → c_e+2; down (turned by 180°): c_e+2 → c_e.
std::array<int, 2> right_edge(int edge, bool is_down) {
  return is_down ? std::array{(edge + 2) % 3, edge} : std::array{(edge + 1) % 3, (edge + 2) % 3};
}

/// x of the line through p and q at height y (p.y ≠ q.y).
double line_x(const Vec2& p, const Vec2& q, double y) { return p.x() + (q.x() - p.x()) * (y - p.y()) / (q.y() - p.y()); }

/// A line across the strip by its x at y = 0 and y = height.
using StripLine = std::array<double, 2>;

/// ∫₀ᴴ max_i (a_i + (b_i − a_i) y / H) dy over `lines` and one more line `extra`: the strip area
/// left of the cuts. The binding cuts of a strip are few (they cross pairwise), so this is exact
/// over the breakpoints where two lines cross.
double envelope_area(const std::vector<StripLine>& lines, const StripLine* extra, double H) {
  constexpr size_t most = 10;  // ≤ 10 lines: 45 crossings + both ends fit the breakpoint array
  StripLine L[most];
  size_t n = 0;
  for (const StripLine& l : lines)
    if (n < most) L[n++] = l;
  if (extra && n < most) L[n++] = *extra;
  double ys[2 + most * (most - 1) / 2];
  size_t count = 0;
  ys[count++] = 0.0, ys[count++] = 1.0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const double di = L[i][1] - L[i][0], dj = L[j][1] - L[j][0];
      if (std::abs(di - dj) < 1e-12) continue;
      const double s = (L[j][0] - L[i][0]) / (di - dj);
      if (s > 0.0 && s < 1.0) ys[count++] = s;
    }
  for (size_t k = 1; k < count; ++k)  // insertion sort: a handful of breakpoints
    for (size_t m = k; m > 0 && ys[m] < ys[m - 1]; --m) std::swap(ys[m], ys[m - 1]);
  double area = 0.0, previous = 0.0;
  for (size_t k = 0; k < count; ++k) {
    double x = L[0][0] + (L[0][1] - L[0][0]) * ys[k];
    for (size_t i = 1; i < n; ++i) x = std::max(x, L[i][0] + (L[i][1] - L[i][0]) * ys[k]);
    if (k > 0) area += (ys[k] - ys[k - 1]) * (previous + x) / 2;
    previous = x;
  }
  return area * H;
}

}  // namespace

struct StripPacker::StripState {
  double height = 0.0;
  int height_key = 0;
  double u0 = 0.0, u1 = 0.0;
  std::vector<int> orientation;           ///< per placed part: (type·3 + edge)·2 + is_down
  std::vector<double> x, prefix_right;    ///< reference x; largest x of the parts so far
  std::vector<StripLine> seps;            ///< the binding right-edge cuts: x at y = 0 and y = height
  double envelope = 0.0;                  ///< strip area left of the cuts so far
  bool along_y = false;                   ///< which contact memo
};

StripPacker::StripPacker(std::vector<Tri> cut, double kerf_mm) : cut_(std::move(cut)), kerf_(kerf_mm) {
  const size_t n = cut_.size();
  area_.resize(n), level_.resize(n), up_.resize(n), height_.resize(n), extent_.resize(n);
  for (size_t t = 0; t < n; ++t) {
    area_[t] = triangle_area(cut_[t]);
    for (int e = 0; e < 3; ++e) {
      const Vec2 a = cut_[t][e], b = cut_[t][(e + 1) % 3];
      const double angle = -std::atan2(b.y() - a.y(), b.x() - a.x());
      level_[t][e] = Rigid{angle, -(rotation(angle) * a)};
      const Tri up = moved(cut_[t], level_[t][e]);
      up_[t][e] = up;
      double top = 0, lo = 0, hi = 0;
      for (const Vec2& p : up) top = std::max(top, p.y()), lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
      height_[t][e] = top;
      extent_[t][e] = hi - lo;
    }
  }
}

Tri StripPacker::shape(int type, int edge, bool is_down, double height) const {
  Tri s = up_[type][edge];
  if (is_down)
    for (Vec2& p : s) p = Vec2(-p.x(), height - p.y());
  return s;
}

Rigid StripPacker::slot_motion(const StripSlot& slot, double height) const {
  Rigid motion = level_[slot.type][slot.edge];
  if (slot.is_down) motion = compose(Rigid{std::numbers::pi, Vec2(0.0, height)}, motion);
  return compose(Rigid{0.0, Vec2(slot.x, 0.0)}, motion);
}

bool StripPacker::fits(int type, double width_mm, double height_mm, double margin_mm) const {
  const double w = width_mm - 2 * margin_mm, h = height_mm - 2 * margin_mm;
  for (int e = 0; e < 3; ++e) {
    const double along = extent_[type][e], across = height_[type][e];
    if ((along <= w + slack_mm && across <= h + slack_mm) || (along <= h + slack_mm && across <= w + slack_mm))
      return true;
  }
  return false;
}

// The contact of B after A: B's reference x ≥ A's + this keeps B kerf clear of A. Depends only on
// both orientations and, when one is up and the other down, the strip height.
double StripPacker::contact(int a, int b, int height_key, bool along_y) {
  auto& contacts = contacts_[along_y ? 1 : 0];
  const bool mixed = (a % 2) != (b % 2);
  const std::uint64_t n = 6 * cut_.size();
  const std::uint64_t key = (static_cast<std::uint64_t>(a) * n + b) * (3 * cut_.size()) + (mixed ? height_key : 0);
  if (const auto it = contacts.find(key); it != contacts.end()) return it->second;
  const double H = height_[height_key / 3][height_key % 3];
  const Tri A = shape(a / 6, (a / 2) % 3, a % 2, H), B = shape(b / 6, (b / 2) % 3, b % 2, H);
  const double s = last_contact(A, B, Vec2::Zero(), Vec2::UnitX(), kerf_);
  contacts.emplace(key, s);
  return s;
}

bool StripPacker::place(StripState& strip, int type, int edge, bool is_down, double& x) {
  const Tri s = shape(type, edge, is_down, strip.height);
  double lo = s[0].x(), hi = s[0].x();
  for (const Vec2& p : s) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  x = strip.u0 - lo;
  // Right of every cut made so far: the strip piece left to fill is the intersection of their right sides.
  for (const auto& sep : strip.seps)
    for (const Vec2& p : s) x = std::max(x, sep[0] + (sep[1] - sep[0]) * p.y() / strip.height - p.x());
  const int o = (type * 3 + edge) * 2 + (is_down ? 1 : 0);
  for (int j = static_cast<int>(strip.x.size()) - 1; j >= 0; --j) {
    if (strip.prefix_right[j] + kerf_ <= x + lo - slack_mm) break;  // parts 0…j are all farther left
    const double c = contact(strip.orientation[j], o, strip.height_key, strip.along_y);
    if (std::isfinite(c)) x = std::max(x, strip.x[j] + c);
  }
  return x + hi <= strip.u1 + slack_mm;
}

PackedStrip StripPacker::fill_strip(std::vector<int>& left, const std::vector<Candidate>& by_height, int height_key,
                                    double u0, double u1, bool along_y, double& area) {
  StripState strip;
  strip.along_y = along_y;
  strip.height = height_[height_key / 3][height_key % 3];
  strip.height_key = height_key;
  strip.u0 = u0, strip.u1 = u1;
  strip.seps = {{u0, u0}};
  strip.envelope = envelope_area(strip.seps, nullptr, strip.height);
  PackedStrip packed;
  packed.height = strip.height;
  area = 0.0;
  // The candidates lie below the strip height in by_height (ascending); scan down from there.
  const auto top = std::upper_bound(by_height.begin(), by_height.end(), strip.height + slack_mm,
                                    [&](double h, const Candidate& c) { return h < height_[c.type][c.edge]; });
  for (;;) {
    double best_score = std::numeric_limits<double>::infinity(), best_x = 0;
    StripSlot best{-1, 0, false, 0.0};
    StripLine best_sep{};
    int feasible = 0, tried = 0;
    for (auto it = top; it != by_height.begin() && feasible < part_candidates && tried < part_scan_limit;) {
      --it;
      if (left[it->type] == 0) continue;
      ++tried;
      bool fits_here = false;
      for (const bool is_down : {false, true}) {
        double x = 0;
        if (!place(strip, it->type, it->edge, is_down, x)) continue;
        fits_here = true;
        const Tri s = shape(it->type, it->edge, is_down, strip.height);
        const auto [p, q] = right_edge(it->edge, is_down);
        const StripLine sep{x + line_x(s[p], s[q], 0.0), x + line_x(s[p], s[q], strip.height)};
        // The strip area this part uses up beyond its own: less is better.
        const double score = envelope_area(strip.seps, &sep, strip.height) - strip.envelope - area_[it->type];
        if (score < best_score) best_score = score, best = {it->type, it->edge, is_down, x}, best_x = x, best_sep = sep;
      }
      feasible += fits_here ? 1 : 0;
    }
    if (best.type < 0) break;
    packed.slots.push_back(best);
    --left[best.type];
    area += area_[best.type];
    const Tri s = shape(best.type, best.edge, best.is_down, strip.height);
    double hi = s[0].x();
    for (const Vec2& p : s) hi = std::max(hi, p.x());
    strip.orientation.push_back((best.type * 3 + best.edge) * 2 + (best.is_down ? 1 : 0));
    strip.x.push_back(best_x);
    strip.prefix_right.push_back(std::max(strip.prefix_right.empty() ? -1e300 : strip.prefix_right.back(), best_x + hi));
    // A cut whose ends are both left of the new one's no longer bounds the piece left to fill.
    std::erase_if(strip.seps, [&](const auto& l) { return l[0] <= best_sep[0] && l[1] <= best_sep[1]; });
    strip.seps.push_back(best_sep);
    strip.envelope = envelope_area(strip.seps, nullptr, strip.height);
  }
  return packed;
}

PackedSheet StripPacker::fill_direction(const std::vector<int>& remaining, double length, double band, double margin,
                                        bool along_y) {
  PackedSheet sheet;
  sheet.along_y = along_y, sheet.length = length, sheet.band = band;
  const double u0 = margin, u1 = length - margin, v_top = band - margin;
  std::vector<Candidate> by_height;
  const int types = static_cast<int>(cut_.size());
  for (int t = 0; t < types; ++t)
    if (remaining[t] > 0)
      for (int e = 0; e < 3; ++e)
        if (extent_[t][e] <= u1 - u0 + slack_mm && height_[t][e] <= v_top - margin + slack_mm) by_height.push_back({t, e});
  std::stable_sort(by_height.begin(), by_height.end(), [&](const Candidate& a, const Candidate& b) {
    return height_[a.type][a.edge] < height_[b.type][b.edge];
  });
  std::vector<int> left = remaining;
  double v = margin;
  for (;;) {
    const double room = v_top - v;
    // The strip heights to try.
    std::vector<int> keys;
    std::vector<int> order;
    for (int t = 0; t < types; ++t)
      if (left[t] > 0) order.push_back(t);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return left[a] > left[b]; });
    int taken = 0;
    for (const int t : order) {
      bool any = false;
      for (int e = 0; e < 3; ++e)
        if (height_[t][e] <= room + slack_mm && extent_[t][e] <= u1 - u0 + slack_mm) keys.push_back(t * 3 + e), any = true;
      if (any && ++taken == strip_height_types) break;
    }
    for (auto it = by_height.rbegin(); it != by_height.rend(); ++it)
      if (left[it->type] > 0 && height_[it->type][it->edge] <= room + slack_mm) {
        keys.push_back(it->type * 3 + it->edge);
        break;
      }
    double best_ratio = 0.0, best_area = 0.0;
    PackedStrip best;
    std::vector<int> best_left;
    for (size_t k = 0; k < keys.size(); ++k) {
      if (std::find(keys.begin(), keys.begin() + k, keys[k]) != keys.begin() + k) continue;
      std::vector<int> trial = left;
      double area = 0.0;
      PackedStrip strip = fill_strip(trial, by_height, keys[k], u0, u1, along_y, area);
      const double ratio = area / (strip.height + kerf_);
      if (!strip.slots.empty() && ratio > best_ratio)
        best_ratio = ratio, best_area = area, best = std::move(strip), best_left = std::move(trial);
    }
    if (best.slots.empty()) break;
    best.v0 = v;
    v += best.height + kerf_;
    sheet.area_mm2 += best_area;
    sheet.parts += static_cast<int>(best.slots.size());
    sheet.strips.push_back(std::move(best));
    left = std::move(best_left);
  }
  return sheet;
}

PackedSheet StripPacker::fill_sheet(std::vector<int>& remaining, double width_mm, double height_mm, double margin_mm) {
  // Both directions side by side; each keeps its own contact memo, so neither waits on the other
  // and the result does not depend on the order.
  PackedSheet across, along;
  tbb::parallel_invoke([&] { across = fill_direction(remaining, width_mm, height_mm, margin_mm, false); },
                       [&] { along = fill_direction(remaining, height_mm, width_mm, margin_mm, true); });
  PackedSheet& best = along.area_mm2 > across.area_mm2 + slack_mm ? along : across;
  for (const PackedStrip& strip : best.strips)
    for (const StripSlot& slot : strip.slots) --remaining[slot.type];
  return std::move(best);
}

}  // namespace tessella::internal
