#include "formats/internal/draw_svg.h"

#include <charconv>
#include <string_view>

#include "formats/internal/xml_text.h"

namespace tessella::internal {

namespace {

// 0.001 mm: finer than any cutter, and fixed so that the same drawing prints the same bytes.
std::string num(double value) { return fixed(value, 3); }

// The same text as num(), appended without a temporary string (a cutting sheet has ~10⁵ points).
void append_num(std::string& out, double value) {
  char text[400];
  const char* end = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, 3).ptr;
  const std::string_view digits(text, end - text);
  if (digits[0] == '-' && digits.find_first_not_of("-0.") == std::string_view::npos)
    out.append(digits.substr(1));  // "-0.000" is "0.000"
  else
    out.append(digits);
}

// The draw model's "%%d" (DXF's degree code) as the degree sign, then XML-escaped.
std::string escaped(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 3, "%%d") == 0) {
      out += "\xC2\xB0";  // the degree sign, UTF-8
      i += 2;
    } else {
      out += text[i];
    }
  }
  return xml_escape(out);
}

const std::string& colour_of(DrawLayer layer, const SvgColours& colours) {
  switch (layer) {
    case DrawLayer::cut:
      return colours.cut;
    case DrawLayer::outline:
      return colours.outline;
    case DrawLayer::etch:
      return colours.etch;
    case DrawLayer::label:
      return colours.label;
    case DrawLayer::dim:
      return colours.dim;
    case DrawLayer::score: {
      static const std::string magenta = "#c000c0";  // DXF colour 6, darkened to read on white
      return magenta;
    }
  }
  return colours.outline;
}

// SVG font-size is the em size; a sans-serif cap height is about 0.7 em.
constexpr double cap_height_per_em = 0.7;

}  // namespace

std::string svg_document(const Drawing& drawing, const std::array<double, 4>& page,
                         const SvgColours& colours, const std::string& title) {
  const double width = page[2] - page[0], height = page[3] - page[1];
  const auto X = [&](double x) { return num(x - page[0]); };
  const auto Y = [&](double y) { return num(page[3] - y); };  // y up in the drawing, down in SVG
  std::string out;
  // About 20 bytes a point and 40 a path's markup: one buffer, not a doubling series of copies.
  size_t expected = 4096 + 160 * drawing.texts().size();
  for (const DrawPath& path : drawing.paths()) expected += 40 + 20 * path.points.size();
  out.reserve(expected);
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
         "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
         "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width) + "mm\" height=\"" +
         num(height) + "mm\" viewBox=\"0 0 " + num(width) + " " + num(height) + "\">\n";
  out += "<title>" + escaped(title) + "</title>\n";
  const auto x_of = [&](double x) { append_num(out, x - page[0]); };
  const auto y_of = [&](double y) { append_num(out, page[3] - y); };  // y up in the drawing, down in SVG
  for (const DrawLayer layer : file_layers(drawing)) {
    const std::string& colour = colour_of(layer, colours);
    const double stroke = layer == DrawLayer::cut ? colours.cut_stroke_mm : colours.stroke_mm;
    out += std::string("<g id=\"") + draw_layer_name(layer) + "\" fill=\"none\" stroke=\"" + escaped(colour) +
           "\" stroke-width=\"" + num(stroke) + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    for (const DrawPath& path : drawing.paths()) {
      if (path.layer != layer) continue;
      if (path.points.size() == 2 && !path.closed) {
        out += "<line x1=\"";
        x_of(path.points[0].x());
        out += "\" y1=\"";
        y_of(path.points[0].y());
        out += "\" x2=\"";
        x_of(path.points[1].x());
        out += "\" y2=\"";
        y_of(path.points[1].y());
        out += "\"/>\n";
        continue;
      }
      out += path.closed ? "<polygon points=\"" : "<polyline points=\"";
      for (size_t i = 0; i < path.points.size(); ++i) {
        if (i) out += ' ';
        x_of(path.points[i].x());
        out += ',';
        y_of(path.points[i].y());
      }
      out += "\"/>\n";
    }
    for (const DrawText& text : drawing.texts()) {
      if (text.layer != layer) continue;
      const char* anchor = text.align == TextAlign::left     ? "start"
                           : text.align == TextAlign::centre ? "middle"
                                                             : "end";
      const std::string x = X(text.position.x()), y = Y(text.position.y());
      out += "<text x=\"" + x + "\" y=\"" + y + "\" font-family=\"sans-serif\" font-size=\"" +
             num(text.height_mm / cap_height_per_em) + "\" text-anchor=\"" + anchor + "\" fill=\"" +
             escaped(colour) + "\" stroke=\"none\"";
      // Counter-clockwise in the drawing is clockwise in SVG's y-down user space.
      if (text.angle_deg != 0.0) out += " transform=\"rotate(" + num(-text.angle_deg) + " " + x + " " + y + ")\"";
      out += ">" + escaped(text.text) + "</text>\n";
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace tessella::internal
