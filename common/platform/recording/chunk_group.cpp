#include "platform/recording/chunk_group.h"

#include <cstring>

#include "platform/recording/mcap_types.h"

namespace naoloop::recording::mcap {
namespace {

std::size_t message_index_size(const std::vector<IndexEntry>& entries) {
  return kRecordPrefixSize + 2 + 4 + 16 * entries.size();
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

  // The head and the indexes as mcap_format writes them, copied around the frame (a few hundred
  // bytes: the frame is not moved).
  std::uint8_t* out = group.bytes.data();
  Bytes head;
  append_chunk_head(head, fields.message_start_time, fields.message_end_time, fields.uncompressed_size,
                    fields.uncompressed_crc, "zstd", group.frame_size);
  if (head.size() != kZstdChunkHeadBytes) throw McapError("zstd chunk head is not kZstdChunkHeadBytes long");
  std::memcpy(out, head.data(), head.size());

  Bytes records;
  std::size_t last_index_at = 0;
  group.index_offsets.clear();
  for (const auto& [channel, entries] : index) {
    last_index_at = records.size();
    group.index_offsets[channel] = group.chunk_size + last_index_at;
    append_message_index(records, channel, entries);
  }
  if (padding > 0) {  // the last Message Index record grows by the padding
    const std::uint64_t length = records.size() - last_index_at - kRecordPrefixSize + padding;
    for (int i = 0; i < 8; ++i) records[last_index_at + 1 + i] = static_cast<std::uint8_t>(length >> (8 * i));
  }
  std::memcpy(out + group.chunk_size, records.data(), records.size());
  std::memset(out + group.chunk_size + records.size(), 0, padding);
  // The frame's CRC is known (it stays where it is when the group is laid out again): only the
  // bytes around it are read.
  const std::uint32_t head_crc = crc32(0, out, kZstdChunkHeadBytes);
  group.crc = crc32(crc32_combine(head_crc, group.frame_crc, group.frame_size), out + group.chunk_size,
                    indexes + padding);
}

}  // namespace naoloop::recording::mcap
