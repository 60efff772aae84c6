#include "formats/internal/step_file.h"

#include <openssl/evp.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/errors.h"

namespace tessella::internal {
namespace {

// Decodes one UTF-8 sequence at text[i]; returns the code point (U+FFFD for a malformed one) and
// advances i past it.
char32_t next_code_point(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  int length = lead < 0x80           ? 1
               : (lead >> 5) == 0x6  ? 2
               : (lead >> 4) == 0xE  ? 3
               : (lead >> 3) == 0x1E ? 4
                                     : 0;
  if (length == 0 || i + length > text.size()) {
    ++i;
    return 0xFFFD;
  }
  char32_t code = length == 1 ? lead : lead & (0x7F >> length);
  for (int k = 1; k < length; ++k) {
    if ((byte(i + k) >> 6) != 0x2) {
      ++i;
      return 0xFFFD;
    }
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  static constexpr char32_t kSmallest[5] = {0, 0, 0x80, 0x800, 0x10000};
  i += length;
  if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
    return 0xFFFD;
  return code;
}

std::string integer_text(long long value) {
  char number[24];
  const auto result = std::to_chars(number, number + sizeof number, value);
  return std::string(number, result.ptr);
}

void append_hex(std::string& out, unsigned value, int digits) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  for (int d = digits - 1; d >= 0; --d) out += kHex[(value >> (4 * d)) & 0xF];
}

}  // namespace

std::string step_string(std::string_view text) {
  std::string out = "'";
  // Runs of characters outside printable ASCII share one \X2\ or \X4\ … \X0\ bracket.
  int open = 0;  // 0: none, 2: \X2\, 4: \X4\ .
  for (std::size_t i = 0; i < text.size();) {
    const char32_t c = next_code_point(text, i);
    const int wanted = (c >= 0x20 && c <= 0x7E) ? 0 : c <= 0xFFFF ? 2 : 4;
    if (wanted != open) {
      if (open != 0) out += "\\X0\\";
      if (wanted != 0) out += wanted == 2 ? "\\X2\\" : "\\X4\\";
      open = wanted;
    }
    if (wanted == 2)
      append_hex(out, static_cast<unsigned>(c), 4);
    else if (wanted == 4)
      append_hex(out, static_cast<unsigned>(c), 8);
    else if (c == '\'')
      out += "''";
    else if (c == '\\')
      out += "\\\\";
    else
      out += static_cast<char>(c);
  }
  if (open != 0) out += "\\X0\\";
  return out + "'";
}

std::string step_real(double value) {
  if (!std::isfinite(value)) throw InvalidInput("STEP: a real value is not finite");
  if (value == 0.0) return "0.";
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value);
  std::string s(text, result.ptr);
  const std::size_t e = s.find('e');
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += '.';
  return exponent.empty() ? mantissa : mantissa + "E" + exponent;
}

std::string ifc_global_id(std::string_view key) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_Digest(key.data(), key.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1 ||
      length < 16)
    throw std::runtime_error("ifc_global_id: SHA-256 failed (OpenSSL)");
  static constexpr char kAlphabet[] =
      "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
  // 128 bits = 2 + 21 · 6: the first character takes the top 2 bits, each further one 6 bits.
  std::string id(22, '0');
  unsigned __int128 bits = 0;
  for (int k = 0; k < 16; ++k) bits = (bits << 8) | digest[k];
  for (int c = 21; c >= 0; --c) {
    id[c] = kAlphabet[static_cast<unsigned>(bits & 0x3F)];
    bits >>= 6;
  }
  return id;
}

void StepFile::raw(std::string_view text) { put(text); }

StepFile& StepFile::begin(std::string_view entity, int attribute_count) {
  if (!first_.empty())
    throw std::logic_error("STEP: " + std::string(entity) + " begun inside " + entity_);
  char number[24];
  const auto result = std::to_chars(number, number + sizeof number, next_id_);
  put("#");
  put(std::string_view(number, result.ptr - number));
  put("=");
  entity_start_ = buffer_.size();
  put(entity);
  put("(");
  entity_ = entity;
  expected_ = attribute_count;
  written_ = 0;
  first_.assign(1, true);
  return *this;
}

StepRef StepFile::end() {
  if (first_.size() != 1) throw std::logic_error("STEP: " + entity_ + " ended inside a list");
  if (written_ != expected_)
    throw std::logic_error("STEP: " + entity_ + " has " + std::to_string(written_) +
                           " attributes, the schema " + std::to_string(expected_));
  put(");\n");
  first_.clear();
  if (buffer_.size() >= (1u << 20)) flush();
  return {next_id_++};
}

void StepFile::discard() {
  buffer_.resize(buffer_.rfind('#', entity_start_));
  first_.clear();
}

void StepFile::separate() {
  if (first_.empty()) throw std::logic_error("STEP: a value outside an entity");
  if (first_.size() == 1) ++written_;
  if (!first_.back()) put(",");
  first_.back() = false;
}

StepFile& StepFile::unset() {
  separate();
  put("$");
  return *this;
}

StepFile& StepFile::unset(int count) {
  for (int i = 0; i < count; ++i) unset();
  return *this;
}

StepFile& StepFile::derived() {
  separate();
  put("*");
  return *this;
}

StepFile& StepFile::ref(StepRef target) {
  if (target.id == 0 && first_.size() > 1)
    throw std::logic_error("STEP: " + entity_ + ": an unset reference in a list");
  if (target.id == 0) return unset();
  separate();
  put("#");
  put(integer_text(target.id));
  return *this;
}

StepFile& StepFile::string(std::string_view text) {
  separate();
  put(step_string(text));
  return *this;
}

StepFile& StepFile::real(double value) {
  separate();
  put(step_real(value));
  return *this;
}

StepFile& StepFile::integer(long long value) {
  separate();
  put(integer_text(value));
  return *this;
}

StepFile& StepFile::enumeration(std::string_view name) {
  separate();
  put(".");
  put(name);
  put(".");
  return *this;
}

StepFile& StepFile::boolean(bool value) {
  separate();
  put(value ? ".T." : ".F.");
  return *this;
}

StepFile& StepFile::typed(std::string_view type, std::string_view value) {
  separate();
  put(type);
  put("(");
  put(value);
  put(")");
  return *this;
}

StepFile& StepFile::typed_string(std::string_view type, std::string_view text) {
  return typed(type, step_string(text));
}

StepFile& StepFile::typed_real(std::string_view type, double value) { return typed(type, step_real(value)); }

StepFile& StepFile::typed_integer(std::string_view type, long long value) {
  return typed(type, integer_text(value));
}

StepFile& StepFile::typed_boolean(std::string_view type, bool value) { return typed(type, value ? ".T." : ".F."); }

StepFile& StepFile::begin_list() {
  separate();
  put("(");
  first_.push_back(true);
  return *this;
}

StepFile& StepFile::end_list() {
  if (first_.size() < 2)
    throw std::logic_error("STEP: " + entity_ + ": end_list without begin_list");
  first_.pop_back();
  put(")");
  return *this;
}

StepFile& StepFile::refs(const std::vector<StepRef>& targets) {
  begin_list();
  for (StepRef target : targets) ref(target);
  return end_list();
}

StepFile& StepFile::reals(const std::vector<double>& values) {
  begin_list();
  for (double value : values) real(value);
  return end_list();
}

void StepFile::flush() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
  entity_start_ = 0;
}

}  // namespace tessella::internal
