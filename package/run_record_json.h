#pragma once
#include <optional>
#include <string>
#include <vector>

#include "fabricate/run_record.h"

namespace tessella {

/// One entry of rationalization.json's "types": the run's type in types.csv order, for a reader
/// to check against types.csv (only x1 and, when present, type_id are read back).
struct RecordedType {
  std::optional<std::string> type_id;
  double x1 = 0.0, x2 = 0.0, y2 = 0.0;
};

/// rationalization.json (docs/architecture.md) for `record` and the run's `types`: the keys in
/// their fixed order, numbers as nlohmann writes them, two-space indent and a final newline.
/// Throws InvalidInput "PATH: …" (`path` names the file) when record.options_json is not a JSON object.
std::string rationalization_json_text(const RunRecord& record, const std::vector<RecordedType>& types,
                                      const std::string& path);

struct ReadRationalization {
  RunRecord record;                 ///< without vertex_surface_dev (surface_dev.csv holds it)
  std::vector<RecordedType> types;
};

/// Reads and checks rationalization.json: every key the record needs, each of the right type and
/// range; keys later versions added may be missing (older folders), as the field table says.
/// Throws InvalidInput "PATH: problem" naming the key, IoError when it cannot be read.
ReadRationalization read_rationalization_json(const std::string& path);

}  // namespace tessella
