#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace tessella::internal {

/// Linear RGB in [0, 1].
using Rgb = std::array<double, 3>;

/// The colour of panel type `type_index` (0-based) in the assembly model and the report: a fixed
/// palette of 12 well-separated hues (Paul Tol's "muted" and "bright" schemes), then golden-angle
/// hues so any number of types stays distinct and deterministic.
inline Rgb type_colour(int type_index) {
  static constexpr std::array<Rgb, 12> palette = {{{0.267, 0.467, 0.667},
                                                   {0.933, 0.400, 0.467},
                                                   {0.133, 0.533, 0.200},
                                                   {0.800, 0.733, 0.267},
                                                   {0.400, 0.800, 0.933},
                                                   {0.667, 0.200, 0.467},
                                                   {0.533, 0.133, 0.333},
                                                   {0.200, 0.133, 0.533},
                                                   {0.067, 0.467, 0.200},
                                                   {0.600, 0.600, 0.200},
                                                   {0.867, 0.800, 0.467},
                                                   {0.533, 0.800, 0.933}}};
  if (type_index >= 0 && type_index < static_cast<int>(palette.size())) return palette[type_index];
  const double hue = std::fmod(type_index * 137.50776405, 360.0) / 60.0;  // golden angle
  const double saturation = type_index % 2 == 0 ? 0.55 : 0.75;
  const double value = type_index % 3 == 0 ? 0.80 : 0.65;
  const double c = value * saturation;
  const double x = c * (1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0));
  const double m = value - c;
  Rgb rgb{};
  switch (static_cast<int>(hue) % 6) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
  }
  return {rgb[0] + m, rgb[1] + m, rgb[2] + m};
}

/// The deviation heat-map scale shared by the assembly model and the report: `ratio` = deviation
/// / ε, clamped to [0, 1]: blue (0) → green (½) → amber (¾) → red (1 and above). The amber knot
/// keeps the green-to-red half from passing through a muddy olive.
inline Rgb deviation_colour(double ratio) {
  static constexpr std::array<Rgb, 4> knots = {{{0.170, 0.330, 0.860},
                                                {0.150, 0.700, 0.250},
                                                {0.960, 0.690, 0.100},
                                                {0.860, 0.110, 0.110}}};
  static constexpr std::array<double, 4> at = {0.0, 0.5, 0.75, 1.0};
  const double t = std::isfinite(ratio) ? std::clamp(ratio, 0.0, 1.0) : 1.0;
  int k = 0;
  while (k < 2 && t > at[k + 1]) ++k;
  const double s = (t - at[k]) / (at[k + 1] - at[k]);
  const Rgb& a = knots[k];
  const Rgb& b = knots[k + 1];
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
}

/// The palette above is sRGB as seen on screen; glTF colour factors and COLOR_0 are linear.
inline Rgb srgb_to_linear(const Rgb& srgb) {
  Rgb linear{};
  for (int i = 0; i < 3; ++i) {
    const double c = std::clamp(srgb[i], 0.0, 1.0);
    linear[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  return linear;
}

/// "#rrggbb" for SVG and CSS.
inline std::string css_hex(const Rgb& rgb) {
  char text[8];
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(rgb[0]), byte(rgb[1]), byte(rgb[2]));
  return text;
}

}  // namespace tessella::internal
