#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/units.h"
#include "io/mesh_file_text.h"
#include "package/internal/json_reader.h"

// The field tables of tessella's own JSON files (rationalization.json, audit.json): each section's
// fields are listed once, as visit(key, member, presence), and FieldWriter and FieldReader both
// walk the list, so that a file is written and read by the same words. A field says whether every
// file has it (required), files written before it was added lack it (optional: the reader keeps
// the default), it is written only when positive (a figure that is 0 when it does not apply), or
// it is derived from the others (written for the reader's benefit, never read back).

namespace tessella::internal {

enum class Presence { required, optional, when_positive };

/// A figure written for readers and computed again on reading (never read back).
struct Derived {
  nlohmann::ordered_json value;
};

/// A figure the loop may not have (NaN), written as null (history entries).
struct NanAsNull {
  double& value;
};
/// A bound that is 0 when there is none, written as null (sweep entries).
struct ZeroAsNull {
  double& value;
};

// --- writing --------------------------------------------------------------------------------

struct FieldWriter {
  using Json = nlohmann::ordered_json;
  Json& object;
  template <class T>
  void operator()(const char* key, const T& value, Presence presence) const {
    if constexpr (std::is_arithmetic_v<T>)
      if (presence == Presence::when_positive && !(value > 0)) return;
    object[key] = value;
  }
  void operator()(const char* key, const LengthUnit& units, Presence) const { object[key] = unit_name(units); }
  void operator()(const char* key, const NanAsNull& value, Presence) const { object[key] = value.value; }
  void operator()(const char* key, const Derived& value, Presence) const { object[key] = value.value; }
  void operator()(const char* key, const ZeroAsNull& value, Presence) const {
    object[key] = value.value > 0 ? Json(value.value) : Json(nullptr);
  }
};

template <class Fields>
nlohmann::ordered_json fields_json(Fields&& visit_fields) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  visit_fields(FieldWriter{j});
  return j;
}

// --- reading --------------------------------------------------------------------------------

struct FieldReader {
  using Json = nlohmann::ordered_json;
  const JsonReader& reader;
  const Json& object;
  std::string where;

  template <class T>
  void operator()(const char* key, T& value, Presence presence) const {
    if (presence != Presence::required && !(object.is_object() && object.contains(key))) return;
    read(key, value);
  }
  void operator()(const char* key, NanAsNull value, Presence) const {
    value.value = reader.real_or_nan(object, key, where);
  }
  void operator()(const char*, const Derived&, Presence) const {}
  void operator()(const char* key, ZeroAsNull value, Presence presence) const {
    if (presence != Presence::required && !(object.is_object() && object.contains(key))) return;
    value.value = reader.at(object, key, where).is_null() ? 0.0 : reader.real(object, key, where);
  }

  void read(const char* key, int& value) const { value = reader.int_value(object, key, where); }
  void read(const char* key, std::int64_t& value) const { value = reader.int64_value(object, key, where); }
  void read(const char* key, double& value) const { value = reader.real(object, key, where); }
  void read(const char* key, bool& value) const { value = reader.flag(object, key, where); }
  void read(const char* key, std::string& value) const { value = reader.text(object, key, where); }
  void read(const char* key, LengthUnit& value) const {
    const std::string units = reader.text(object, key, where);
    try {
      value = parse_length_unit(units);
    } catch (const InvalidInput&) {
      reader.fail("'" + where + key + "' is " + shown(units) + ", expected m, mm, cm, in or ft");
    }
  }
  void read(const char* key, std::vector<std::string>& value) const {
    const Json& list = reader.at(object, key, where);
    if (!list.is_array()) reader.fail("'" + where + key + "' is not an array");
    for (const Json& item : list) {
      if (!item.is_string()) reader.fail("'" + where + key + "' holds a value that is not text");
      value.push_back(item.get<std::string>());
    }
  }
  void read(const char* key, std::array<double, 2>& value) const {
    const Json& pair = reader.at(object, key, where);
    if (!pair.is_array() || pair.size() != 2) reader.fail("'" + where + key + "' is not a pair of numbers");
    for (size_t i = 0; i < 2; ++i) {
      if (!pair[i].is_number() || !std::isfinite(pair[i].get<double>()))
        reader.fail("'" + where + key + "[" + std::to_string(i) + "]' is not a finite number");
      value[i] = pair[i].get<double>();
    }
  }
};

}  // namespace tessella::internal
