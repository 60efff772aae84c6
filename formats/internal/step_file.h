#pragma once
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace tessella::internal {

/// An entity instance name: `#id` in the DATA section (0: none yet).
struct StepRef {
  long id = 0;
};

/// ISO 10303-21 string literal: quotes doubled, backslashes doubled, everything outside printable
/// ASCII as \X2\…\X0\ (UTF-16 code units of the Basic Multilingual Plane) or \X4\…\X0\ (above
/// it). `text` is UTF-8; a byte that is not part of valid UTF-8 is written as U+FFFD.
std::string step_string(std::string_view text);

/// ISO 10303-21 real: the shortest text that reads back as the same double (std::to_chars),
/// always with a decimal point and an upper-case exponent ("1.", "0.25", "1.E-07"); −0 as "0.".
/// Throws InvalidInput when `value` is not finite (STEP has no NaN or infinity).
std::string step_real(double value);

/// An IFC GloballyUniqueId: 128 bits of SHA-256(`key`) in IFC's base-64 (`0-9A-Za-z_$`), 22
/// characters, the first of which carries the top 2 bits (0–3). The same key gives the same id.
std::string ifc_global_id(std::string_view key);

/// Writes the DATA lines of an exchange structure: `#n=NAME(attributes);`, numbered from 1 in
/// the order written, buffered and streamed to `out`. Each entity is started with the count of
/// attributes the schema gives it and ended with end(), which throws std::logic_error when the
/// count written differs: a wrong line cannot leave the writer. Lists nest with begin_list().
class StepFile {
 public:
  explicit StepFile(std::ostream& out) : out_(out) {}
  ~StepFile() = default;
  StepFile(const StepFile&) = delete;
  StepFile& operator=(const StepFile&) = delete;

  /// Writes raw text (the header section) straight through.
  void raw(std::string_view text);

  StepFile& begin(std::string_view entity, int attribute_count);
  StepRef end();

  StepFile& unset();              ///< $
  StepFile& unset(int count);     ///< count optional attributes in a row left $ (IFC has many)
  StepFile& derived();            ///< *: only where the schema redeclares the attribute DERIVE
  StepFile& ref(StepRef target);  ///< #n, or $ when target.id == 0
  StepFile& string(std::string_view text);
  StepFile& real(double value);
  StepFile& integer(long long value);
  StepFile& enumeration(std::string_view name);  ///< .NAME.
  StepFile& boolean(bool value);                 ///< .T. / .F.
  /// A typed value of a SELECT (`IFCLABEL('x')`, `IFCLENGTHMEASURE(0.5)`).
  StepFile& typed_string(std::string_view type, std::string_view text);
  StepFile& typed_real(std::string_view type, double value);
  StepFile& typed_integer(std::string_view type, long long value);
  StepFile& typed_boolean(std::string_view type, bool value);

  StepFile& begin_list();
  StepFile& end_list();
  StepFile& refs(const std::vector<StepRef>& targets);
  StepFile& reals(const std::vector<double>& values);

  /// The entity text written since begin(), for sharing identical instances (see properties).
  std::string_view pending() const { return std::string_view(buffer_).substr(entity_start_); }
  /// Drops the entity begun last instead of ending it.
  void discard();

  /// Writes what is buffered; call once after the last line.
  void flush();

 private:
  void separate();
  void put(std::string_view text) { buffer_.append(text); }
  StepFile& typed(std::string_view type, std::string_view value);  ///< TYPE(value)

  std::ostream& out_;
  std::string buffer_;
  long next_id_ = 1;
  std::size_t entity_start_ = 0;
  int expected_ = 0;
  int written_ = 0;          // top-level attributes of the open entity
  std::vector<bool> first_;  // per open list level (level 0: the attribute list)
  std::string entity_;
};

}  // namespace tessella::internal
