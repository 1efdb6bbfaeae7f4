// A compressed chunk as it goes to the file: its Chunk record and the Message Index records after
// it, laid out in one buffer so that the group ends on a 4 KB boundary of the file.
//
//   [Chunk: opcode, length, start and end time, uncompressed size and CRC, "zstd", frame size]
//   [the zstd frame] [Message Index per channel, the last one followed by zero padding]
//
// The padding belongs to the last Message Index record (its length counts it) and follows the
// record's last field: MCAP lets records grow by fields at their end and readers skip what they do
// not know, so every reader sees the indexes as if the padding were not there; the Chunk record
// stays exact, which a streaming reader that decompresses the chunk in place needs (mcap's Go
// lexer continues right after the frame). A group that starts on a block boundary (every chunk
// after another chunk) therefore ends on one too, and goes to the disk with direct I/O straight
// from the buffer the compressor wrote, without the gathering copy. The compressor writes the frame
// at kZstdChunkHeadBytes into the buffer; lay_out() then fills in the fields around it for the
// offset the group will start at, and may be called again when that offset changes (a Schema or
// Channel record written between two chunks): only the padding changes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "platform/recording/chunk_buffer.h"
#include "platform/recording/file_sink.h"
#include "platform/recording/mcap_format.h"

namespace naoloop::recording::mcap {

// The Chunk record's bytes before its records when they are a zstd frame: opcode and length (9),
// times (16), uncompressed size (8) and CRC (4), the compression "zstd" (4 + 4), records size (8).
inline constexpr std::size_t kZstdChunkHeadBytes = 53;

// What the Chunk record's fields say about the records.
struct ChunkFields {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
};

struct ChunkGroup {
  ChunkBytes bytes;             // [0, size) is the group; the frame at kZstdChunkHeadBytes
  std::size_t size = 0;         // ends on a block boundary of the file from the start offset laid out for
  std::size_t frame_size = 0;   // the zstd frame's bytes
  std::uint32_t frame_crc = 0;  // and their CRC-32
  std::size_t chunk_size = 0;   // the Chunk record's bytes, prefix included
  std::uint32_t crc = 0;        // CRC-32 of [0, size)
  std::map<std::uint16_t, std::uint64_t> index_offsets;  // per channel: its Message Index in the group
                                                         // (the padding after the last one's entries)

  std::uint8_t* frame() { return bytes.data() + kZstdChunkHeadBytes; }
  std::size_t indexes_size() const { return size - chunk_size; }
};

// The Message Index records' bytes for `index` (per channel: its entries).
std::size_t message_indexes_size(const std::map<std::uint16_t, std::vector<IndexEntry>>& index);

// Bytes the buffer must hold after the frame: the indexes and the largest padding.
std::size_t chunk_group_tail_room(const std::map<std::uint16_t, std::vector<IndexEntry>>& index);

// The compressor wrote a frame of `frame_size` bytes at group.frame(): its size and CRC (computed now,
// while it is in the cache).
void take_frame(ChunkGroup& group, std::size_t frame_size);

// With the frame in place (take_frame()): writes the head, the indexes and the padding so that a
// group starting at a file offset `start_offset` ends on a block boundary (unless `index` is
// empty: no record to pad), and computes its CRC. The buffer must hold kZstdChunkHeadBytes + frame_size +
// chunk_group_tail_room(index).
void lay_out(ChunkGroup& group, const ChunkFields& fields,
             const std::map<std::uint16_t, std::vector<IndexEntry>>& index, std::uint64_t start_offset);

}  // namespace naoloop::recording::mcap
