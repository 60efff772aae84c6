// Checks an STL file the way OpenMesh 9.0's _STLReader_ will read it. OpenMesh calls a file binary
// when its size is exactly 84 + 50 × (the triangle count at byte 80) and ascii otherwise, so a
// truncated binary STL would be parsed as text and yield nothing. In ascii it looks for lines
// containing "outer" and takes the next three lines as vertices, whatever they hold.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "io/mesh_file_text.h"
#include "formats/internal/mesh_prescan.h"

namespace tessella::internal {

namespace {

struct Corner {
  float x, y, z;
};

// OpenMesh merges STL vertices with a comparator of tolerance FLT_MIN; corners equal under it
// become one vertex, and a facet with two such corners is dropped.
bool same_vertex(const Corner& a, const Corner& b) {
  return std::fabs(a.x - b.x) <= FLT_MIN && std::fabs(a.y - b.y) <= FLT_MIN &&
         std::fabs(a.z - b.z) <= FLT_MIN;
}

bool is_degenerate(const Corner (&c)[3]) {
  return same_vertex(c[0], c[1]) || same_vertex(c[0], c[2]) || same_vertex(c[1], c[2]);
}

std::uint32_t little_endian_u32(const char* p) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) value = (value << 8) | static_cast<unsigned char>(p[k]);
  return value;
}

float little_endian_float(const char* p) {
  const std::uint32_t bits = little_endian_u32(p);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::string_view trimmed(std::string_view line) {
  while (!line.empty() && is_space(line.front())) line.remove_prefix(1);
  while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
  return line;
}

class StlScanner {
 public:
  StlScanner(const std::string& path, std::string_view bytes, long long max_faces)
      : path_(path), bytes_(bytes), max_faces_(max_faces) {}

  StlScan scan() {
    const std::size_t size = bytes_.size();
    if (size >= 84) {
      const std::uint64_t count = little_endian_u32(bytes_.data() + 80);
      if (84 + 50 * count == size) {
        if (static_cast<long long>(count) > max_faces_)
          fail(more_faces_than_allowed(static_cast<long long>(count), max_faces_));
        return scan_binary(count);
      }
    }
    std::string_view start = trimmed(bytes_.substr(0, 256));
    if (lower_case(start.substr(0, 5)) == "solid") return scan_ascii();
    if (size < 84)
      fail("not an STL file: too short for binary STL (" + std::to_string(size) +
           " bytes) and no ascii 'solid' header");
    const std::uint64_t count = little_endian_u32(bytes_.data() + 80);
    if (static_cast<long long>(count) > max_faces_) fail(more_faces_than_allowed(static_cast<long long>(count), max_faces_));
    fail("binary STL declares " + std::to_string(count) + " triangles (" +
         std::to_string(84 + 50 * count) + " bytes) but the file has " + std::to_string(size) +
         " bytes: truncated or not an STL file");
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw_bad_file(path_, problem); }
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw_bad_file(path_, "line " + std::to_string(line) + ": " + problem);
  }

  StlScan scan_binary(std::uint64_t count) {
    StlScan result;
    result.is_binary = true;
    result.facet_count = static_cast<long long>(count);
    for (std::uint64_t f = 0; f < count; ++f) {
      const char* facet = bytes_.data() + 84 + 50 * f;
      Corner corners[3];
      for (int k = 0; k < 3; ++k) {
        const char* p = facet + 12 + 12 * k;
        corners[k] = {little_endian_float(p), little_endian_float(p + 4),
                      little_endian_float(p + 8)};
        if (!std::isfinite(corners[k].x) || !std::isfinite(corners[k].y) ||
            !std::isfinite(corners[k].z))
          fail("facet " + std::to_string(f) + " has a non-finite coordinate");
      }
      if (is_degenerate(corners)) result.degenerate_facets.push_back(static_cast<long long>(f));
    }
    return result;
  }

  StlScan scan_ascii() {
    StlScan result;
    TextCursor cursor(bytes_);
    std::string_view line;
    int line_number = 0;
    bool seen_solid = false;
    while (cursor.rest_of_line(line)) {
      ++line_number;
      line = trimmed(line);
      if (line.empty()) continue;
      const std::string lower = lower_case(line);
      const bool openmesh_sees_facet = line.find("outer") != std::string_view::npos ||
                                       line.find("OUTER") != std::string_view::npos;
      const bool is_outer_loop =
          lower.rfind("outer", 0) == 0 && trimmed_words(lower) == "outer loop";
      if (openmesh_sees_facet && !is_outer_loop)
        fail(line_number, shown(line) +
                              " contains 'outer', which OpenMesh takes for the start of "
                              "a facet");
      if (is_outer_loop) {
        if (!openmesh_sees_facet)
          fail(line_number,
               "write 'outer loop' in lower or upper case (OpenMesh misses " + shown(line) + ")");
        read_facet(cursor, line_number, result);
        continue;
      }
      const std::string keyword = first_word(lower);
      if (keyword == "solid" && !seen_solid) {
        seen_solid = true;
      } else if (keyword == "facet") {
        if (lower.rfind("facet normal", 0) != 0)
          fail(line_number, "expected 'facet normal NX NY NZ', found " + shown(line));
      } else if (keyword != "endloop" && keyword != "endfacet" && keyword != "endsolid") {
        fail(line_number, "unexpected " + shown(line) + " in an ascii STL");
      }
    }
    return result;
  }

  void read_facet(TextCursor& cursor, int& line_number, StlScan& result) {
    Corner corners[3];
    for (int k = 0; k < 3; ++k) {
      std::string_view line;
      if (!cursor.rest_of_line(line))
        fail("the file ends inside facet " + std::to_string(result.facet_count));
      ++line_number;
      TextCursor words(trimmed(line));
      std::string_view word;
      if (!words.next(word) || lower_case(word) != "vertex")
        fail(line_number, "expected 'vertex X Y Z' (facet " + std::to_string(result.facet_count) +
                              "), found " + shown(line));
      float xyz[3];
      for (float& value : xyz) {
        double parsed = 0.0;
        if (!words.next(word) || !parse_stream_float(word, parsed))
          fail(line_number, "expected 'vertex X Y Z' with three floats, found " + shown(line));
        value = static_cast<float>(parsed);
      }
      if (!words.at_end()) fail(line_number, "expected 'vertex X Y Z', found more: " + shown(line));
      corners[k] = {xyz[0], xyz[1], xyz[2]};
    }
    if (is_degenerate(corners)) result.degenerate_facets.push_back(result.facet_count);
    if (++result.facet_count > max_faces_)
      fail(line_number, "more facets than --max-faces " + std::to_string(max_faces_));
  }

  static std::string first_word(const std::string& line) {
    const std::size_t end = line.find_first_of(" \t\v\f");
    return line.substr(0, end);
  }

  static std::string trimmed_words(const std::string& line) {
    std::string out;
    TextCursor words(line);
    std::string_view word;
    while (words.next(word)) {
      if (!out.empty()) out += ' ';
      out.append(word);
    }
    return out;
  }

  const std::string& path_;
  std::string_view bytes_;
  long long max_faces_;
};

}  // namespace

StlScan scan_stl(const std::string& path, std::string_view bytes, long long max_faces) {
  return StlScanner(path, bytes, max_faces).scan();
}

}  // namespace tessella::internal
