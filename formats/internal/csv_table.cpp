#include "formats/internal/csv_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace tessella::internal {

void CsvTable::fail(const std::string& problem) const { throw InvalidInput(path + ": " + problem); }

void CsvTable::fail_at(size_t row, const std::string& problem) const {
  fail("line " + std::to_string(lines[row]) + ": " + problem);
}

int CsvTable::find_column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

int CsvTable::column(const std::string& name) const {
  const int index = find_column(name);
  if (index < 0) fail("missing column " + name);
  return index;
}

double CsvTable::real(size_t row, int col) const {
  const std::string& field = rows[row][col];
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
    fail_at(row, "column " + header[col] + " is not a finite number ('" + field + "')");
  return value;
}

long CsvTable::integer(size_t row, int col) const {
  const std::string& field = rows[row][col];
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(field.c_str(), &end, 10);
  if (field.empty() || *end != '\0' || errno == ERANGE)
    fail_at(row, "column " + header[col] + " is not an integer ('" + field + "')");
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
  if (field != "0" && field != "1") fail_at(row, "column " + name + " is '" + field + "', expected 0 or 1");
  return field == "1";
}

CsvTable read_csv_table(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InvalidInput(path.string() + ": missing");
  std::ifstream in(path, std::ios::binary);
  CsvTable table;
  table.path = path.string();
  if (!in) throw IoError(table.path + ": cannot open for reading");
  std::string line;
  int line_number = 0;
  bool has_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream split(line);
    while (std::getline(split, field, ',')) fields.push_back(field);
    if (line.back() == ',') fields.emplace_back();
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
    if (table.header[c] != columns[c])
      table.fail("column " + std::to_string(c + 1) + " is '" + table.header[c] + "', expected '" + columns[c] + "'");
  }
}

}  // namespace tessella::internal
