// Walks a PLY file the way OpenMesh 9.0's _PLYReader_ will (token by token for the header and
// for ascii data, record by record for binary data) and rejects what it would misread.
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "io/mesh_file_text.h"
#include "formats/internal/mesh_prescan.h"

namespace tessella::internal {

namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

int size_of(Scalar type) {
  switch (type) {
    case Scalar::int8:
    case Scalar::uint8:
      return 1;
    case Scalar::int16:
    case Scalar::uint16:
      return 2;
    case Scalar::int32:
    case Scalar::uint32:
    case Scalar::float32:
      return 4;
    case Scalar::float64:
      return 8;
  }
  return 0;
}

bool is_float(Scalar type) { return type == Scalar::float32 || type == Scalar::float64; }

// The type names OpenMesh knows (PLY's classic names and the sized ones).
bool scalar_from_name(std::string_view name, Scalar& type) {
  struct Name {
    const char* text;
    Scalar type;
  };
  static const Name names[] = {
      {"char", Scalar::int8},      {"int8", Scalar::int8},       {"uchar", Scalar::uint8},
      {"uint8", Scalar::uint8},    {"short", Scalar::int16},     {"int16", Scalar::int16},
      {"ushort", Scalar::uint16},  {"uint16", Scalar::uint16},   {"int", Scalar::int32},
      {"int32", Scalar::int32},    {"uint", Scalar::uint32},     {"uint32", Scalar::uint32},
      {"float", Scalar::float32},  {"float32", Scalar::float32}, {"double", Scalar::float64},
      {"float64", Scalar::float64}};
  for (const Name& n : names)
    if (name == n.text) {
      type = n.type;
      return true;
    }
  return false;
}

// How OpenMesh's reader treats a property, which decides what its values must look like.
enum class Role {
  coordinate,       // vertex x y z: read as float
  float_attribute,  // vertex nx ny nz u v s t: read as float, then dropped (we ask for none)
  colour,           // red green blue alpha (diffuse_* on vertices): read as int or float
  vertex_indices,   // face vertex_indices / vertex_index
  skipped,          // anything else: skipped as one token (ascii) or one scalar (binary)
};

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::uint8;
  Scalar value_type = Scalar::float32;
  Role role = Role::skipped;
  int line = 0;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
  int line = 0;
};

Role role_of(const std::string& element, const std::string& property, bool is_list) {
  if (element == "vertex" && !is_list) {
    if (property == "x" || property == "y" || property == "z") return Role::coordinate;
    if (property == "nx" || property == "ny" || property == "nz" || property == "u" ||
        property == "v" || property == "s" || property == "t")
      return Role::float_attribute;
    if (property == "red" || property == "green" || property == "blue" || property == "alpha" ||
        property == "diffuse_red" || property == "diffuse_green" || property == "diffuse_blue")
      return Role::colour;
  }
  if (element == "face") {
    if (is_list && (property == "vertex_indices" || property == "vertex_index"))
      return Role::vertex_indices;
    if (!is_list &&
        (property == "red" || property == "green" || property == "blue" || property == "alpha"))
      return Role::colour;
  }
  return Role::skipped;
}

class PlyScanner {
 public:
  PlyScanner(const std::string& path, std::string_view bytes, long long max_faces)
      : path_(path), bytes_(bytes), max_faces_(max_faces) {}

  PlyScan scan() {
    parse_header();
    check_elements();
    for (const Element& e : elements_)
      if (e.name == "face" && e.count > max_faces_) fail(more_faces_than_allowed(e.count, max_faces_));
    if (format_ == "ascii")
      walk_ascii();
    else
      walk_binary();
    PlyScan result;
    result.is_binary = format_ != "ascii";
    for (const Element& e : elements_) {
      if (e.name == "vertex") result.vertex_count = e.count;
      if (e.name == "face") result.face_count = e.count;
    }
    return result;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw_bad_file(path_, problem); }
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw_bad_file(path_, "line " + std::to_string(line) + ": " + problem);
  }

  void parse_header() {
    TextCursor cursor(bytes_);
    std::string_view first;
    cursor.rest_of_line(first);
    while (!first.empty() && is_space(first.back())) first.remove_suffix(1);
    while (!first.empty() && is_space(first.front())) first.remove_prefix(1);
    if (first != "ply" && first != "PLY") fail("not a PLY file (the first line is not 'ply')");

    std::string_view token;
    if (!cursor.next(token) || token != "format")
      fail(cursor.line(), "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    const int format_line = cursor.line();
    std::string_view version;
    if (!cursor.next(token) || cursor.line() != format_line || !cursor.next(version) ||
        cursor.line() != format_line || !cursor.line_is_done())
      fail(format_line, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    format_ = std::string(token);
    if (format_ != "ascii" && format_ != "binary_little_endian" && format_ != "binary_big_endian")
      fail(format_line, "unknown PLY format " + shown(token));
    double ignored = 0.0;
    if (!parse_stream_float(version, ignored))
      fail(format_line, "bad PLY version " + shown(version));

    // OpenMesh finds binary data from the stream position before the `end_header` token, assuming
    // exactly one newline on each side of it; track that position to check the assumption.
    std::size_t position_before_keyword = cursor.position();
    while (true) {
      if (!cursor.next(token)) fail("the header never ends (no 'end_header')");
      const int line = cursor.line();
      if (token == "end_header") {
        if (!cursor.line_is_done()) fail(line, "'end_header' must be alone on its line");
        locate_data(cursor.position(), position_before_keyword, line);
        return;
      }
      if (token == "comment") {
        std::string_view rest;
        cursor.rest_of_line(rest);
      } else if (token == "obj_info") {
        // OpenMesh reads each further word of the line as a keyword; only harmless ones may follow.
        while (!cursor.line_is_done()) {
          cursor.next(token);
          if (token == "element" || token == "property" || token == "comment" ||
              token == "end_header" || token == "obj_info")
            fail(line, "obj_info text contains the keyword " + shown(token));
        }
      } else if (token == "element") {
        parse_element(cursor, line);
      } else if (token == "property") {
        parse_property(cursor, line);
      } else {
        fail(line, "unknown PLY header keyword " + shown(token));
      }
      position_before_keyword = cursor.position();
    }
  }

  void locate_data(std::size_t after_end_header, std::size_t position_before_keyword, int line) {
    std::size_t start = after_end_header;
    if (start < bytes_.size() && bytes_[start] == '\r') ++start;
    if (start < bytes_.size() && bytes_[start] == '\n') {
      ++start;
    } else if (start < bytes_.size() || format_ != "ascii") {
      fail(line, "'end_header' must end with a newline");
    }
    data_start_ = start;
    ascii_start_ = after_end_header;
    ascii_line_ = line;
    if (format_ == "ascii") return;
    const bool crlf = position_before_keyword + 1 < bytes_.size() &&
                      bytes_[position_before_keyword] == '\r' &&
                      bytes_[position_before_keyword + 1] == '\n';
    const std::size_t openmesh_start = position_before_keyword + (crlf ? 14 : 12);
    if (openmesh_start != data_start_)
      fail(line,
           "OpenMesh would look for the binary data at the wrong offset: the line before "
           "'end_header' must end right after its last word (no comment, no trailing spaces), "
           "with the same newline style as 'end_header'");
  }

  void parse_element(TextCursor& cursor, int line) {
    std::string_view name, count;
    if (!cursor.next(name) || cursor.line() != line || !cursor.next(count) ||
        cursor.line() != line || !cursor.line_is_done())
      fail(line, "expected 'element NAME COUNT'");
    Element element;
    element.name = std::string(name);
    element.line = line;
    if (!parse_integer(count, 0, std::numeric_limits<int>::max(), element.count))
      fail(line, "element " + shown(name) + " has a bad count " + shown(count));
    for (const Element& e : elements_)
      if (e.name == element.name && (e.name == "vertex" || e.name == "face"))
        fail(line, "a second '" + e.name + "' element");
    elements_.push_back(std::move(element));
  }

  void parse_property(TextCursor& cursor, int line) {
    if (elements_.empty()) fail(line, "a property before any element");
    std::string_view first;
    if (!cursor.next(first) || cursor.line() != line)
      fail(line, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
    Property property;
    property.line = line;
    if (first == "list") {
      std::string_view count_type, value_type, name;
      if (!cursor.next(count_type) || cursor.line() != line || !cursor.next(value_type) ||
          cursor.line() != line || !cursor.next(name) || cursor.line() != line ||
          !cursor.line_is_done())
        fail(line, "expected 'property list COUNT_TYPE TYPE NAME'");
      // OpenMesh accepts only these four list count types.
      if (count_type == "uchar" || count_type == "uint8")
        property.count_type = Scalar::uint8;
      else if (count_type == "uint16")
        property.count_type = Scalar::uint16;
      else if (count_type == "int")
        property.count_type = Scalar::int32;
      else if (count_type == "ushort")  // the same two bytes as uint16, under a name OpenMesh does not read
        fail(line, "list count type 'ushort' is not read by OpenMesh; it is uint16 under another name: change "
                   "'list ushort' to 'list uint16' in the header (the data stay as they are)");
      else
        fail(line, "list count type " + shown(count_type) +
                       " is not read by OpenMesh (it reads uchar, uint8, uint16 or int)");
      if (!scalar_from_name(value_type, property.value_type))
        fail(line, "unknown PLY type " + shown(value_type));
      property.is_list = true;
      property.name = std::string(name);
    } else {
      std::string_view name;
      if (!cursor.next(name) || cursor.line() != line || !cursor.line_is_done())
        fail(line, "expected 'property TYPE NAME'");
      if (!scalar_from_name(first, property.value_type))
        fail(line, "unknown PLY type " + shown(first));
      Scalar ignored;
      if (scalar_from_name(name, ignored)) fail(line, "property named like a type " + shown(name));
      property.name = std::string(name);
    }
    Element& element = elements_.back();
    property.role = role_of(element.name, property.name, property.is_list);
    for (const Property& p : element.properties)
      if (p.name == property.name)
        fail(line, "element '" + element.name + "' has two properties " + shown(p.name));
    element.properties.push_back(std::move(property));
  }

  void check_elements() {
    int vertex = -1, face = -1;
    for (int i = 0; i < static_cast<int>(elements_.size()); ++i) {
      if (elements_[i].name == "vertex") vertex = i;
      if (elements_[i].name == "face") face = i;
    }
    if (vertex < 0) fail("no 'element vertex' in the header");
    if (face >= 0 && face < vertex) fail("the face element comes before the vertex element");
    const bool binary = format_ != "ascii";
    // OpenMesh reads every element up to and including the faces, then stops.
    const int last_read = face >= 0 ? face : static_cast<int>(elements_.size()) - 1;
    for (int i = 0; i <= last_read; ++i) {
      const Element& element = elements_[i];
      if (element.properties.empty() && element.count > 0)
        fail(element.line, "element " + shown(element.name) + " has no properties");
      int coordinates = 0, indices = 0;
      for (const Property& p : element.properties) {
        if (p.role == Role::coordinate) ++coordinates;
        if (p.role == Role::vertex_indices) ++indices;
        if (p.is_list && p.role != Role::vertex_indices)
          fail(p.line, "list property " + shown(p.name) + " on element '" + element.name +
                           "' is not supported (OpenMesh would misread it)");
        if (p.role == Role::vertex_indices && is_float(p.value_type))
          fail(p.line, "face vertex indices must be integers");
        if (binary && (p.role == Role::coordinate || p.role == Role::float_attribute) &&
            !is_float(p.value_type))
          fail(p.line, "binary property " + shown(p.name) +
                           " must be float or double (OpenMesh reads no integer coordinates)");
        if (p.role == Role::colour && p.value_type == Scalar::float64)
          fail(p.line, "colour property " + shown(p.name) +
                           " is double; OpenMesh reads colours as integers or float");
      }
      if (element.name == "vertex" && coordinates != 3)
        fail(element.line, "the vertex element needs properties x, y and z");
      if (element.name == "face" && indices != 1)
        fail(element.line, "the face element needs a 'vertex_indices' list");
    }
    vertex_count_ = elements_[vertex].count;
  }

  void walk_ascii() {
    TextCursor cursor(bytes_, ascii_start_, ascii_line_);
    bool faces_done = false;
    std::string_view token;
    for (const Element& element : elements_) {
      const bool is_read = !faces_done;  // OpenMesh stops after the faces
      for (long long item = 0; item < element.count; ++item) {
        for (const Property& p : element.properties) {
          if (!cursor.next(token)) truncated(element, item);
          if (!is_read) {
            if (p.is_list) {
              long long n = 0;
              if (!parse_integer(token, 0, std::numeric_limits<int>::max(), n))
                fail(cursor.line(), "bad list size " + shown(token));
              for (long long k = 0; k < n; ++k)
                if (!cursor.next(token)) truncated(element, item);
            }
            continue;
          }
          check_ascii_value(cursor, element, item, p, token);
        }
      }
      if (element.name == "face") faces_done = true;
    }
    if (!cursor.at_end()) {
      cursor.next(token);
      fail(cursor.line(),
           "more data than the header declares (" + shown(token) + " after the last element)");
    }
  }

  void check_ascii_value(TextCursor& cursor, const Element& element, long long item,
                         const Property& p, std::string_view token) {
    const std::string where =
        element.name + " " + std::to_string(item) + ", property '" + p.name + "'";
    double value = 0.0;
    long long integer = 0;
    switch (p.role) {
      case Role::coordinate:
      case Role::float_attribute:
        if (!parse_stream_float(token, value))
          fail(cursor.line(), shown(token) + " is not a float (" + where + ")");
        return;
      case Role::colour:
        if (is_float(p.value_type) ? !parse_stream_float(token, value)
                                   : !parse_integer(token, std::numeric_limits<int>::min(),
                                                    std::numeric_limits<int>::max(), integer))
          fail(cursor.line(), shown(token) + " is not a colour value (" + where + ")");
        return;
      case Role::vertex_indices: {
        long long corners = 0;
        if (!parse_integer(token, 0, std::numeric_limits<int>::max(), corners))
          fail(cursor.line(),
               "face " + std::to_string(item) + " has a bad corner count " + shown(token));
        for (long long k = 0; k < corners; ++k) {
          if (!cursor.next(token)) truncated(element, item);
          long long index = 0;
          if (!parse_integer(token, std::numeric_limits<long long>::min(),
                             std::numeric_limits<long long>::max(), index))
            fail(cursor.line(),
                 "face " + std::to_string(item) + ": " + shown(token) + " is not a vertex index");
          check_index(index, item, cursor.line());
        }
        return;
      }
      case Role::skipped:
        return;
    }
  }

  void check_index(long long index, long long face, int line) const {
    if (index >= 0 && index < vertex_count_) return;
    const std::string problem = "face " + std::to_string(face) + " has vertex index " +
                                std::to_string(index) + ", out of range (the file has " +
                                std::to_string(vertex_count_) + " vertices)";
    if (line > 0) fail(line, problem);
    fail(problem);
  }

  [[noreturn]] void truncated(const Element& element, long long item) const {
    fail("the file ends in " + element.name + " " + std::to_string(item) + " of " +
         std::to_string(element.count) + ": truncated, or the header's counts are too large");
  }

  std::uint64_t read_unsigned(std::size_t at, int size) const {
    unsigned char raw[8] = {};
    std::memcpy(raw, bytes_.data() + at, size);
    std::uint64_t value = 0;
    if (format_ == "binary_big_endian")
      for (int k = 0; k < size; ++k) value = (value << 8) | raw[k];
    else
      for (int k = size - 1; k >= 0; --k) value = (value << 8) | raw[k];
    return value;
  }

  long long read_integer(std::size_t at, Scalar type) const {
    const std::uint64_t raw = read_unsigned(at, size_of(type));
    switch (type) {
      case Scalar::int8:
        return static_cast<std::int8_t>(raw);
      case Scalar::int16:
        return static_cast<std::int16_t>(raw);
      case Scalar::int32:
        return static_cast<std::int32_t>(raw);
      default:
        return static_cast<long long>(raw);
    }
  }

  void walk_binary() {
    std::size_t at = data_start_;
    const std::size_t size = bytes_.size();
    for (const Element& element : elements_) {
      bool has_list = false;
      std::size_t record = 0;
      for (const Property& p : element.properties) {
        if (p.is_list)
          has_list = true;
        else
          record += size_of(p.value_type);
      }
      if (!has_list) {
        // Fixed-size records: compare the whole element with what is left, without overflow.
        const std::size_t left = size - at;
        if (record > 0 && static_cast<unsigned long long>(element.count) > left / record)
          fail("truncated: the header promises " + std::to_string(element.count) + " " +
               element.name + " records of " + std::to_string(record) + " bytes, but only " +
               std::to_string(left) + " bytes are left");
        at += record * static_cast<std::size_t>(element.count);
        continue;
      }
      for (long long item = 0; item < element.count; ++item) {
        for (const Property& p : element.properties) {
          if (!p.is_list) {
            if (size - at < static_cast<std::size_t>(size_of(p.value_type)))
              truncated(element, item);
            at += size_of(p.value_type);
            continue;
          }
          const int count_size = size_of(p.count_type);
          if (size - at < static_cast<std::size_t>(count_size)) truncated(element, item);
          const long long n = read_integer(at, p.count_type);
          at += count_size;
          if (n < 0)
            fail(element.name + " " + std::to_string(item) + " has a negative list size " +
                 std::to_string(n));
          const int value_size = size_of(p.value_type);
          if (static_cast<unsigned long long>(n) > (size - at) / value_size)
            truncated(element, item);
          if (p.role == Role::vertex_indices)
            for (long long k = 0; k < n; ++k)
              check_index(read_integer(at + k * value_size, p.value_type), item, 0);
          at += static_cast<std::size_t>(n) * value_size;
        }
      }
    }
    if (at != size)
      fail(std::to_string(size - at) +
           " bytes after the last element: the header's counts are smaller than the data");
  }

  const std::string& path_;
  std::string_view bytes_;
  std::string format_;
  std::vector<Element> elements_;
  std::size_t data_start_ = 0;
  std::size_t ascii_start_ = 0;
  int ascii_line_ = 1;
  long long vertex_count_ = 0;
  long long max_faces_;
};

}  // namespace

PlyScan scan_ply(const std::string& path, std::string_view bytes, long long max_faces) {
  return PlyScanner(path, bytes, max_faces).scan();
}

}  // namespace tessella::internal
