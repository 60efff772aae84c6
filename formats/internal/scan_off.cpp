// Walks an ascii OFF file the way OpenMesh 9.0's _OFFReader_::read_ascii will: the first line is
// the magic, then counts and values are read with `>>` across lines, except that after each
// vertex (and, for COFF, each face) the rest of the line is taken with getline.
#include <limits>
#include <string>

#include "io/mesh_file_text.h"
#include "formats/internal/mesh_prescan.h"

namespace tessella::internal {

namespace {

class OffScanner {
 public:
  OffScanner(const std::string& path, std::string_view bytes, long long max_faces)
      : path_(path), bytes_(bytes), max_faces_(max_faces) {}

  OffScan scan() {
    TextCursor cursor(bytes_);
    std::string_view magic;
    cursor.rest_of_line(magic);
    while (!magic.empty() && is_space(magic.back())) magic.remove_suffix(1);
    parse_magic(magic);

    std::string_view token;
    long long counts[3] = {};
    const char* names[3] = {"vertex count", "face count", "edge count"};
    for (int k = 0; k < 3; ++k) {
      if (!cursor.next(token)) fail("the file ends before the vertex, face and edge counts");
      check_comment(token, cursor.line());
      if (!parse_integer(token, 0, std::numeric_limits<int>::max(), counts[k]))
        fail(cursor.line(), std::string("bad ") + names[k] + " " + shown(token));
    }
    OffScan result;
    result.vertex_count = counts[0];
    result.face_count = counts[1];
    if (result.face_count > max_faces_) fail(more_faces_than_allowed(result.face_count, max_faces_));

    const int values_per_vertex = has_normals_ ? 6 : 3;
    for (long long v = 0; v < result.vertex_count; ++v) {
      for (int k = 0; k < values_per_vertex; ++k) {
        if (!cursor.next(token)) truncated("vertex", v, result.vertex_count);
        check_comment(token, cursor.line());
        double value = 0.0;
        if (!parse_stream_float(token, value))
          fail(cursor.line(),
               "vertex " + std::to_string(v) + ": " + shown(token) + " is not a float");
      }
      // OpenMesh takes the rest of the line as colour / texture values (or ignores it).
      std::string_view rest;
      cursor.rest_of_line(rest);
    }
    for (long long f = 0; f < result.face_count; ++f) {
      if (!cursor.next(token)) truncated("face", f, result.face_count);
      check_comment(token, cursor.line());
      long long corners = 0;
      if (!parse_integer(token, 0, std::numeric_limits<int>::max(), corners))
        fail(cursor.line(),
             "face " + std::to_string(f) + " has a bad corner count " + shown(token));
      for (long long k = 0; k < corners; ++k) {
        if (!cursor.next(token)) truncated("face", f, result.face_count);
        long long index = 0;
        if (!parse_integer(token, std::numeric_limits<long long>::min(),
                           std::numeric_limits<long long>::max(), index))
          fail(cursor.line(),
               "face " + std::to_string(f) + ": " + shown(token) + " is not a vertex index");
        if (index < 0 || index >= result.vertex_count)
          fail(cursor.line(), "face " + std::to_string(f) + " has vertex index " +
                                  std::to_string(index) + ", out of range (the file has " +
                                  std::to_string(result.vertex_count) + " vertices)");
      }
      if (has_colours_) {
        std::string_view rest;
        cursor.rest_of_line(rest);
      } else if (!cursor.line_is_done()) {
        // OpenMesh would read these values as the next face's corner count and indices.
        fail(cursor.current_line(), "face " + std::to_string(f) +
                                        " has values after its vertex indices (face colours "
                                        "need a 'COFF' header)");
      }
    }
    if (!cursor.at_end()) {
      cursor.next(token);
      fail(cursor.line(),
           "more data than the header declares (" + shown(token) + " after the last face)");
    }
    return result;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw_bad_file(path_, problem); }
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw_bad_file(path_, "line " + std::to_string(line) + ": " + problem);
  }

  void parse_magic(std::string_view magic) {
    // [ST][C][N]OFF, the prefixes in OpenMesh's order; 4OFF/nOFF (other dimensions) and binary
    // OFF (OpenMesh reads it little-endian, against the format's big-endian definition) are not.
    std::string_view rest = magic;
    if (rest.substr(0, 2) == "ST") rest.remove_prefix(2);
    if (rest.substr(0, 1) == "C") {
      has_colours_ = true;
      rest.remove_prefix(1);
    }
    if (rest.substr(0, 1) == "N") {
      has_normals_ = true;
      rest.remove_prefix(1);
    }
    if (rest.substr(0, 1) == "4" || rest.substr(0, 1) == "n")
      fail(1, "only 3-dimensional OFF is supported (" + shown(magic) + ")");
    if (rest.substr(0, 3) != "OFF") fail("not an OFF file (the first line is not 'OFF')");
    rest.remove_prefix(3);
    while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
    if (rest.substr(0, 6) == "BINARY") fail(1, "binary OFF is not supported; save it as ascii");
    if (!rest.empty())
      fail(1, "the first line must be just 'OFF' (put the counts on the next line)");
  }

  void check_comment(std::string_view token, int line) const {
    if (!token.empty() && token[0] == '#')
      fail(line, "comments are not supported in OFF files (OpenMesh reads them as data)");
  }

  [[noreturn]] void truncated(const char* what, long long item, long long count) const {
    fail(std::string("the file ends in ") + what + " " + std::to_string(item) + " of " +
         std::to_string(count) + ": truncated, or the header's counts are too large");
  }

  const std::string& path_;
  std::string_view bytes_;
  long long max_faces_;
  bool has_colours_ = false;
  bool has_normals_ = false;
};

}  // namespace

OffScan scan_off(const std::string& path, std::string_view bytes, long long max_faces) {
  return OffScanner(path, bytes, max_faces).scan();
}

}  // namespace tessella::internal
