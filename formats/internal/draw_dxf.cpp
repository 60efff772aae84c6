#include "formats/internal/draw_dxf.h"

#include <dxflib/dl_dxf.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <vector>
#include <memory>
#include <numbers>
#include <string>

#include "core/errors.h"
#include "io/atomic_output.h"

namespace tessella::internal {

namespace {

constexpr int by_layer = 256;

// dxflib's ASCII writer, byte for byte, into a string: DL_WriterA flushes its stream after every
// real (a system call per coordinate) and can only write to a file name, so the DXF is built in
// memory and written atomically like every other output. dxflib's DL_Dxf takes a DL_WriterA, whose
// dxf* members are virtual: this subclass overrides all of them and never uses the base's stream.
class StringWriter : public DL_WriterA {
 public:
  explicit StringWriter(DL_Codes::version version) : DL_WriterA("", version), version_(version) {}
  mutable std::string text;
  // Set for the ENTITIES section. dxflib writes every entity's colour, lineweight, linetype scale
  // and linetype even when they are the defaults (BYLAYER, BYLAYER, 1, BYLAYER), a fifth of a
  // cutting file's bytes; readers take an absent group as its default, so those groups are left out.
  bool omit_entity_defaults = false;

  // Nine decimals (six for DL_Codes::AC1009_MIN) with the trailing zeros after the first decimal
  // cut, as DL_WriterA::dxfReal cuts them (it writes 16 decimals). Drawings are in mm: 1e-9 mm is
  // far below rounding of the model itself, and the 16 decimals of noise made a 10k-part
  // cutting sheet a quarter longer to write and to read.
  void dxfReal(int gc, double value) const override {
    if (omit_entity_defaults && gc == 48 && value == 1.0) return;
    char str[400];
    const auto result = std::to_chars(str, str + sizeof str - 1, value, std::chars_format::fixed,
                                      version_ == DL_Codes::AC1009_MIN ? 6 : 9);
    *result.ptr = '\0';
    const int length = static_cast<int>(result.ptr - str);
    bool dot = false;
    int end = -1;
    for (int i = 0; i < length; ++i) {
      if (str[i] == '.') {
        dot = true;
        end = i + 2;
      } else if (dot && str[i] != '0') {
        end = i + 1;
      }
    }
    if (end > 0 && end < length) str[end] = '\0';
    dxfString(gc, str);
  }
  void dxfInt(int gc, int value) const override {
    if (omit_entity_defaults && ((gc == 62 && value == by_layer) || (gc == 370 && value == -1))) return;
    group(gc);
    char digits[16];
    const auto result = std::to_chars(digits, digits + sizeof digits, value);
    text.append(digits, result.ptr);
    text += '\n';
  }
  void dxfHex(int gc, int value) const override {
    char str[12];
    std::snprintf(str, sizeof str, "%0X", static_cast<unsigned>(value));
    dxfString(gc, str);
  }
  void dxfString(int gc, const char* value) const override {
    if (value == nullptr || (omit_entity_defaults && gc == 6 && std::strcmp(value, "BYLAYER") == 0)) return;
    group(gc);
    text += value;
    text += '\n';
  }
  void dxfString(int gc, const std::string& value) const override {
    if (omit_entity_defaults && gc == 6 && value == "BYLAYER") return;
    group(gc);
    text += value;
    text += '\n';
  }

 private:
  void group(int gc) const {
    text += gc < 10 ? "  " : gc < 100 ? " " : "";
    char digits[16];
    const auto result = std::to_chars(digits, digits + sizeof digits, gc);
    text.append(digits, result.ptr);
    text += '\n';
  }
  DL_Codes::version version_;
};

DL_Attributes attributes(DrawLayer layer) {
  return DL_Attributes(draw_layer_name(layer), by_layer, -1, -1, "BYLAYER");
}

void write_header(DL_Dxf& dxf, DL_WriterA& dw, const std::array<double, 4>& extent, bool r2000) {
  dxf.writeHeader(dw);  // $ACADVER (and $HANDSEED in R2000); the section stays open for ours
  dw.dxfString(9, "$INSUNITS");
  dw.dxfInt(70, 4);  // millimetres
  if (r2000) {
    dw.dxfString(9, "$MEASUREMENT");
    dw.dxfInt(70, 1);  // metric
  }
  dw.dxfString(9, "$EXTMIN");
  dw.dxfReal(10, extent[0]);
  dw.dxfReal(20, extent[1]);
  dw.dxfReal(30, 0.0);
  dw.dxfString(9, "$EXTMAX");
  dw.dxfReal(10, extent[2]);
  dw.dxfReal(20, extent[3]);
  dw.dxfReal(30, 0.0);
  dw.sectionEnd();
}

std::string dimension_block(size_t i);

void write_tables(DL_Dxf& dxf, DL_WriterA& dw, const Drawing& drawing, bool r2000) {
  dw.sectionTables();
  dxf.writeVPort(dw);

  dw.tableLinetypes(r2000 ? 3 : 1);  // dxflib leaves BYBLOCK and BYLAYER out of R12 itself
  dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Solid line", 0, 0, 0.0));
  dw.tableEnd();

  const std::vector<DrawLayer> layers = file_layers(drawing);
  dw.tableLayers(1 + static_cast<int>(layers.size()));
  dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", 7, -1, -1, "CONTINUOUS"));
  for (const DrawLayer layer : layers)
    dxf.writeLayer(dw, DL_LayerData(draw_layer_name(layer), 0),
                   DL_Attributes("", draw_layer_aci(layer), -1, -1, "CONTINUOUS"));
  dw.tableEnd();

  dw.tableStyle(1);
  dxf.writeStyle(dw, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw.tableEnd();

  dxf.writeView(dw);
  dxf.writeUcs(dw);

  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();

  dxf.writeDimStyle(dw, 2.5, 1.25, 0.625, 0.625, 2.5);
  if (r2000) {
    dxf.writeBlockRecord(dw);  // *Model_Space, *Paper_Space, *Paper_Space0
    for (size_t i = 0; i < drawing.dimensions().size(); ++i) dxf.writeBlockRecord(dw, dimension_block(i));
    dw.tableEnd();
  }
  dw.sectionEnd();
}

void write_dimension_blocks(DL_Dxf& dxf, DL_WriterA& dw, const Drawing& drawing);

void write_blocks(DL_Dxf& dxf, DL_WriterA& dw, const Drawing& drawing, bool r2000) {
  dw.sectionBlocks();
  if (r2000)
    for (const char* name : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
      dxf.writeBlock(dw, DL_BlockData(name, 0, 0.0, 0.0, 0.0));
      dxf.writeEndBlock(dw, name);
    }
  write_dimension_blocks(dxf, dw, drawing);
  dw.sectionEnd();
}

void write_path(DL_Dxf& dxf, DL_WriterA& dw, const DrawPath& path) {
  const DL_Attributes attrib = attributes(path.layer);
  if (path.points.size() == 2 && !path.closed) {
    const auto& a = path.points[0];
    const auto& b = path.points[1];
    dxf.writeLine(dw, DL_LineData(a.x(), a.y(), 0.0, b.x(), b.y(), 0.0), attrib);
    return;
  }
  dxf.writePolyline(dw, DL_PolylineData(static_cast<int>(path.points.size()), 0, 0, path.closed ? 1 : 0),
                    attrib);
  for (const auto& p : path.points) dxf.writeVertex(dw, DL_VertexData(p.x(), p.y(), 0.0, 0.0));
  dxf.writePolylineEnd(dw);
}

void write_text(DL_Dxf& dxf, DL_WriterA& dw, const DrawText& text) {
  const int h_justification = text.align == TextAlign::left ? 0 : text.align == TextAlign::centre ? 1 : 2;
  const auto& p = text.position;
  dxf.writeText(dw,
                DL_TextData(p.x(), p.y(), 0.0, p.x(), p.y(), 0.0, text.height_mm, 1.0, 0, h_justification, 0,
                            text.text, "Standard", text.angle_deg * std::numbers::pi / 180.0),
                attributes(text.layer));
}

std::string dimension_block(size_t i) { return "*D" + std::to_string(i + 1); }

// An aligned or 3-point angular DIMENSION (70 = 1 or 5, + 32: its block belongs to it alone) whose geometry block
// *Dn holds the lines and text drawn for it, so every reader shows the same picture and CAD can
// re-dimension from the points. Written group by group: dxflib's writeDimAligned leaves the
// block name out (readers then drop the entity) and writes uninitialised values in 74/75.
void write_dimension(DL_WriterA& dw, const DrawDimension& dim, size_t i, bool r2000) {
  dw.entity("DIMENSION");
  if (r2000) dw.dxfString(100, "AcDbEntity");
  dw.dxfString(8, draw_layer_name(dim.layer));
  if (r2000) dw.dxfString(100, "AcDbDimension");
  dw.dxfString(2, dimension_block(i));
  dw.coord(10, dim.line_point.x(), dim.line_point.y());
  dw.coord(11, dim.text_point.x(), dim.text_point.y());
  dw.dxfInt(70, dim.is_angular ? 37 : 33);  // 5 angular 3-point or 1 aligned, + 32
  dw.dxfString(1, dim.text);
  dw.dxfString(3, "Standard");
  if (r2000) dw.dxfString(100, dim.is_angular ? "AcDb3PointAngularDimension" : "AcDbAlignedDimension");
  dw.coord(13, dim.a.x(), dim.a.y());
  dw.coord(14, dim.b.x(), dim.b.y());
  if (dim.is_angular) dw.coord(15, dim.vertex.x(), dim.vertex.y());
}

void write_dimension_blocks(DL_Dxf& dxf, DL_WriterA& dw, const Drawing& drawing) {
  for (size_t i = 0; i < drawing.dimensions().size(); ++i) {
    const std::string name = dimension_block(i);
    dxf.writeBlock(dw, DL_BlockData(name, 1, 0.0, 0.0, 0.0));
    for (const DrawPath& path : drawing.paths())
      if (path.dimension == static_cast<int>(i)) write_path(dxf, dw, path);
    for (const DrawText& text : drawing.texts())
      if (text.dimension == static_cast<int>(i)) write_text(dxf, dw, text);
    dxf.writeEndBlock(dw, name);
  }
}

void write_entities(DL_Dxf& dxf, StringWriter& dw, const Drawing& drawing, bool r2000) {
  dw.sectionEntities();
  dw.omit_entity_defaults = true;
  for (const DrawPath& path : drawing.paths())
    if (path.dimension < 0) write_path(dxf, dw, path);
  for (size_t i = 0; i < drawing.dimensions().size(); ++i) write_dimension(dw, drawing.dimensions()[i], i, r2000);
  for (const DrawText& text : drawing.texts())
    if (text.dimension < 0) write_text(dxf, dw, text);
  dw.omit_entity_defaults = false;
  dw.sectionEnd();
}

// dxflib's writeObjects writes its fixed OBJECTS section without owner handles (group 330), which
// readers repair (ezdxf: 13 "invalid owner handle" fixes per file). Every object but the root
// dictionary is owned by the dictionary that lists it (a 350 entry), so the owners are added
// from those entries, each right after the object's own handle.
std::string with_object_owners(const std::string& section) {
  std::vector<std::pair<std::string, std::string>> pairs;  // group code line, value line
  for (size_t at = 0; at < section.size();) {
    const size_t code_end = section.find('\n', at);
    if (code_end == std::string::npos) break;
    const size_t value_end = section.find('\n', code_end + 1);
    if (value_end == std::string::npos) break;
    pairs.emplace_back(section.substr(at, code_end - at), section.substr(code_end + 1, value_end - code_end - 1));
    at = value_end + 1;
  }
  const auto code = [](const std::string& line) { return std::atoi(line.c_str()); };
  std::map<std::string, std::string> owner;
  std::set<std::string> owned;  // objects that already name an owner (a 330 before their first 100;
                                // a LAYOUT's later 330 is its block record, not its owner)
  std::string current;
  bool in_subclass = false;
  for (const auto& [c, value] : pairs) {
    if (code(c) == 0) current.clear(), in_subclass = false;
    if (code(c) == 5) current = value;
    if (code(c) == 100) in_subclass = true;
    if (code(c) == 350 && !current.empty()) owner.emplace(value, current);
    if (code(c) == 330 && !current.empty() && !in_subclass) owned.insert(current);
  }
  std::string out;
  out.reserve(section.size() + 16 * owner.size());
  for (const auto& [c, value] : pairs) {
    out += c + "\n" + value + "\n";
    if (code(c) != 5) continue;
    const auto it = owner.find(value);
    if (it != owner.end() && !owned.count(value)) out += "330\n" + it->second + "\n";
  }
  return out;
}

}  // namespace

void write_dxf_drawing(const Drawing& drawing, const std::filesystem::path& path,
                       DxfVersion version) {
  const bool r2000 = version == DxfVersion::r2000;
  const DL_Codes::version code = r2000 ? DL_Codes::AC1015 : DL_Codes::AC1009;
  DL_Dxf dxf;
  // DL_Dxf learns the version only from out(); the writer it opens on /dev/null is dropped.
  std::unique_ptr<DL_WriterA> version_only(dxf.out("/dev/null", code));
  if (!version_only) throw IoError(path.string() + ": dxflib cannot open /dev/null");
  version_only.reset();
  StringWriter dw(code);
  // About 240 bytes an entity (a LINE of 2 points with its attributes): one buffer, not a doubling
  // series of copies of a file that reaches 80 MB on a sheet of 10k parts.
  dw.text.reserve(4096 + 240 * (drawing.paths().size() + drawing.texts().size()));
  write_header(dxf, dw, drawing.extent(), r2000);
  write_tables(dxf, dw, drawing, r2000);
  write_blocks(dxf, dw, drawing, r2000);
  write_entities(dxf, dw, drawing, r2000);
  if (r2000) {
    const size_t objects = dw.text.size();
    dxf.writeObjects(dw);
    dxf.writeObjectsEnd(dw);
    const std::string owned = with_object_owners(dw.text.substr(objects));  // a few kB: copy only it
    dw.text.resize(objects);
    dw.text += owned;
  }
  dw.dxfEOF();
  write_file_atomically(path, dw.text);
}

}  // namespace tessella::internal
