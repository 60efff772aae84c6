#include "formats/internal/zip_writer.h"

#include <zlib.h>

#include <algorithm>
#include <limits>

#include "core/errors.h"

namespace tessella::internal {
namespace {

constexpr std::uint16_t kDosTime = 0;                              // 00:00:00
constexpr std::uint16_t kDosDate = (0 << 9) | (1 << 5) | 1;        // 1980-01-01
constexpr std::uint16_t kVersion = 20;                              // 2.0: deflate
constexpr std::uint16_t kFlags = 0x0008;                            // sizes in the data descriptor
constexpr std::uint16_t kDeflate = 8;
constexpr std::size_t kBufferBytes = 1 << 18;

// Little-endian fields, as every ZIP header stores them.
struct Bytes {
  std::vector<unsigned char> data;
  void u16(std::uint32_t v) {
    data.push_back(static_cast<unsigned char>(v));
    data.push_back(static_cast<unsigned char>(v >> 8));
  }
  void u32(std::uint64_t v) {
    for (int i = 0; i < 4; ++i) data.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) data.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
  void text(const std::string& s) { data.insert(data.end(), s.begin(), s.end()); }
};

z_stream& zs(void* stream) { return *static_cast<z_stream*>(stream); }

}  // namespace

ZipWriter::ZipWriter(std::ostream& out, std::string path, int level, std::uint64_t zip64_offsets_above)
    : out_(out), path_(std::move(path)), level_(level), zip64_above_(zip64_offsets_above), buffer_(kBufferBytes) {}

ZipWriter::~ZipWriter() {
  if (stream_ != nullptr) {
    deflateEnd(&zs(stream_));
    delete &zs(stream_);
  }
}

void ZipWriter::put(const void* bytes, std::size_t size) {
  out_.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
  if (!out_) throw IoError(path_ + ": writing failed (disk full?)");
  written_ += size;
}

void ZipWriter::check_32bit(std::uint64_t value, const char* what) const {
  if (value > std::numeric_limits<std::uint32_t>::max())
    throw IoError(path_ + ": " + what + " exceeds 4 GiB, which needs ZIP64 (not written)");
}

void ZipWriter::begin_entry(const std::string& name) {
  if (open_) end_entry();
  if (stream_ == nullptr) {
    stream_ = new z_stream{};
    // Raw deflate (negative window bits): ZIP stores no zlib header.
    if (deflateInit2(&zs(stream_), level_, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
      delete &zs(stream_);
      stream_ = nullptr;
      throw IoError(path_ + ": cannot initialise zlib");
    }
  } else if (deflateReset(&zs(stream_)) != Z_OK) {
    throw IoError(path_ + ": cannot reset zlib");
  }
  Entry entry;
  entry.name = name;
  entry.offset = written_;
  entry.crc = static_cast<std::uint32_t>(crc32(0L, Z_NULL, 0));
  Bytes h;
  h.u32(0x04034b50);
  h.u16(kVersion);
  h.u16(kFlags);
  h.u16(kDeflate);
  h.u16(kDosTime);
  h.u16(kDosDate);
  h.u32(0);  // CRC-32 and sizes follow the data
  h.u32(0);
  h.u32(0);
  h.u16(static_cast<std::uint32_t>(name.size()));
  h.u16(0);
  h.text(name);
  put(h.data.data(), h.data.size());
  entries_.push_back(std::move(entry));
  open_ = true;
}

void ZipWriter::deflate_bytes(const unsigned char* data, std::size_t size, bool final) {
  z_stream& z = zs(stream_);
  Entry& entry = entries_.back();
  // zlib counts in uInt: feed at most 1 GiB per call.
  do {
    const std::size_t chunk = std::min<std::size_t>(size, std::size_t{1} << 30);
    z.next_in = const_cast<unsigned char*>(data);
    z.avail_in = static_cast<uInt>(chunk);
    const bool last = final && chunk == size;
    int status = Z_OK;
    do {
      z.next_out = buffer_.data();
      z.avail_out = static_cast<uInt>(buffer_.size());
      status = deflate(&z, last ? Z_FINISH : Z_NO_FLUSH);
      if (status == Z_STREAM_ERROR) throw IoError(path_ + ": zlib deflate failed");
      const std::size_t produced = buffer_.size() - z.avail_out;
      if (produced > 0) put(buffer_.data(), produced);
      entry.compressed += produced;
    } while (z.avail_out == 0 || (last && status != Z_STREAM_END));
    data += chunk;
    size -= chunk;
  } while (size > 0);
}

void ZipWriter::write(std::string_view bytes) {
  if (!open_) throw IoError(path_ + ": zip write outside an entry");
  if (bytes.empty()) return;
  Entry& entry = entries_.back();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  for (std::size_t done = 0; done < bytes.size();) {
    const std::size_t chunk = std::min<std::size_t>(bytes.size() - done, std::size_t{1} << 30);
    entry.crc = static_cast<std::uint32_t>(crc32(entry.crc, data + done, static_cast<uInt>(chunk)));
    done += chunk;
  }
  entry.uncompressed += bytes.size();
  deflate_bytes(data, bytes.size(), false);
}

void ZipWriter::end_entry() {
  if (!open_) return;
  deflate_bytes(nullptr, 0, true);
  open_ = false;
  const Entry& entry = entries_.back();
  check_32bit(entry.uncompressed, ("entry " + entry.name).c_str());
  check_32bit(entry.compressed, ("entry " + entry.name).c_str());
  Bytes d;
  d.u32(0x08074b50);
  d.u32(entry.crc);
  d.u32(entry.compressed);
  d.u32(entry.uncompressed);
  put(d.data.data(), d.data.size());
}

void ZipWriter::finish() {
  end_entry();
  const std::uint64_t directory_offset = written_;
  bool zip64 = entries_.size() > 0xFFFF || directory_offset > zip64_above_;
  Bytes c;
  for (const Entry& entry : entries_) {
    const bool far = entry.offset > zip64_above_;  // its offset goes in a ZIP64 extra field
    zip64 = zip64 || far;
    c.u32(0x02014b50);
    c.u16(far ? 45 : kVersion);  // made by: MS-DOS attributes; 4.5: ZIP64
    c.u16(far ? 45 : kVersion);
    c.u16(kFlags);
    c.u16(kDeflate);
    c.u16(kDosTime);
    c.u16(kDosDate);
    c.u32(entry.crc);
    c.u32(entry.compressed);
    c.u32(entry.uncompressed);
    c.u16(static_cast<std::uint32_t>(entry.name.size()));
    c.u16(far ? 12 : 0);  // extra
    c.u16(0);  // comment
    c.u16(0);  // disk
    c.u16(0);  // internal attributes
    c.u32(0);  // external attributes
    c.u32(far ? 0xFFFFFFFFu : entry.offset);
    c.text(entry.name);
    if (far) {
      c.u16(0x0001);  // ZIP64 extended information: the local header offset only
      c.u16(8);
      c.u64(entry.offset);
    }
  }
  const std::uint64_t directory_bytes = c.data.size();
  zip64 = zip64 || directory_bytes > zip64_above_;
  if (zip64) {
    const std::uint64_t record_offset = directory_offset + directory_bytes;
    c.u32(0x06064b50);  // ZIP64 end of central directory record
    c.u64(44);
    c.u16(45);
    c.u16(45);
    c.u32(0);
    c.u32(0);
    c.u64(entries_.size());
    c.u64(entries_.size());
    c.u64(directory_bytes);
    c.u64(directory_offset);
    c.u32(0x07064b50);  // its locator
    c.u32(0);
    c.u64(record_offset);
    c.u32(1);
  }
  const std::uint32_t count = entries_.size() > 0xFFFF ? 0xFFFF : static_cast<std::uint32_t>(entries_.size());
  c.u32(0x06054b50);
  c.u16(0);
  c.u16(0);
  c.u16(count);
  c.u16(count);
  c.u32(zip64 ? 0xFFFFFFFFu : directory_bytes);
  c.u32(zip64 ? 0xFFFFFFFFu : directory_offset);
  c.u16(0);
  put(c.data.data(), c.data.size());
}

}  // namespace tessella::internal
