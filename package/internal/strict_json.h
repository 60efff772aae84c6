#pragma once
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/mesh_file_text.h"

namespace tessella::internal {

/// `bytes` of tessella's own JSON file `path`, parsed as strictly as tessella writes them: a key
/// that appears twice in one object is refused (a lenient parser keeps the last, so a tampered
/// file could carry two values and show either), as is anything that is not JSON. Throws
/// InvalidInput "PATH: problem" on one line.
inline nlohmann::ordered_json parse_json_strictly(const std::string& bytes, const std::string& path) {
  using Json = nlohmann::ordered_json;
  std::vector<std::set<std::string>> keys_of_open_objects;
  std::string duplicate;
  const Json::parser_callback_t track_keys = [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys_of_open_objects.emplace_back();
    if (event == Json::parse_event_t::object_end && !keys_of_open_objects.empty()) keys_of_open_objects.pop_back();
    if (event == Json::parse_event_t::key && !keys_of_open_objects.empty() && duplicate.empty() &&
        !keys_of_open_objects.back().insert(parsed.get<std::string>()).second)
      duplicate = parsed.get<std::string>();
    return true;
  };
  Json json;
  try {
    json = Json::parse(bytes, track_keys);
  } catch (const Json::exception& error) {
    // nlohmann quotes the token it stopped at, which may be a million digits long.
    throw InvalidInput(path + ": not valid JSON: " + one_line_excerpt(error.what()));
  }
  if (!duplicate.empty())
    throw InvalidInput(path + ": the key '" + one_line_excerpt(duplicate) + "' appears twice in one object");
  return json;
}

}  // namespace tessella::internal
