#include "fabricate/internal/sheet_cuts.h"

#include <algorithm>
#include <limits>

namespace tessella::internal {

namespace {

constexpr double on_line_mm = 1e-6;  // an edge this close to a cut lies on it (rounding only)

class CutSequence {
 public:
  CutSequence(double length, double band) : length_(length), band_(band) {}

  /// Adds the cut along the line through a and b, from the nearest sheet edge or earlier cut
  /// (of `bounds`) before a to the nearest after b. Nothing when [a, b] already lies on a cut.
  void cut(const Vec2& a, const Vec2& b, const std::vector<int>& bounds) {
    for (const int i : bounds)
      if (distance_to_segment(a, cuts_[i].a, cuts_[i].b) < on_line_mm &&
          distance_to_segment(b, cuts_[i].a, cuts_[i].b) < on_line_mm)
        return;
    const double length = (b - a).norm();
    const Vec2 u = (b - a) / length;
    double forward = box_exit(b, u), backward = box_exit(a, -u);
    for (const int i : bounds) {
      const Segment& s = cuts_[i];
      const Vec2 e = s.b - s.a;
      const double det = cross(u, -e);
      if (std::abs(det) < 1e-12 * e.norm()) continue;  // parallel: never the end
      // a + t·u = s.a + λ·e
      const double t = cross(s.a - a, -e) / det, lambda = cross(u, s.a - a) / det;
      if (lambda < -1e-9 || lambda > 1.0 + 1e-9) continue;
      if (t >= length - on_line_mm) forward = std::min(forward, t - length);
      if (t <= on_line_mm) backward = std::min(backward, -t);
    }
    cuts_.push_back({a - backward * u, b + forward * u});
  }
  int size() const { return static_cast<int>(cuts_.size()); }
  std::vector<Segment> take() { return std::move(cuts_); }

 private:
  // Distance from p (inside the sheet) along u to the sheet's edge.
  double box_exit(const Vec2& p, const Vec2& u) const {
    double t = std::numeric_limits<double>::infinity();
    if (u.x() > 1e-15) t = std::min(t, (length_ - p.x()) / u.x());
    if (u.x() < -1e-15) t = std::min(t, -p.x() / u.x());
    if (u.y() > 1e-15) t = std::min(t, (band_ - p.y()) / u.y());
    if (u.y() < -1e-15) t = std::min(t, -p.y() / u.y());
    return std::max(0.0, t);
  }
  double length_, band_;
  std::vector<Segment> cuts_;
};

}  // namespace

std::vector<Segment> sheet_cuts(const PackedSheet& sheet, const StripPacker& packer, double margin_mm) {
  const double L = sheet.length, B = sheet.band, m = margin_mm;
  CutSequence cuts(L, B);
  std::vector<int> sheet_level;  // trims and strip lines: they bound every later cut
  const auto add = [&](const Vec2& a, const Vec2& b, std::vector<int>& bounds) {
    const int before = cuts.size();
    cuts.cut(a, b, bounds);
    if (cuts.size() > before) bounds.push_back(before);
  };
  if (m > 0) {
    add(Vec2(L / 2, m), Vec2(L / 2 + 1, m), sheet_level);
    add(Vec2(L / 2, B - m), Vec2(L / 2 + 1, B - m), sheet_level);
    add(Vec2(m, B / 2), Vec2(m, B / 2 + 1), sheet_level);
    add(Vec2(L - m, B / 2), Vec2(L - m, B / 2 + 1), sheet_level);
  }
  const double u_mid = L / 2;
  for (const PackedStrip& strip : sheet.strips)
    for (const double v : {strip.v0, strip.v0 + strip.height})
      if (v > 0 && v < B) add(Vec2(u_mid, v), Vec2(u_mid + 1, v), sheet_level);
  for (const PackedStrip& strip : sheet.strips) {
    std::vector<int> bounds = sheet_level;
    for (const StripSlot& slot : strip.slots) {
      Rigid motion = packer.slot_motion(slot, strip.height);
      motion.t.y() += strip.v0;
      const Tri c = moved(packer.cut_triangle(slot.type), motion);
      const int e = slot.edge;
      // Right edge first: it frees the part from the rest of the strip.
      const std::array<int, 2> right = slot.is_down ? std::array{(e + 2) % 3, e} : std::array{(e + 1) % 3, (e + 2) % 3};
      const std::array<int, 2> left = slot.is_down ? std::array{(e + 1) % 3, (e + 2) % 3} : std::array{(e + 2) % 3, e};
      add(c[right[0]], c[right[1]], bounds);
      add(c[left[0]], c[left[1]], bounds);
      add(c[e], c[(e + 1) % 3], bounds);  // the base: on its strip line, so normally nothing
    }
  }
  return cuts.take();
}

}  // namespace tessella::internal
