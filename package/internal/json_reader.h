#pragma once
#include <climits>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/csv_table.h"
#include "io/mesh_file_text.h"
#include "package/internal/strict_json.h"

namespace tessella::internal {

/// Typed lookups in one of tessella's own JSON files: every failure throws InvalidInput
/// "PATH: problem" naming the key with its section (`where`, e.g. "status.").
struct JsonReader {
  using Json = nlohmann::ordered_json;
  std::string path;

  [[noreturn]] void fail(const std::string& problem) const { throw InvalidInput(path + ": " + problem); }
  /// The file at `path`, parsed: IoError when it cannot be read, InvalidInput when it is not UTF-8
  /// text, not JSON (the parser's message cut to one line) or repeats a key (parse_json_strictly).
  Json parse_file() const {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot open for reading");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw IoError(path + ": read error");
    check_utf8_text(path, bytes);
    return parse_json_strictly(bytes, path);
  }
  const Json& at(const Json& object, const std::string& key, const std::string& where) const {
    if (!object.is_object() || !object.contains(key)) fail("missing '" + where + key + "'");
    return object.at(key);
  }
  double real(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail("'" + where + key + "' is not a finite number");
    return value.get<double>();
  }
  double real_or_nan(const Json& object, const std::string& key, const std::string& where) const {
    if (at(object, key, where).is_null()) return std::nan("");
    return real(object, key, where);
  }
  int int_value(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_number_integer() || (value.is_number_unsigned() && value.get<std::uint64_t>() > INT_MAX) ||
        (!value.is_number_unsigned() && (value.get<std::int64_t>() < INT_MIN || value.get<std::int64_t>() > INT_MAX)))
      fail("'" + where + key + "' is not an integer within ±2147483647");
    return static_cast<int>(value.get<std::int64_t>());
  }
  std::int64_t int64_value(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_number_integer() || (value.is_number_unsigned() && value.get<std::uint64_t>() > INT64_MAX))
      fail("'" + where + key + "' is not a whole number within ±9223372036854775807");
    return value.get<std::int64_t>();
  }
  std::string text(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_string()) fail("'" + where + key + "' is not a string");
    return value.get<std::string>();
  }
  bool flag(const Json& object, const std::string& key, const std::string& where) const {
    const Json& value = at(object, key, where);
    if (!value.is_boolean()) fail("'" + where + key + "' is not true or false");
    return value.get<bool>();
  }
};

}  // namespace tessella::internal
