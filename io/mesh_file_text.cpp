#include "io/mesh_file_text.h"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>

#include "core/errors.h"

namespace tessella::internal {

namespace {

std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\r') continue;
    if (c == '\n') {
      if (i + 1 < text.size()) out += "; ";
      continue;
    }
    out += c;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

// The parts of a decimal number token: sign, mantissa digits around an optional point, exponent.
struct DecimalParts {
  std::string_view without_plus;  ///< the token without a leading '+', for std::from_chars
  long long magnitude = 0;        ///< decimal exponent of the first significant digit
  bool is_zero = true;
};

bool split_decimal(std::string_view token, DecimalParts& parts) {
  std::size_t i = 0;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) ++i;
  parts.without_plus = token[0] == '+' ? token.substr(1) : token;
  if (!token.empty() && token[0] == '+' && token.size() > 1 && token[1] == '-') return false;
  std::size_t integer_digits = 0, fraction_digits = 0;
  long long first_significant = 0;  // position relative to the point, as a power of ten
  bool seen_significant = false;
  while (i < token.size() && token[i] >= '0' && token[i] <= '9') {
    if (!seen_significant && token[i] != '0') seen_significant = true;
    if (seen_significant) ++first_significant;
    ++integer_digits;
    ++i;
  }
  if (i < token.size() && token[i] == '.') {
    ++i;
    long long leading_zeros = 0;
    while (i < token.size() && token[i] >= '0' && token[i] <= '9') {
      if (!seen_significant) {
        if (token[i] != '0') {
          seen_significant = true;
          first_significant = -leading_zeros;
        } else {
          ++leading_zeros;
        }
      }
      ++fraction_digits;
      ++i;
    }
  }
  if (integer_digits + fraction_digits == 0) return false;
  long long exponent = 0;
  if (i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) negative = token[i++] == '-';
    std::size_t exponent_digits = 0;
    while (i < token.size() && token[i] >= '0' && token[i] <= '9') {
      if (exponent < 1'000'000'000LL) exponent = exponent * 10 + (token[i] - '0');  // saturates
      ++exponent_digits;
      ++i;
    }
    if (exponent_digits == 0) return false;
    if (negative) exponent = -exponent;
  }
  if (i != token.size()) return false;
  parts.is_zero = !seen_significant;
  parts.magnitude = first_significant + exponent;
  return true;
}

}  // namespace

void throw_bad_file(const std::string& path, const std::string& problem) {
  throw InvalidInput(path + ": " + one_line(problem));
}

void throw_io_error(const std::string& path, const std::string& problem) {
  throw IoError(path + ": " + one_line(problem));
}

std::string one_line_excerpt(const std::string& text) {
  constexpr std::size_t kMaxExcerpt = 160;
  std::string line = one_line(text);
  if (line.size() > kMaxExcerpt) line = line.substr(0, kMaxExcerpt) + "...";
  return line;
}

std::string shown(std::string_view token) {
  constexpr std::size_t kMaxShown = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c >= 0x7f || c == '\'' || c == '\\') {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (token.size() > kMaxShown) out += "...";
  out += "'";
  if (token.size() > kMaxShown) out += " (" + std::to_string(token.size()) + " characters)";
  return out;
}

TextCursor::TextCursor(std::string_view text, std::size_t offset, int line)
    : text_(text), position_(offset), line_(line), token_line_(line) {}

bool TextCursor::next(std::string_view& token) {
  while (position_ < text_.size() && is_space(text_[position_])) {
    if (text_[position_] == '\n') ++line_;
    ++position_;
  }
  if (position_ >= text_.size()) return false;
  const std::size_t start = position_;
  while (position_ < text_.size() && !is_space(text_[position_])) ++position_;
  token = text_.substr(start, position_ - start);
  token_line_ = line_;
  return true;
}

bool TextCursor::rest_of_line(std::string_view& rest) {
  if (position_ >= text_.size()) return false;
  const std::size_t newline = text_.find('\n', position_);
  if (newline == std::string_view::npos) {
    rest = text_.substr(position_);
    position_ = text_.size();
  } else {
    rest = text_.substr(position_, newline - position_);
    position_ = newline + 1;
    ++line_;
  }
  return true;
}

bool TextCursor::line_is_done() const {
  for (std::size_t i = position_; i < text_.size() && text_[i] != '\n'; ++i)
    if (!is_space(text_[i])) return false;
  return true;
}

bool TextCursor::at_end() const {
  for (std::size_t i = position_; i < text_.size(); ++i)
    if (!is_space(text_[i])) return false;
  return true;
}

namespace {

// A decimal parsed at the precision `Real` (float for the ifstream-like reading, double for our
// own files), widened into `value`: an overflow is refused, an underflow reads as 0 (as a stream
// would yield 0 or a denormal).
template <class Real>
bool parse_decimal_as(std::string_view token, double& value) {
  DecimalParts parts;
  if (token.empty() || !split_decimal(token, parts)) return false;
  const char* first = parts.without_plus.data();
  const char* last = first + parts.without_plus.size();
  Real parsed = 0;
  const auto result = std::from_chars(first, last, parsed);
  if (result.ptr != last) return false;
  if (result.ec == std::errc::result_out_of_range) {
    if (parts.magnitude > 0) return false;
    value = 0.0;
    return true;
  }
  if (result.ec != std::errc()) return false;
  value = parsed;
  return true;
}

}  // namespace

bool parse_stream_float(std::string_view token, double& value) { return parse_decimal_as<float>(token, value); }

bool parse_decimal_double(std::string_view token, double& value) { return parse_decimal_as<double>(token, value); }

bool parse_integer(std::string_view token, long long min_value, long long max_value,
                   long long& value) {
  if (token.empty()) return false;
  std::string_view digits = token;
  if (digits[0] == '+') digits.remove_prefix(1);
  if (digits.empty() || digits[0] == '+') return false;
  long long parsed = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), parsed);
  if (result.ec != std::errc() || result.ptr != digits.data() + digits.size()) return false;
  if (parsed < min_value || parsed > max_value) return false;
  value = parsed;
  return true;
}

std::string lower_case(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

}  // namespace tessella::internal
