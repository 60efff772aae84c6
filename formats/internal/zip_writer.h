#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace tessella::internal {

/// Streams a ZIP archive (PKWARE APPNOTE 6.3) to `out`: entries are deflated with zlib as their
/// bytes arrive and never held whole in memory, so their local headers carry a data descriptor
/// (flag bit 3) with the CRC-32 and sizes after the data. Every entry is dated 1980-01-01 00:00,
/// so the same entries give the same bytes. Entries that start past 4 GiB (`zip64_offsets_above`,
/// lowered by tests) get ZIP64 offsets in the central directory and the archive a ZIP64 end
/// record; an entry itself larger than 4 GiB throws IoError naming `path`, as does a stream
/// failure. `level` is zlib's (1 fastest … 9 smallest).
class ZipWriter {
 public:
  ZipWriter(std::ostream& out, std::string path, int level,
            std::uint64_t zip64_offsets_above = 0xFFFFFFFFu);
  ~ZipWriter();
  ZipWriter(const ZipWriter&) = delete;
  ZipWriter& operator=(const ZipWriter&) = delete;

  void begin_entry(const std::string& name);
  void write(std::string_view bytes);
  void end_entry();
  /// Writes the central directory; the archive is complete only after this.
  void finish();

 private:
  struct Entry {
    std::string name;
    std::uint32_t crc = 0;
    std::uint64_t compressed = 0, uncompressed = 0, offset = 0;
  };
  void deflate_bytes(const unsigned char* data, std::size_t size, bool final);
  void put(const void* bytes, std::size_t size);
  void check_32bit(std::uint64_t value, const char* what) const;

  std::ostream& out_;
  std::string path_;
  int level_;
  std::uint64_t zip64_above_;
  void* stream_ = nullptr;  // z_stream, kept out of the header
  std::vector<unsigned char> buffer_;
  std::vector<Entry> entries_;
  bool open_ = false;
  std::uint64_t written_ = 0;
};

}  // namespace tessella::internal
