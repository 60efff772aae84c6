#include "package/read_pin_file.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>
#include <system_error>

#include "core/errors.h"
#include "io/csv_table.h"
#include "io/mesh_file_text.h"

namespace tessella {

std::vector<int> read_pin_file(const std::string& path, int vertex_count) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw IoError(path + ": pin file does not exist or is not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot read the pin file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path + ": cannot read the pin file");
  internal::check_utf8_text(path, bytes);
  std::string_view text(bytes);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark

  std::vector<int> pins;
  int line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    line = line.substr(0, line.find('#'));
    std::size_t position = 0;
    while (position < line.size()) {
      const auto separates = [](char c) { return c == ',' || internal::is_space(c); };
      while (position < line.size() && separates(line[position])) ++position;
      const std::size_t start = position;
      while (position < line.size() && !separates(line[position])) ++position;
      if (start == position) break;
      const std::string_view token = line.substr(start, position - start);
      const std::string where = path + ": line " + std::to_string(line_number) + ": ";
      const std::string out_of_range = " is out of range (the input has " + std::to_string(vertex_count) + " vertices)";
      long long index = -1;
      if (!internal::parse_integer(token, 0, std::numeric_limits<long long>::max(), index)) {
        const std::string_view digits = token[0] == '+' ? token.substr(1) : token;
        if (!digits.empty() && digits.find_first_not_of("0123456789") == std::string_view::npos)
          throw InvalidInput(where + "vertex " + internal::shown(token) + out_of_range);
        throw InvalidInput(where + internal::shown(token) + " is not a vertex index (0-based integer)");
      }
      if (index >= vertex_count) throw InvalidInput(where + "vertex " + std::to_string(index) + out_of_range);
      pins.push_back(static_cast<int>(index));
    }
  }
  return pins;
}

}  // namespace tessella
