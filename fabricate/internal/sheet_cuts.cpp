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
  const Segment& at(int i) const { return cuts_[i]; }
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

// x of the line through segment s at height v (the segment is not horizontal).
double x_at(const Segment& s, double v) { return s.a.x() + (s.b.x() - s.a.x()) * (v - s.a.y()) / (s.b.y() - s.a.y()); }

std::vector<Segment> sheet_cuts(const PackedSheet& sheet, const StripPacker& packer, double margin_mm) {
  const double L = sheet.length, B = sheet.band, m = margin_mm;
  CutSequence cuts(L, B);
  // Adds a cut bounded by `bounds`; returns its index, or -1 when the edge lay on a cut already.
  const auto add = [&](const Vec2& a, const Vec2& b, const std::vector<int>& bounds) {
    const int before = cuts.size();
    cuts.cut(a, b, bounds);
    return cuts.size() > before ? before : -1;
  };
  std::vector<int> trims;
  if (m > 0) {
    for (const auto& [a, b] : {std::pair{Vec2(L / 2, m), Vec2(L / 2 + 1, m)}, {Vec2(L / 2, B - m), Vec2(L / 2 + 1, B - m)},
                               {Vec2(m, B / 2), Vec2(m, B / 2 + 1)}, {Vec2(L - m, B / 2), Vec2(L - m, B / 2 + 1)}})
      if (const int i = add(a, b, trims); i >= 0) trims.push_back(i);
  }
  // The strip lines run from trim to trim; a line on a trim, or on the previous strip's top line
  // (no kerf), is that cut.
  std::vector<std::array<int, 2>> lines;  // per strip: bottom, top (-1: the sheet edge)
  std::vector<int> all_lines;
  for (const PackedStrip& strip : sheet.strips) {
    std::array<int, 2> pair{-1, -1};
    for (int k = 0; k < 2; ++k) {
      const double v = strip.v0 + k * strip.height;
      if (v <= 0 || v >= B) continue;
      std::vector<int> bounds = trims;
      bounds.insert(bounds.end(), all_lines.begin(), all_lines.end());
      const int i = add(Vec2(L / 2, v), Vec2(L / 2 + 1, v), bounds);
      if (i >= 0) {
        pair[k] = i;
        all_lines.push_back(i);
        continue;
      }
      for (const int j : bounds)  // the line already cut: the trim or the previous top
        if (std::abs(cuts.at(j).a.y() - v) < 1e-6 && std::abs(cuts.at(j).b.y() - v) < 1e-6) pair[k] = j;
    }
    lines.push_back(pair);
  }
  for (size_t s = 0; s < sheet.strips.size(); ++s) {
    const PackedStrip& strip = sheet.strips[s];
    std::vector<int> local = trims;
    for (const int i : lines[s])
      if (i >= 0 && std::find(local.begin(), local.end(), i) == local.end()) local.push_back(i);
    // The right-edge cuts that still bound the rest of the strip: a cut whose ends both lie left
    // of a later one's can no longer be reached.
    std::vector<int> active;
    const double v_bottom = strip.v0, v_top = strip.v0 + strip.height;
    for (const StripSlot& slot : strip.slots) {
      Rigid motion = packer.slot_motion(slot, strip.height);
      motion.t.y() += strip.v0;
      const Tri c = moved(packer.cut_triangle(slot.type), motion);
      const int e = slot.edge;
      const std::array<int, 2> right = slot.is_down ? std::array{(e + 2) % 3, e} : std::array{(e + 1) % 3, (e + 2) % 3};
      const std::array<int, 2> left = slot.is_down ? std::array{(e + 1) % 3, (e + 2) % 3} : std::array{(e + 2) % 3, e};
      std::vector<int> bounds = local;
      bounds.insert(bounds.end(), active.begin(), active.end());
      // Right edge first: it frees the part from the rest of the strip.
      const int r = add(c[right[0]], c[right[1]], bounds);
      if (r >= 0) bounds.push_back(r);
      if (const int l = add(c[left[0]], c[left[1]], bounds); l >= 0) bounds.push_back(l);
      add(c[e], c[(e + 1) % 3], bounds);  // the base: on its strip line, so normally nothing
      if (r < 0) continue;
      const Segment& cut = cuts.at(r);
      const double rb = x_at(cut, v_bottom), rt = x_at(cut, v_top);
      std::erase_if(active, [&](int i) { return x_at(cuts.at(i), v_bottom) <= rb && x_at(cuts.at(i), v_top) <= rt; });
      active.push_back(r);
    }
  }
  return cuts.take();
}

}  // namespace tessella::internal
