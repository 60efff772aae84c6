#pragma once
#include <optional>
#include <string>

#include "core/units.h"
#include "fabricate/package.h"

namespace tessella {

/// audit.json (docs/architecture.md §5.7) for `audit` in model units `units`, by one field table
/// that read_audit_json reads back; `layout_note` (a remeshed run's) comes first when given.
/// `indent` < 0 writes one line (`tessella audit --json`), else that indent and a final newline.
std::string audit_json_text(const AuditSummary& audit, LengthUnit units, const std::optional<std::string>& layout_note,
                            int indent);

/// Reads and checks audit.json: every figure of the table, of its type. Packages written before
/// the repeat figures (issue 27) lack them: `repeat_fallback` stands in (panels.csv's types).
/// Throws InvalidInput "PATH: problem" naming the key, IoError when it cannot be read.
AuditSummary read_audit_json(const std::string& path, const RepeatShare& repeat_fallback);

}  // namespace tessella
