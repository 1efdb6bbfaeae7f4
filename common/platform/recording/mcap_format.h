// MCAP record encoding and decoding, and the file tail (Data End, summary, summary offsets,
// footer) that both the writer and recovery append. Used by mcap_writer and mcap_reader; most
// users want those instead.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "platform/recording/chunk_buffer.h"
#include "platform/recording/mcap_types.h"

namespace naoloop::recording::mcap {

using Bytes = std::vector<std::uint8_t>;
using IndexEntry = std::pair<std::uint64_t, std::uint64_t>;  // (log_time, offset in the chunk's records)

// Appends little-endian fields to a byte buffer. begin() opens a record and end() fills in its
// content length.
class RecordBuilder {
 public:
  explicit RecordBuilder(Bytes& out) : out_(out) {}

  std::size_t begin(Opcode opcode);
  void end(std::size_t record_start);

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(const void* data, std::size_t size);
  void string(std::string_view s);  // u32 length + bytes (also used for u32-prefixed Bytes)
  void string_map(const std::map<std::string, std::string>& map);
  void u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& map);

 private:
  void le(std::uint64_t v, int bytes);
  Bytes& out_;
};

// Reads little-endian fields from a byte range; throws McapError when a field runs past the end.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t u8();
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string string();
  std::map<std::string, std::string> string_map();
  std::map<std::uint16_t, std::uint64_t> u16_u64_map();
  const std::uint8_t* take(std::size_t n);  // n bytes, returned in place

  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return size_ - offset_; }

 private:
  std::uint64_t le(int bytes);
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

// Whole records.
void append_header(Bytes& out, const Header& header);
void append_schema(Bytes& out, const Schema& schema);
void append_channel(Bytes& out, const Channel& channel);
// Appends a Message record to a chunk's records and returns `crc` (the CRC-32 of the records before
// it) continued over it, computed as it is copied in, while it is in the cache.
std::uint32_t append_message(ChunkBytes& out, std::uint16_t channel_id, std::uint32_t sequence,
                             std::uint64_t log_time, std::uint64_t publish_time, const std::uint8_t* data,
                             std::size_t size, std::uint32_t crc);
// Appends a Message record's fields before its data and room for `size` bytes of data (not
// written: the caller copies them in later); returns the data's offset in `out`.
std::size_t append_message_head(ChunkBytes& out, std::uint16_t channel_id, std::uint32_t sequence,
                                std::uint64_t log_time, std::uint64_t publish_time, std::size_t size);
void append_message_index(Bytes& out, std::uint16_t channel_id, const std::vector<IndexEntry>& entries);
// Appends a Chunk record's prefix and fields, up to its records (`records_size` bytes, not written).
void append_chunk_head(Bytes& out, std::uint64_t start_time, std::uint64_t end_time,
                       std::uint64_t uncompressed_size, std::uint32_t uncompressed_crc,
                       const std::string& compression, std::uint64_t records_size);

Header parse_header(ByteReader content);
Schema parse_schema(ByteReader content);
Channel parse_channel(ByteReader content);
ChunkIndex parse_chunk_index(ByteReader content);
Statistics parse_statistics(ByteReader content);

// The fixed fields of a Chunk record; `records` points into the record's content.
struct ChunkHeader {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  const std::uint8_t* records = nullptr;
  std::uint64_t records_size = 0;
};
ChunkHeader parse_chunk(ByteReader content);

// The uncompressed records of a chunk; checks size and CRC (McapError on mismatch).
Bytes decompress_chunk(const ChunkHeader& chunk);

// zlib's CRC-32 (the one MCAP uses), continuing from `crc` (0 to start).
std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t size);
// Copies `size` bytes to `dst` and returns `crc` continued over them, block by block, so that the
// CRC reads what the copy just wrote from the cache instead of the whole range again from memory.
std::uint32_t copy_with_crc32(std::uint8_t* dst, const void* src, std::size_t size, std::uint32_t crc);
// The CRC-32 of A followed by B, from the CRCs of each and B's length.
std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::size_t size_b);

class FileSink;  // file_sink.h

// Everything the summary section repeats or indexes.
struct SummaryState {
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<ChunkIndex> chunk_indexes;
  Statistics statistics;
};

// Writes Data End (with the sink's running CRC as the data section CRC), the summary section
// (Schema, Channel, Chunk Index and Statistics groups), one Summary Offset per group, the Footer
// with the summary CRC, and the closing magic.
void write_tail(FileSink& sink, const SummaryState& state);

}  // namespace naoloop::recording::mcap
