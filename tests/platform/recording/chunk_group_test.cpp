// A compressed chunk laid out for the disk (chunk_group.h): the group ends on a 4 KB boundary of
// the file wherever it starts, its Chunk record is exact and its Message Index records read as if
// the padding after the last one were not there, and the
// MCAP writer's chunks after the first start on a block boundary, so that direct I/O writes them
// from the compressor's buffer.
#include "platform/recording/chunk_group.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "platform/recording/mcap_reader.h"
#include "platform/recording/mcap_writer.h"
#include "platform/recording/zstd_chunk_compressor.h"
#include "recording_test_support.h"

namespace naoloop {
namespace {

using recording::ChunkBytes;
using recording::mcap::ByteReader;
using recording::mcap::ChunkGroup;
using recording::mcap::IndexEntry;
using recording::mcap::kFileBlockBytes;
using recording::mcap::kZstdChunkHeadBytes;

std::uint32_t zlib_crc(const std::uint8_t* data, std::size_t size) {
  return static_cast<std::uint32_t>(::crc32(0, data, static_cast<uInt>(size)));
}

// Records to compress: a few kB of noise-like bytes.
std::vector<std::uint8_t> some_records(std::size_t size) {
  std::mt19937 random(5);
  std::vector<std::uint8_t> records(size);
  for (auto& b : records) b = static_cast<std::uint8_t>(random() % 40);
  return records;
}

TEST(ChunkGroup, EndsOnABlockBoundaryWhereverItStartsAndReadsAsAPlainChunk) {
  const auto records = some_records(50'000);
  const std::map<std::uint16_t, std::vector<IndexEntry>> index = {{1, {{10, 0}, {20, 700}}},
                                                                  {3, {{15, 300}}}};
  const recording::mcap::ChunkFields fields{10, 20, records.size(), zlib_crc(records.data(), records.size())};
  recording::ZstdChunkCompressor compressor(1);
  ChunkGroup group;
  const std::size_t frame =
      compressor.compress(records.data(), records.size(), group.bytes, kZstdChunkHeadBytes,
                          recording::mcap::chunk_group_tail_room(index));
  recording::mcap::take_frame(group, frame);
  for (const std::uint64_t start :
       {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{4095}, std::uint64_t{8192 + 77}}) {
    SCOPED_TRACE(start);
    recording::mcap::lay_out(group, fields, index, start);
    EXPECT_EQ((start + group.size) % kFileBlockBytes, 0u);
    EXPECT_EQ(group.chunk_size, kZstdChunkHeadBytes + frame);
    EXPECT_EQ(group.crc, zlib_crc(group.bytes.data(), group.size));

    // The Chunk record: exactly its fields and the frame.
    ASSERT_EQ(group.bytes[0], static_cast<std::uint8_t>(recording::mcap::Opcode::kChunk));
    ByteReader prefix(group.bytes.data() + 1, 8);
    const std::uint64_t length = prefix.u64();
    EXPECT_EQ(length + 9, group.chunk_size);
    const auto chunk = recording::mcap::parse_chunk(ByteReader(group.bytes.data() + 9, length));
    EXPECT_EQ(chunk.compression, "zstd");
    EXPECT_EQ(chunk.records_size, frame);
    EXPECT_EQ(chunk.message_start_time, 10u);
    EXPECT_EQ(chunk.message_end_time, 20u);
    const auto decompressed = recording::mcap::decompress_chunk(chunk);  // size and CRC checked
    EXPECT_EQ(decompressed, records);

    // The Message Index records follow the chunk, where the offsets say; the last one's length
    // counts the padding, zeros after its entries, and reaches the group's end.
    ASSERT_EQ(group.index_offsets.size(), 2u);
    EXPECT_EQ(group.index_offsets.at(1), group.chunk_size);
    for (const auto& [channel, at] : group.index_offsets) {
      ASSERT_EQ(group.bytes[at], static_cast<std::uint8_t>(recording::mcap::Opcode::kMessageIndex));
      ByteReader r(group.bytes.data() + at + 1, group.size - at - 1);
      const std::uint64_t length = r.u64();
      EXPECT_EQ(r.u16(), channel);
      EXPECT_EQ(r.u32(), 16 * index.at(channel).size());
      EXPECT_EQ(at + 9 + length, channel == 1 ? group.index_offsets.at(3) : group.size);
    }
    const std::size_t entries_end = group.index_offsets.at(3) + 9 + 2 + 4 + 16;
    for (std::size_t k = entries_end; k < group.size; ++k) ASSERT_EQ(group.bytes[k], 0) << k;
  }
}

TEST(ChunkGroup, TheWritersChunksAfterTheFirstStartOnABlockBoundaryEvenAfterANewChannel) {
  test::ScratchDir dir("chunk-group");
  const std::string path = dir.file("aligned.mcap");
  recording::McapWriterOptions options;
  options.chunk_size_bytes = 300 << 10;
  const auto records = some_records(40'000);
  {
    recording::McapWriter w(path, options);
    const auto schema = w.add_schema("s", "ros2idl", "struct S {};");
    const auto first = w.add_channel(schema, "a", "cdr", {});
    std::uint64_t t = 0;
    for (int i = 0; i < 40; ++i, ++t) w.write(first, i, t, t, records.data(), records.size());
    const auto second = w.add_channel(schema, "b", "cdr", {});  // written between two chunks
    for (int i = 0; i < 40; ++i, ++t)
      w.write(i % 2 ? first : second, i, t, t, records.data(), records.size());
    w.close();
  }
  const recording::McapReader reader(path);
  const auto& chunks = reader.chunk_indexes();
  ASSERT_GE(chunks.size(), 6u);
  std::size_t unaligned = 0;
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    const auto& c = chunks[k];
    EXPECT_EQ((c.chunk_start_offset + c.chunk_length + c.message_index_length) % kFileBlockBytes, 0u) << k;
    if (c.chunk_start_offset % kFileBlockBytes != 0) ++unaligned;
  }
  EXPECT_EQ(unaligned, 2u);  // the first chunk, and the first after the second channel
  EXPECT_TRUE(reader.verify().ok());
  std::size_t messages = 0;
  reader.for_each_message({}, [&](const recording::MessageView& m) {
    EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), records);
    ++messages;
  });
  EXPECT_EQ(messages, 80u);
}

}  // namespace
}  // namespace naoloop
