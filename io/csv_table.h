#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/units.h"

namespace tessella::internal {

/// A CSV file of plain fields (no quoting: no field tessella writes holds a comma or a quote), as
/// read back from run and package folders. Every accessor throws InvalidInput "PATH: line N: …"
/// naming the file, line and column of a bad field.
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< 1-based file line of each row

  [[noreturn]] void fail(const std::string& problem) const;
  [[noreturn]] void fail_at(size_t row, const std::string& problem) const;

  /// Index of a column, or −1 when absent: the header `name` itself, else one that is `name` with a
  /// unit suffix (bare_column_name).
  int find_column(const std::string& name) const;
  /// Index of a column; throws "missing column NAME" when absent.
  int column(const std::string& name) const;

  const std::string& text(size_t row, const std::string& name) const { return rows[row][column(name)]; }
  double real(size_t row, int col) const;
  double real(size_t row, const std::string& name) const { return real(row, column(name)); }
  long integer(size_t row, int col) const;
  long integer(size_t row, const std::string& name, long lo, long hi) const;
  bool flag(size_t row, const std::string& name) const;
};

/// The unit policy of every CSV tessella writes (docs/architecture.md §4.1): a column holding a quantity names
/// its unit as a suffix — lengths `_<unit>` in the model's length unit (`x0_m`, `length_mm`), areas
/// `_<unit>2` (`area_m2`), angles `_deg`; IDs, counts, indices, flags and unit vectors (normals,
/// quaternions) have none. Readers match a column by its bare name with or without the suffix
/// (CsvTable::find_column), so folders written before the policy still read.
enum class ColumnUnit { none, length, area, angle };
struct UnitColumn {
  const char* name;
  ColumnUnit unit = ColumnUnit::none;
};
/// The header line (no newline) of `columns` with their unit suffixes for model unit `units`.
std::string units_header(const std::vector<UnitColumn>& columns, LengthUnit units);
/// `header` without a unit suffix of the policy ("x0_mm" → "x0", "a0_deg" → "a0"); others as they are.
std::string bare_column_name(const std::string& header);

/// Reads a CSV file: the first non-empty line is the header, every row must have as many fields; a
/// UTF-8 byte-order mark is skipped. Throws InvalidInput for a missing file, an empty one, UTF-16
/// or binary content (check_utf8_text) or a row of the wrong width; IoError when the file cannot
/// be opened. Field text in messages is cut short (internal::shown).
CsvTable read_csv_table(const std::filesystem::path& path);

/// Throws InvalidInput "PATH: is UTF-16 text; save it as UTF-8" for a UTF-16 byte-order mark or
/// NUL bytes between ASCII characters, and "PATH: contains a NUL byte…" for other binary data.
void check_utf8_text(const std::string& path, std::string_view bytes);

/// Throws unless the header starts with these columns (unit suffixes allowed), in this order.
void require_leading_columns(const CsvTable& table, const std::vector<const char*>& columns);

}  // namespace tessella::internal
