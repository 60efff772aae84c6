// OBJ is read by our own parser rather than OpenMesh's _OBJReader_, which (OpenMesh 9.0) stores
// positions as float (write_obj's %.17g round trip would not be exact), follows `mtllib` to open
// other files, silently drops repeated corners of a face, and keeps an uninitialised or stale
// index when a face token does not parse. The format is small; strictness here is cheap.
#include <algorithm>
#include <array>
#include <limits>
#include <string>

#include "io/mesh_file_text.h"
#include "formats/internal/polygon_soup.h"

namespace tessella::internal {

namespace {

bool is_word(std::string_view token) {
  if (token.empty()) return false;
  const char c0 = token[0];
  if (!((c0 >= 'a' && c0 <= 'z') || (c0 >= 'A' && c0 <= 'Z'))) return false;
  for (const char c : token)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      return false;
  return true;
}

// Splits a line into tokens separated by blanks (the line has no newline).
class LineTokens {
 public:
  explicit LineTokens(std::string_view line) : line_(line) {}
  bool next(std::string_view& token) {
    while (position_ < line_.size() && is_space(line_[position_])) ++position_;
    if (position_ >= line_.size()) return false;
    const std::size_t start = position_;
    while (position_ < line_.size() && !is_space(line_[position_])) ++position_;
    token = line_.substr(start, position_ - start);
    return true;
  }

 private:
  std::string_view line_;
  std::size_t position_ = 0;
};

class ObjParser {
 public:
  ObjParser(const std::string& path, std::string_view text, long long max_faces)
      : path_(path), text_(text), max_faces_(max_faces) {}

  PolygonSoup parse() {
    if (text_.size() >= 3 && text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
    std::size_t position = 0;
    int line_number = 0;
    std::string joined;  // only used for lines continued with a trailing backslash
    while (position < text_.size()) {
      std::size_t end = text_.find('\n', position);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(position, end - position);
      position = end + 1;
      ++line_number;
      const int first_line = line_number;
      line = trimmed(line);
      if (!line.empty() && line.back() == '\\') {
        joined.assign(line.substr(0, line.size() - 1));
        while (position < text_.size()) {
          std::size_t next_end = text_.find('\n', position);
          if (next_end == std::string_view::npos) next_end = text_.size();
          std::string_view next = trimmed(text_.substr(position, next_end - position));
          position = next_end + 1;
          ++line_number;
          joined += ' ';
          if (!next.empty() && next.back() == '\\') {
            joined.append(next.substr(0, next.size() - 1));
            continue;
          }
          joined.append(next);
          break;
        }
        parse_line(joined, first_line);
      } else {
        parse_line(line, first_line);
      }
    }
    check_forward_references();
    return std::move(soup_);
  }

 private:
  static std::string_view trimmed(std::string_view line) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
    return line;
  }

  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw_bad_file(path_, "line " + std::to_string(line) + ": " + problem);
  }

  void parse_line(std::string_view line, int line_number) {
    LineTokens tokens(line);
    std::string_view keyword;
    if (!tokens.next(keyword)) return;
    if (keyword == "v") {
      parse_vertex(tokens, line_number);
    } else if (keyword == "f") {
      parse_face(tokens, line_number);
    } else if (!is_word(keyword)) {
      fail(line_number, "unparsable " + shown(keyword) + " (not an OBJ statement)");
    }
    // Other statements (vt, vn, g, o, s, usemtl, mtllib, l, p, …) carry nothing we use.
  }

  void parse_vertex(LineTokens& tokens, int line_number) {
    std::array<double, 3> xyz{};
    std::string_view token;
    for (int k = 0; k < 3; ++k) {
      if (!tokens.next(token)) fail(line_number, "vertex has fewer than 3 coordinates");
      xyz[k] = number(token, line_number);
    }
    // Up to four more numbers may follow (w, or a colour r g b [a]); anything else is garbage.
    int extra = 0;
    while (tokens.next(token)) {
      number(token, line_number);
      if (++extra > 4) fail(line_number, "vertex has more than 7 numbers");
    }
    if (soup_.vertex_count() == std::numeric_limits<int>::max())
      fail(line_number, "more than 2147483647 vertices");
    soup_.xyz.insert(soup_.xyz.end(), xyz.begin(), xyz.end());
  }

  double number(std::string_view token, int line_number) const {
    double value = 0.0;
    if (!parse_decimal_double(token, value)) {
      if (is_decimal_shape(token)) fail(line_number, "number " + shown(token) + " is out of range");
      fail(line_number, shown(token) + " is not a number");
    }
    return value;
  }

  static bool is_decimal_shape(std::string_view token) {
    std::size_t i = 0;
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < token.size() && token[i] >= '0' && token[i] <= '9') ++i, ++digits;
    if (i < token.size() && token[i] == '.') {
      ++i;
      while (i < token.size() && token[i] >= '0' && token[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
      ++i;
      if (i < token.size() && (token[i] == '+' || token[i] == '-')) ++i;
      std::size_t exponent_digits = 0;
      while (i < token.size() && token[i] >= '0' && token[i] <= '9') ++i, ++exponent_digits;
      if (exponent_digits == 0) return false;
    }
    return i == token.size();
  }

  void parse_face(LineTokens& tokens, int line_number) {
    if (soup_.face_count() >= max_faces_)
      fail(line_number, "more faces than --max-faces " + std::to_string(max_faces_));
    std::string_view token;
    const long long defined = soup_.vertex_count();
    while (tokens.next(token)) {
      // v, v/t, v//n or v/t/n: only v matters; t and n must still be integers when present.
      const std::size_t slash = token.find('/');
      const std::string_view vertex = token.substr(0, slash);
      if (slash != std::string_view::npos) {
        std::string_view rest = token.substr(slash + 1);
        for (int part = 0; part < 2 && !rest.empty(); ++part) {
          const std::size_t next = rest.find('/');
          const std::string_view field = rest.substr(0, next);
          long long ignored = 0;
          if (!field.empty() && !parse_integer(field, -(1LL << 40), 1LL << 40, ignored))
            fail(line_number, "face corner " + shown(token) + " is not v, v/t, v//n or v/t/n");
          if (next == std::string_view::npos) {
            rest = {};
          } else {
            rest = rest.substr(next + 1);
            if (part == 1) fail(line_number, "face corner " + shown(token) + " has too many '/'");
          }
        }
      }
      long long index = 0;
      if (!parse_integer(vertex, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(),
                         index)) {
        if (!vertex.empty() && is_decimal_shape(vertex) &&
            vertex.find_first_of(".eE") == std::string_view::npos)
          fail(line_number, "face index " + shown(vertex) + " is out of range");
        fail(line_number, "face corner " + shown(token) + " is not a vertex index");
      }
      if (index == 0) fail(line_number, "face index 0 (OBJ indices start at 1)");
      if (index < 0) {
        // Relative: -1 is the last vertex defined so far.
        if (-index > defined)
          fail(line_number, "relative face index " + std::to_string(index) + " reaches before " +
                                "the first vertex (" + std::to_string(defined) +
                                " defined so far)");
        index = defined + index;
      } else {
        index -= 1;
        if (index > max_index_) {
          max_index_ = index;
          max_index_line_ = line_number;
        }
      }
      soup_.corners.push_back(static_cast<int>(index));
    }
    soup_.face_start.push_back(static_cast<int>(soup_.corners.size()));
    soup_.face_line.push_back(line_number);
  }

  void check_forward_references() const {
    // OBJ references earlier vertices; like OpenMesh we accept later ones, but none past the end.
    if (max_index_ >= soup_.vertex_count())
      fail(max_index_line_, "face index " + std::to_string(max_index_ + 1) +
                                " is out of range (the file has " +
                                std::to_string(soup_.vertex_count()) + " vertices)");
  }

  const std::string& path_;
  std::string_view text_;
  PolygonSoup soup_;
  long long max_faces_;
  long long max_index_ = -1;
  int max_index_line_ = 0;
};

}  // namespace

PolygonSoup read_obj_soup(const std::string& path, std::string_view bytes, long long max_faces) {
  return ObjParser(path, bytes, max_faces).parse();
}

}  // namespace tessella::internal
