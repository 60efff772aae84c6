#pragma once
#include <cstddef>
#include <string>
#include <string_view>

// Helpers shared by the mesh readers: one-line error messages and a tokenizer whose notion of a
// token is exactly that of `std::istream >> std::string`, so a pre-scan sees a text file the way
// OpenMesh's stream-based readers will.
namespace tessella::internal {

/// Throws InvalidInput "PATH: problem" (newlines in `problem` become "; ").
[[noreturn]] void throw_bad_file(const std::string& path, const std::string& problem);
/// Throws IoError "PATH: problem".
[[noreturn]] void throw_io_error(const std::string& path, const std::string& problem);

/// A library's message (tinygltf, nlohmann::json) made one line of at most 160 characters.
std::string one_line_excerpt(const std::string& text);

/// A token quoted for a message: at most 24 characters, control and non-ASCII bytes escaped.
std::string shown(std::string_view token);

/// The --max-faces refusal of a header count, worded like validate_mesh's: "declares N faces, more
/// than --max-faces M" (readers that count as they go say "line L: more faces than --max-faces M").
inline std::string more_faces_than_allowed(long long faces, long long max_faces) {
  return "declares " + std::to_string(faces) + " faces, more than --max-faces " + std::to_string(max_faces);
}

/// Whitespace as `std::isspace` in the C locale.
inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

/// Walks a text as `std::istream >>` does (tokens separated by any whitespace) and as
/// `std::getline` does (rest of the current line), counting lines for messages.
class TextCursor {
 public:
  explicit TextCursor(std::string_view text, std::size_t offset = 0, int line = 1);
  /// The next token; false at the end of the text.
  bool next(std::string_view& token);
  /// The rest of the current line without its newline, consuming the newline (std::getline).
  /// False when the text has ended (nothing left, not even an empty line).
  bool rest_of_line(std::string_view& rest);
  /// True when only whitespace remains before the next newline (or the end).
  bool line_is_done() const;
  /// True when only whitespace remains.
  bool at_end() const;
  std::size_t position() const { return position_; }
  /// The line of the last token returned (1-based).
  int line() const { return token_line_; }
  /// The line the cursor is on now.
  int current_line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t position_;
  int line_;
  int token_line_;
};

/// What `std::istream >> float` accepts as a whole token: [+-] digits [. digits] [e [+-] digits],
/// no "nan", "inf" or hex. Overflow beyond FLT_MAX is rejected (the stream would fail); underflow
/// is accepted (the stream yields 0 or a denormal). Returns the value read as a double.
bool parse_stream_float(std::string_view token, double& value);

/// The same grammar read as a double (correctly rounded); overflow beyond DBL_MAX is rejected,
/// underflow gives 0.
bool parse_decimal_double(std::string_view token, double& value);

/// A decimal integer token ([+-] digits) within [min_value, max_value].
bool parse_integer(std::string_view token, long long min_value, long long max_value,
                   long long& value);

/// Lower-case copy (ASCII).
std::string lower_case(std::string_view text);

}  // namespace tessella::internal
