#include "tests/support/step_reader.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace tessella::testing {
namespace {

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void append_utf8(std::string& out, unsigned long c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  StepFileContent parse() {
    StepFileContent content;
    try {
      expect_keyword("ISO-10303-21;");
      expect_keyword("HEADER;");
      while (skip_space(), !starts_with("ENDSEC;")) content.header_lines.push_back(statement());
      expect_keyword("ENDSEC;");
      expect_keyword("DATA;");
      while (skip_space(), !starts_with("ENDSEC;")) {
        StepEntity entity = instance();
        const long id = entity.id;
        if (!content.entities.emplace(id, std::move(entity)).second)
          content.errors.push_back("line " + std::to_string(line_) + ": #" + std::to_string(id) +
                                   " defined twice");
      }
      expect_keyword("ENDSEC;");
      expect_keyword("END-ISO-10303-21;");
      skip_space();
      if (i_ != s_.size()) fail("text after END-ISO-10303-21;");
    } catch (const ParseError& error) {
      content.errors.push_back(error.what());
    }
    return content;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) {
    throw ParseError("line " + std::to_string(line_) + ": " + problem);
  }
  void skip_space() {
    while (i_ < s_.size() &&
           (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) {
      if (s_[i_] == '\n') ++line_;
      ++i_;
    }
  }
  bool starts_with(const std::string& word) const { return s_.compare(i_, word.size(), word) == 0; }
  void expect_keyword(const std::string& word) {
    skip_space();
    if (!starts_with(word)) fail("expected " + word);
    i_ += word.size();
  }
  char peek() {
    if (i_ >= s_.size()) fail("unexpected end of file");
    return s_[i_];
  }

  // A header statement: everything up to the ';' that ends it, outside strings.
  std::string statement() {
    const std::size_t start = i_;
    while (peek() != ';') {
      if (s_[i_] == '\'')
        string_value();
      else
        ++i_;
    }
    ++i_;
    return s_.substr(start, i_ - start);
  }

  std::string keyword() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isupper(static_cast<unsigned char>(s_[i_])) ||
                              std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      ++i_;
    if (i_ == start || !std::isupper(static_cast<unsigned char>(s_[start])))
      fail("expected an upper-case keyword");
    return s_.substr(start, i_ - start);
  }

  long integer_token() {
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    if (i_ == start) fail("expected digits");
    return std::strtol(s_.c_str() + start, nullptr, 10);
  }

  StepEntity instance() {
    StepEntity entity;
    entity.line = line_;
    if (peek() != '#') fail("expected #n=");
    ++i_;
    entity.id = integer_token();
    if (peek() != '=') fail("expected = after #" + std::to_string(entity.id));
    ++i_;
    entity.name = keyword();
    if (peek() != '(') fail("expected ( after " + entity.name);
    entity.attributes = list();
    if (peek() != ';') fail("expected ; after " + entity.name);
    ++i_;
    return entity;
  }

  std::vector<StepValue> list() {
    ++i_;  // (
    std::vector<StepValue> items;
    if (peek() == ')') {
      ++i_;
      return items;
    }
    while (true) {
      items.push_back(value());
      const char c = peek();
      ++i_;
      if (c == ')') return items;
      if (c != ',') fail(std::string("expected , or ) but found '") + c + "'");
    }
  }

  StepValue value() {
    StepValue v;
    const char c = peek();
    if (c == '$' || c == '*') {
      ++i_;
      v.kind = c == '$' ? StepValue::Kind::unset : StepValue::Kind::derived;
    } else if (c == '#') {
      ++i_;
      v.kind = StepValue::Kind::ref;
      v.ref = integer_token();
    } else if (c == '\'') {
      v.kind = StepValue::Kind::string;
      v.text = string_value();
    } else if (c == '.') {
      ++i_;
      v.kind = StepValue::Kind::enumeration;
      v.text = keyword();
      if (peek() != '.') fail("unterminated enumeration ." + v.text);
      ++i_;
    } else if (c == '(') {
      v.kind = StepValue::Kind::list;
      v.items = list();
    } else if (std::isupper(static_cast<unsigned char>(c))) {
      v.kind = StepValue::Kind::typed;
      v.text = keyword();
      if (peek() != '(') fail("expected ( after typed value " + v.text);
      v.items = list();
      if (v.items.size() != 1)
        fail("typed value " + v.text + " holds " + std::to_string(v.items.size()) + " values");
    } else {
      number(v);
    }
    return v;
  }

  // STEP reals: sign? digits '.' digits? (E sign? digits)?; integers: sign? digits.
  void number(StepValue& v) {
    const std::size_t start = i_;
    if (s_[i_] == '-' || s_[i_] == '+') ++i_;
    integer_token();
    v.kind = StepValue::Kind::integer;
    if (i_ < s_.size() && s_[i_] == '.') {
      v.kind = StepValue::Kind::real;
      ++i_;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      if (i_ < s_.size() && s_[i_] == 'E') {
        ++i_;
        if (s_[i_] == '-' || s_[i_] == '+') ++i_;
        integer_token();
      }
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E'))
      fail("exponent without a decimal point or lower-case e");
    v.text = s_.substr(start, i_ - start);
  }

  unsigned long hex(int digits) {
    unsigned long value = 0;
    for (int d = 0; d < digits; ++d) {
      const char c = peek();
      if (!std::isxdigit(static_cast<unsigned char>(c)) ||
          std::islower(static_cast<unsigned char>(c)))
        fail("bad hex digit in a string escape");
      value = value * 16 + (std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'A' + 10);
      ++i_;
    }
    return value;
  }

  std::string string_value() {
    ++i_;  // '
    std::string out;
    while (true) {
      const char c = peek();
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E)
        fail("a string holds a byte outside printable ASCII");
      ++i_;
      if (c == '\'') {
        if (i_ < s_.size() && s_[i_] == '\'') {
          out += '\'';
          ++i_;
          continue;
        }
        return out;
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      if (peek() == '\\') {
        out += '\\';
        ++i_;
      } else if (starts_with("X2\\") || starts_with("X4\\")) {
        const int digits = s_[i_ + 1] == '2' ? 4 : 8;
        i_ += 3;
        while (!starts_with("\\X0\\")) append_utf8(out, hex(digits));
        i_ += 4;
      } else {
        fail("an unsupported string escape \\" + std::string(1, peek()));
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

StepFileContent read_step_file(const std::string& text) { return Parser(text).parse(); }

}  // namespace tessella::testing
