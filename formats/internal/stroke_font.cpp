#include "formats/internal/stroke_font.h"

#include <cctype>
#include <map>

#include "core/errors.h"

namespace tessella::internal {

namespace {

// Glyphs on a 4-wide, 6-high grid (y up, baseline 0). Each string is one stroke of x,y digit
// pairs; loops repeat their first point. Strokes of one glyph never retrace each other, so no
// etched segment is cut twice.
const std::map<char, std::vector<const char*>>& glyphs() {
  static const std::map<char, std::vector<const char*>> table{
      {'A', {"002640", "1333"}},
      {'B', {"00063645443303", "3342413000"}},
      {'C', {"4536160501103041"}},
      {'D', {"00062644422000"}},
      {'E', {"46060040", "0333"}},
      {'F', {"460600", "0333"}},
      {'G', {"45361605011030414323"}},
      {'H', {"0006", "4046", "0343"}},
      {'I', {"1636", "2620", "1030"}},
      {'J', {"4641301001"}},
      {'K', {"0006", "4602", "1340"}},
      {'L', {"060040"}},
      {'M', {"0006234640"}},
      {'N', {"00064046"}},
      {'O', {"103041453616050110"}},
      {'P', {"00063645443303"}},
      {'Q', {"103041453616050110", "2240"}},
      {'R', {"00063645443303", "2340"}},
      {'S', {"453616050413334241301001"}},
      {'T', {"0646", "2620"}},
      {'U', {"060110304146"}},
      {'V', {"062046"}},
      {'W', {"0610233046"}},
      {'X', {"0046", "0640"}},
      {'Y', {"062346", "2320"}},
      {'Z', {"06460040"}},
      {'0', {"103041453616050110", "4501"}},
      {'1', {"152620", "1030"}},
      {'2', {"05163645440040"}},
      {'3', {"0516364544334241301001", "1333"}},
      {'4', {"30360242"}},
      {'5', {"4606033342413000"}},
      {'6', {"36160501103041423303"}},
      {'7', {"064610"}},
      {'8', {"130405163645443313", "1302011030414233"}},
      {'9', {"43130405163645413010"}},
      {'-', {"1333"}},
      {' ', {}},
  };
  return table;
}

constexpr double grid_height = 6.0;
constexpr double advance = 6.0;
constexpr double glyph_width = 4.0;

}  // namespace

double stroke_text_width_mm(const std::string& text, double cap_height_mm) {
  if (text.empty()) return 0.0;
  return ((text.size() - 1) * advance + glyph_width) * cap_height_mm / grid_height;
}

std::vector<std::vector<Eigen::Vector2d>> stroke_text(const std::string& text,
                                                      const Eigen::Vector2d& origin,
                                                      double cap_height_mm, bool centred) {
  const double unit = cap_height_mm / grid_height;
  Eigen::Vector2d start = origin;
  if (centred)
    start -= Eigen::Vector2d(stroke_text_width_mm(text, cap_height_mm) / 2, cap_height_mm / 2);
  std::vector<std::vector<Eigen::Vector2d>> strokes;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
    const auto glyph = glyphs().find(c);
    if (glyph == glyphs().end())
      throw InvalidInput(std::string("etched text '") + text + "': no stroke glyph for '" +
                         text[i] + "'");
    for (const char* stroke : glyph->second) {
      std::vector<Eigen::Vector2d> points;
      for (const char* p = stroke; p[0] && p[1]; p += 2)
        points.push_back(start + unit * Eigen::Vector2d(i * advance + (p[0] - '0'), p[1] - '0'));
      strokes.push_back(std::move(points));
    }
  }
  return strokes;
}

}  // namespace tessella::internal
