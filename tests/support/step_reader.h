#pragma once
#include <map>
#include <string>
#include <vector>

namespace tessella::testing {

/// One parameter of an ISO 10303-21 entity instance, as written.
struct StepValue {
  enum class Kind { unset, derived, ref, string, enumeration, integer, real, list, typed };
  Kind kind = Kind::unset;
  std::string text;  ///< string: decoded to UTF-8; enumeration: without dots; typed: the type name;
                     ///< integer, real: the token as written
  long ref = 0;      ///< Kind::ref
  std::vector<StepValue> items;  ///< list elements; typed: its one value
};

struct StepEntity {
  long id = 0;
  std::string name;  ///< upper case, as written
  std::vector<StepValue> attributes;
  int line = 0;
};

/// A strict reading of an exchange structure (ISO 10303-21:2016 §5–§6, the subset IFC files
/// use): header and DATA section, entity instances `#n=NAME(…);`, strings with only printable
/// ASCII, '' and \\ and \X2\ / \X4\ escapes, reals with a decimal point. Anything else is an
/// error naming the line. No schema knowledge: attribute counts and kinds are the caller's.
struct StepFileContent {
  std::vector<std::string> header_lines;  ///< FILE_DESCRIPTION(…); etc., whitespace kept
  std::map<long, StepEntity> entities;
  std::vector<std::string> errors;
};

StepFileContent read_step_file(const std::string& text);

}  // namespace tessella::testing
