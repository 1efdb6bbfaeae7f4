#include "platform/recording/chunk_group.h"

#include <cstring>

#include "platform/recording/mcap_types.h"

namespace naoloop::recording::mcap {
namespace {

constexpr char kZstd[] = "zstd";

// Little-endian at `at`; returns the offset after it.
std::size_t put(std::uint8_t* out, std::size_t at, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
  return at + bytes;
}

std::size_t message_index_size(const std::vector<IndexEntry>& entries) {
  return kRecordPrefixSize + 2 + 4 + 16 * entries.size();
}

std::size_t put_message_index(std::uint8_t* out, std::size_t at, std::uint16_t channel,
                              const std::vector<IndexEntry>& entries) {
  at = put(out, at, static_cast<std::uint8_t>(Opcode::kMessageIndex), 1);
  at = put(out, at, message_index_size(entries) - kRecordPrefixSize, 8);
  at = put(out, at, channel, 2);
  at = put(out, at, 16 * entries.size(), 4);
  for (const auto& [time, offset] : entries) {
    at = put(out, at, time, 8);
    at = put(out, at, offset, 8);
  }
  return at;
}

}  // namespace

std::size_t message_indexes_size(const std::map<std::uint16_t, std::vector<IndexEntry>>& index) {
  std::size_t size = 0;
  for (const auto& [channel, entries] : index) size += message_index_size(entries);
  return size;
}

std::size_t chunk_group_tail_room(const std::map<std::uint16_t, std::vector<IndexEntry>>& index) {
  return kFileBlockBytes - 1 + message_indexes_size(index);
}

void take_frame(ChunkGroup& group, std::size_t frame_size) {
  group.frame_size = frame_size;
  group.frame_crc = crc32(0, group.frame(), frame_size);
}

void lay_out(ChunkGroup& group, const ChunkFields& fields,
             const std::map<std::uint16_t, std::vector<IndexEntry>>& index, std::uint64_t start_offset) {
  const std::size_t indexes = message_indexes_size(index);
  const std::size_t unpadded = kZstdChunkHeadBytes + group.frame_size + indexes;
  // The padding extends the last Message Index record; without one there is nothing to extend.
  const std::size_t padding =
      index.empty() ? 0 : (kFileBlockBytes - (start_offset + unpadded) % kFileBlockBytes) % kFileBlockBytes;
  if (group.bytes.size() < unpadded + padding) {
    throw McapError("chunk group buffer too small for its indexes and padding");
  }
  group.chunk_size = kZstdChunkHeadBytes + group.frame_size;
  group.size = unpadded + padding;

  std::uint8_t* out = group.bytes.data();
  std::size_t at = put(out, 0, static_cast<std::uint8_t>(Opcode::kChunk), 1);
  at = put(out, at, group.chunk_size - kRecordPrefixSize, 8);
  at = put(out, at, fields.message_start_time, 8);
  at = put(out, at, fields.message_end_time, 8);
  at = put(out, at, fields.uncompressed_size, 8);
  at = put(out, at, fields.uncompressed_crc, 4);
  at = put(out, at, sizeof(kZstd) - 1, 4);
  std::memcpy(out + at, kZstd, sizeof(kZstd) - 1);
  put(out, at + sizeof(kZstd) - 1, group.frame_size, 8);  // ends at kZstdChunkHeadBytes

  at = group.chunk_size;
  std::size_t last_index_at = at;
  group.index_offsets.clear();
  for (const auto& [channel, entries] : index) {
    group.index_offsets[channel] = last_index_at = at;
    at = put_message_index(out, at, channel, entries);
  }
  if (padding > 0) {
    const std::uint64_t last_length = at - last_index_at - kRecordPrefixSize;
    put(out, last_index_at + 1, last_length + padding, 8);
    std::memset(out + at, 0, padding);
  }
  // The frame's CRC is known (it stays where it is when the group is laid out again): only the
  // bytes around it are read.
  const std::uint32_t head = crc32(0, out, kZstdChunkHeadBytes);
  group.crc = crc32(crc32_combine(head, group.frame_crc, group.frame_size), out + group.chunk_size,
                    indexes + padding);
}

}  // namespace naoloop::recording::mcap
