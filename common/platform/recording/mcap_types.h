// The MCAP records this library writes and reads, as plain structs (MCAP format version 0).
//
// Layout of every record: <u8 opcode><u64 content length><content>, little endian throughout;
// strings and byte arrays carry a u32 length prefix, maps and arrays a u32 byte length. Times are
// nanoseconds since the Unix epoch (log_time: when the recorder received a message; publish_time:
// when its writer sent it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

namespace naoloop::recording {

// A file that is not MCAP, is truncated, or fails a CRC or index check.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::size_t kRecordPrefixSize = 1 + 8;  // opcode + content length

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

}  // namespace mcap

struct Header {
  std::string profile;
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;  // never 0 in a file
  std::string name;      // e.g. "naoloop::msg::JointState"
  std::string encoding;  // e.g. "omgidl"
  std::string data;      // the schema text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;  // of the Chunk record, from the start of the file
  std::uint64_t chunk_length = 0;        // of the whole record, opcode and length included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel -> its Message Index record
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

// One message as handed to a reader's callback; `data` points into the reader's buffer and is
// valid only during the callback.
struct MessageView {
  const Channel* channel = nullptr;
  const Schema* schema = nullptr;  // nullptr if the channel has no schema
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

}  // namespace naoloop::recording
