#pragma once
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>

namespace tessella::internal {

/// A sink that only counts the bytes it is given: a first pass that sizes a document (a GLB's
/// chunk headers) before the second pass writes it.
struct ByteCounter {
  std::uint64_t bytes = 0;
  void operator()(std::string_view text) { bytes += text.size(); }
};

/// A sink that writes to `out` in blocks of about 1 MiB; flush() writes the rest.
struct BufferedStream {
  std::ostream& out;
  std::string buffer;
  void operator()(std::string_view text) {
    buffer.append(text);
    if (buffer.size() >= (1u << 20)) flush();
  }
  void flush() {
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    buffer.clear();
  }
};

/// JSON text streamed into a sink (any callable taking std::string_view), with no document tree:
/// the caller writes the punctuation with raw(), the writer the values. Numbers are the shortest
/// text that reads back to the same double (null when not finite); strings escape ", \ and control
/// characters and pass UTF-8 through.
template <class Sink>
class JsonWriter {
 public:
  explicit JsonWriter(Sink& sink) : sink_(sink) {}
  JsonWriter& raw(std::string_view text) {
    sink_(text);
    return *this;
  }
  JsonWriter& number(double value) {
    if (!std::isfinite(value)) return raw("null");
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);  // shortest round trip
    return raw(std::string_view(text, result.ptr - text));
  }
  JsonWriter& integer(long long value) {
    char text[24];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return raw(std::string_view(text, result.ptr - text));
  }
  JsonWriter& string(std::string_view value) {
    std::size_t plain = 0;
    raw("\"");
    for (std::size_t i = 0; i < value.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(value[i]);
      if (c >= 0x20 && c != '"' && c != '\\') continue;
      raw(value.substr(plain, i - plain));
      char escape[8];
      if (c == '"' || c == '\\') {
        escape[0] = '\\';
        escape[1] = static_cast<char>(c);
        raw(std::string_view(escape, 2));
      } else {
        std::snprintf(escape, sizeof escape, "\\u%04x", c);
        raw(escape);
      }
      plain = i + 1;
    }
    raw(value.substr(plain));
    return raw("\"");
  }
  JsonWriter& key(std::string_view name) { return string(name).raw(":"); }
  /// A JSON array: write_item(item) for each of `items`, comma-separated.
  template <class Range, class WriteItem>
  JsonWriter& array(const Range& items, WriteItem write_item) {
    raw("[");
    bool first = true;
    for (const auto& item : items) {
      if (!first) raw(",");
      first = false;
      write_item(item);
    }
    return raw("]");
  }
  /// A JSON array of the doubles in `values`.
  template <class Range>
  JsonWriter& numbers(const Range& values) {
    return array(values, [this](double v) { number(v); });
  }

 private:
  Sink& sink_;
};

}  // namespace tessella::internal
