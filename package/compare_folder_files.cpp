#include "package/compare_folder_files.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::optional<std::string> read_bytes(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(path, error))) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Field text in messages is kept short: a tampered field may be megabytes long.
std::string shown(const std::string& text) { return text.size() <= 40 ? text : text.substr(0, 37) + "..."; }

// Collects the lines of one file, up to the limit.
class Differences {
 public:
  Differences(std::string file, int limit) : file_(std::move(file)), limit_(limit) {}
  void add(const std::string& where, const std::string& what) {
    if (count_++ < limit_) lines_.push_back(file_ + where + ": " + what);
  }
  std::vector<std::string> take() {
    if (count_ > limit_) lines_.push_back(file_ + ": … and " + std::to_string(count_ - limit_) + " more differences");
    return std::move(lines_);
  }

 private:
  std::string file_;
  int limit_ = 0, count_ = 0;
  std::vector<std::string> lines_;
};

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

// An absolute tolerance, never one relative to the value: a coordinate in a national grid
// (northing 5.4e6 m) must still show a 0.1 mm move. The few units in the last place allow only for
// how finely the larger value can be written at all.
bool numbers_agree(double a, double b, double tolerance) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (!std::isfinite(a) || !std::isfinite(b)) return a == b;
  const double larger = std::max(std::abs(a), std::abs(b));
  const double ulp = std::nextafter(larger, std::numeric_limits<double>::infinity()) - larger;
  return std::abs(a - b) <= tolerance + 8.0 * ulp;
}

bool fields_agree(const std::string& a, const std::string& b, double tolerance) {
  if (a == b) return true;
  const std::optional<double> x = number(a), y = number(b);
  return x && y && numbers_agree(*x, *y, tolerance);
}

struct CsvText {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< 1-based line of each row
};

// One line's fields, RFC 4180 quoting undone: cutting/plan.csv quotes its layout text, which holds
// commas ("…at 0.0,0.0").
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

CsvText split_csv(const std::string& bytes) {
  CsvText table;
  std::istringstream in(bytes);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields = split_csv_line(line);
    if (table.header.empty()) {
      table.header = std::move(fields);
    } else {
      table.rows.push_back(std::move(fields));
      table.lines.push_back(number);
    }
  }
  return table;
}

void compare_csv_row(Differences& d, const std::string& where, const std::vector<std::string>& header,
                     const std::vector<std::string>& stored, const std::vector<std::string>& recomputed,
                     double tolerance) {
  if (stored.size() != recomputed.size() || stored.size() != header.size()) {
    d.add(where, std::to_string(stored.size()) + " fields, recomputed " + std::to_string(recomputed.size()));
    return;
  }
  for (size_t c = 0; c < stored.size(); ++c)
    if (!fields_agree(stored[c], recomputed[c], tolerance))
      d.add(where + " " + header[c], "stored " + shown(stored[c]) + ", recomputed " + shown(recomputed[c]));
}

// A row's key: its first `width` fields, joined by '/' ("T01/2").
std::string row_key(const std::vector<std::string>& row, size_t width) {
  std::string key;
  for (size_t c = 0; c < width && c < row.size(); ++c) key += (c ? "/" : "") + row[c];
  return key;
}

// How many leading columns make a key of the rebuilt table: 1 for an ID or index column, 2 for
// cutting/plan.csv (sheet and type); 0 when no leading columns are unique.
size_t key_width(const CsvText& table) {
  for (size_t width = 1; width <= table.header.size(); ++width) {
    std::set<std::string> keys;
    bool unique = true;
    for (const auto& row : table.rows) unique = unique && row.size() >= width && keys.insert(row_key(row, width)).second;
    if (unique) return width;
  }
  return 0;
}

// Rows are matched by their key (the leading columns that are unique in the rebuilt table), so
// that a deleted or duplicated row is named as such instead of shifting every row after it.
void compare_csv(Differences& d, const std::string& stored_bytes, const std::string& recomputed_bytes, double tolerance) {
  const CsvText s = split_csv(stored_bytes), r = split_csv(recomputed_bytes);
  if (s.header != r.header) {
    d.add("", "the header differs from the recomputed one");
    return;
  }
  if (s.rows.size() != r.rows.size())
    d.add("", std::to_string(s.rows.size()) + " rows, recomputed " + std::to_string(r.rows.size()));
  const size_t width = std::max<size_t>(1, key_width(r));
  std::map<std::string, size_t> recomputed_row;
  for (size_t i = 0; i < r.rows.size(); ++i) recomputed_row.emplace(row_key(r.rows[i], width), i);
  std::map<std::string, size_t> seen;
  size_t previous = 0;
  bool in_order = true;
  for (size_t i = 0; i < s.rows.size(); ++i) {
    const std::string key = row_key(s.rows[i], width);
    const std::string where = " line " + std::to_string(s.lines[i]) + " (" + shown(key) + ")";
    const auto match = recomputed_row.find(key);
    if (match == recomputed_row.end()) {
      d.add(where, "a row the recomputed file does not have");
      continue;
    }
    if (!seen.emplace(key, i).second) {
      d.add(where, "the row appears twice (first at line " + std::to_string(s.lines[seen[key]]) + ")");
      continue;
    }
    if (match->second < previous && in_order) {
      d.add(where, "the row is out of order");
      in_order = false;
    }
    previous = match->second;
    compare_csv_row(d, where, s.header, s.rows[i], r.rows[match->second], tolerance);
  }
  for (size_t i = 0; i < r.rows.size(); ++i)
    if (const std::string key = row_key(r.rows[i], width); !seen.count(key))
      d.add(" row " + shown(key), "missing (the recomputed file has it at line " + std::to_string(r.lines[i]) + ")");
}

std::string json_text(const Json& value) { return shown(value.dump()); }

void compare_json(Differences& d, const std::string& at, const Json& s, const Json& r, double tolerance) {
  const std::string where = at.empty() ? std::string() : " " + at;
  if (s.is_number() && r.is_number()) {
    if (!numbers_agree(s.get<double>(), r.get<double>(), tolerance))
      d.add(where, "stored " + json_text(s) + ", recomputed " + json_text(r));
    return;
  }
  if (s.type() != r.type()) {
    d.add(where, "stored " + json_text(s) + ", recomputed " + json_text(r));
    return;
  }
  if (s.is_object()) {
    for (const auto& [key, value] : r.items()) {
      const std::string path = at.empty() ? key : at + "." + key;
      if (!s.contains(key))
        d.add(" " + path, "missing");
      else
        compare_json(d, path, s[key], value, tolerance);
    }
    for (const auto& [key, value] : s.items())
      if (!r.contains(key)) d.add(" " + (at.empty() ? key : at + "." + key), "a key the recomputed file does not have");
  } else if (s.is_array()) {
    if (s.size() != r.size())
      d.add(where, std::to_string(s.size()) + " entries, recomputed " + std::to_string(r.size()));
    for (size_t i = 0; i < std::min(s.size(), r.size()); ++i)
      compare_json(d, at + "[" + std::to_string(i) + "]", s[i], r[i], tolerance);
  } else if (s != r) {
    d.add(where, "stored " + json_text(s) + ", recomputed " + json_text(r));
  }
}

void compare_bytes(Differences& d, const std::string& s, const std::string& r) {
  const auto mismatch = std::mismatch(s.begin(), s.end(), r.begin(), r.end());
  d.add("", "differs from the recomputed file (stored " + std::to_string(s.size()) + " bytes, recomputed " +
                std::to_string(r.size()) + "; first difference at byte " +
                std::to_string(mismatch.first - s.begin()) + ")");
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<std::string> compare_folder_files(const fs::path& stored, const fs::path& recomputed,
                                              const std::vector<std::string>& files,
                                              const FolderComparisonOptions& options) {
  std::vector<std::string> lines;
  for (const std::string& file : files) {
    const std::optional<std::string> r = read_bytes(recomputed / file);
    if (!r) throw IoError((recomputed / file).string() + ": cannot read the recomputed file");
    const std::optional<std::string> s = read_bytes(stored / file);
    Differences d(file, options.max_differences_per_file);
    if (!s) {
      d.add("", "missing");
    } else if (*s != *r) {
      if (ends_with(file, ".csv")) {
        compare_csv(d, *s, *r, options.absolute_tolerance);
      } else if (ends_with(file, ".json")) {
        const Json sj = Json::parse(*s, nullptr, false), rj = Json::parse(*r, nullptr, false);
        if (sj.is_discarded())
          d.add("", "not valid JSON");
        else
          compare_json(d, "", sj, rj, options.absolute_tolerance);
      } else {
        compare_bytes(d, *s, *r);
      }
    }
    for (std::string& line : d.take()) lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace tessella
