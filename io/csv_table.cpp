#include "io/csv_table.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string_view>

#include "core/errors.h"
#include "io/mesh_file_text.h"

namespace tessella::internal {

void CsvTable::fail(const std::string& problem) const { throw InvalidInput(path + ": " + problem); }

void CsvTable::fail_at(size_t row, const std::string& problem) const {
  fail("line " + std::to_string(lines[row]) + ": " + problem);
}

std::string units_header(const std::vector<UnitColumn>& columns, LengthUnit units) {
  const std::string length = unit_name(units);
  std::string line;
  for (const UnitColumn& c : columns) {
    line += (line.empty() ? "" : ",") + std::string(c.name);
    if (c.unit == ColumnUnit::length) line += "_" + length;
    if (c.unit == ColumnUnit::area) line += "_" + length + "2";
    if (c.unit == ColumnUnit::angle) line += "_deg";
  }
  return line;
}

std::string bare_column_name(const std::string& header) {
  for (const char* unit : {"m", "mm", "cm", "in", "ft", "m2", "mm2", "cm2", "in2", "ft2", "deg"}) {
    const std::string suffix = std::string("_") + unit;
    if (header.size() > suffix.size() && header.compare(header.size() - suffix.size(), suffix.size(), suffix) == 0)
      return header.substr(0, header.size() - suffix.size());
  }
  return header;
}

int CsvTable::find_column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it != header.end()) return static_cast<int>(it - header.begin());
  for (size_t c = 0; c < header.size(); ++c)
    if (bare_column_name(header[c]) == name) return static_cast<int>(c);
  return -1;
}

int CsvTable::column(const std::string& name) const {
  const int index = find_column(name);
  if (index < 0) fail("missing column " + name);
  return index;
}

// Numbers are read as strictly as tessella writes them: decimal, no sign but '-', no space, no
// hex float — what strtod would also take (" 0x1.8p1") could hide an edit from the audit.
double CsvTable::real(size_t row, int col) const {
  const std::string& field = rows[row][col];
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || error != std::errc() || end != field.data() + field.size() || !std::isfinite(value))
    fail_at(row, "column " + header[col] + " is not a finite number (" + shown(field) + ")");
  return value;
}

long CsvTable::integer(size_t row, int col) const {
  const std::string& field = rows[row][col];
  long value = 0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || error != std::errc() || end != field.data() + field.size())
    fail_at(row, "column " + header[col] + " is not an integer (" + shown(field) + ")");
  return value;
}

long CsvTable::integer(size_t row, const std::string& name, long lo, long hi) const {
  const long value = integer(row, column(name));
  if (value < lo || value > hi)
    fail_at(row, "column " + name + " = " + std::to_string(value) + " is out of range " + std::to_string(lo) + "…" +
                     std::to_string(hi));
  return value;
}

bool CsvTable::flag(size_t row, const std::string& name) const {
  const std::string& field = text(row, name);
  if (field != "0" && field != "1") fail_at(row, "column " + name + " is " + shown(field) + ", expected 0 or 1");
  return field == "1";
}

void check_utf8_text(const std::string& path, std::string_view bytes) {
  const bool utf16_mark = bytes.size() >= 2 && ((bytes[0] == '\xFF' && bytes[1] == '\xFE') ||
                                                (bytes[0] == '\xFE' && bytes[1] == '\xFF'));
  const std::size_t nul = bytes.find('\0');
  if (!utf16_mark && nul == std::string_view::npos) return;
  // Without a byte-order mark, UTF-16 shows as NUL bytes between the (ASCII) characters.
  std::size_t even_nul = 0, odd_nul = 0;
  const std::size_t pairs = std::min<std::size_t>(bytes.size(), 64) / 2;
  for (std::size_t i = 0; i < 2 * pairs; ++i)
    if (bytes[i] == '\0') ++(i % 2 ? odd_nul : even_nul);
  const bool utf16 =
      utf16_mark || (pairs >= 2 && ((odd_nul == pairs && even_nul == 0) || (even_nul == pairs && odd_nul == 0)));
  if (utf16) throw InvalidInput(path + ": is UTF-16 text; save it as UTF-8");
  throw InvalidInput(path + ": contains a NUL byte at offset " + std::to_string(nul) + ": binary data, not text");
}

CsvTable read_csv_table(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InvalidInput(path.string() + ": missing");
  std::ifstream in(path, std::ios::binary);
  CsvTable table;
  table.path = path.string();
  if (!in) throw IoError(table.path + ": cannot open for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(table.path + ": read error");
  check_utf8_text(table.path, bytes);
  // A UTF-8 byte-order mark (spreadsheets write one with "CSV UTF-8") is not part of the header.
  std::string_view text(bytes);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  int line_number = 0;
  bool has_header = false;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    std::vector<std::string> fields;
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      fields.emplace_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (!has_header) {
      table.header = std::move(fields);
      has_header = true;
      continue;
    }
    if (fields.size() != table.header.size())
      table.fail("line " + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                 " fields, the header has " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(fields));
    table.lines.push_back(line_number);
  }
  if (!has_header) table.fail("empty file (no header row)");
  return table;
}

void require_leading_columns(const CsvTable& table, const std::vector<const char*>& columns) {
  for (size_t c = 0; c < columns.size(); ++c) {
    if (c >= table.header.size()) table.fail(std::string("missing column ") + columns[c]);
    if (table.header[c] != columns[c] && bare_column_name(table.header[c]) != columns[c])
      table.fail("column " + std::to_string(c + 1) + " is " + shown(table.header[c]) + ", expected '" + columns[c] + "'");
  }
}

}  // namespace tessella::internal
