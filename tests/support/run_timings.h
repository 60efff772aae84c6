#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace tessella::testing {

/// Removes every key that names seconds (seconds, seconds_total, remesh_seconds …) from a run
/// folder's rationalization.json, at any depth: the wall-clock timings are all that may differ
/// between two runs of the same input and options.
template <class Json>
void erase_timings(Json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      if (it.key().find("seconds") != std::string::npos) {
        it = j.erase(it);
      } else {
        erase_timings(*it);
        ++it;
      }
    }
  } else if (j.is_array()) {
    for (auto& element : j) erase_timings(element);
  }
}

}  // namespace tessella::testing
