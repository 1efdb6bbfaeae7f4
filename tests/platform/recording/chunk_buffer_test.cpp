// Chunk buffers: a freed large buffer is kept for the process's next one of the same size (so the
// next writer reuses memory that is already mapped), up to kKeptChunkMemoryBytes in all; the CRC
// computed while copying is the CRC of the bytes copied.
#include "platform/recording/chunk_buffer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "platform/recording/mcap_format.h"

namespace naoloop {
namespace {

using recording::ChunkBytes;
using recording::kept_chunk_memory_bytes;
using recording::kKeptChunkMemoryBytes;

constexpr std::size_t kSize = 3 << 20;     // a chunk-sized buffer
constexpr std::size_t kRounded = 4 << 20;  // its size on 2 MB boundaries

TEST(ChunkBuffer, AFreedLargeBufferIsReusedByTheNextOfTheSameSize) {
  const std::size_t before = kept_chunk_memory_bytes();
  const std::uint8_t* first = nullptr;
  {
    ChunkBytes a(kSize);
    first = a.data();
    a[kSize - 1] = 7;
  }
  const std::size_t after_free = kept_chunk_memory_bytes();
  if (before + kRounded > kKeptChunkMemoryBytes) {
    EXPECT_EQ(after_free, before);  // no room: freed
    return;
  }
  EXPECT_EQ(after_free, before + kRounded);
  ChunkBytes b(kSize - 1000);  // another size rounding to the same 2 MB multiple
  EXPECT_EQ(kept_chunk_memory_bytes(), before);
  if (before == 0) {
    EXPECT_EQ(b.data(), first);  // the only one kept of that size
  }
}

TEST(ChunkBuffer, NoMoreThanTheLimitIsKept) {
  std::vector<ChunkBytes> buffers;
  for (std::size_t kept = 0; kept <= kKeptChunkMemoryBytes; kept += kRounded) buffers.emplace_back(kSize);
  buffers.clear();
  EXPECT_LE(kept_chunk_memory_bytes(), kKeptChunkMemoryBytes);
  EXPECT_GT(kept_chunk_memory_bytes(), kKeptChunkMemoryBytes - kRounded);
}

TEST(ChunkBuffer, SmallBuffersAreNotKept) {
  const std::size_t before = kept_chunk_memory_bytes();
  { ChunkBytes small(64 << 10); }
  EXPECT_EQ(kept_chunk_memory_bytes(), before);
}

TEST(Crc32, CopyingWithTheCrcGivesTheCopyAndZlibsCrc) {
  std::mt19937 random(11);
  std::vector<std::uint8_t> source(300'001);  // several of the copy's blocks and a partial one
  for (auto& b : source) b = static_cast<std::uint8_t>(random());
  std::vector<std::uint8_t> copy(source.size() + 5);
  const std::uint32_t start = recording::mcap::crc32(0, "head", 4);
  const std::uint32_t crc =
      recording::mcap::copy_with_crc32(copy.data() + 5, source.data(), source.size(), start);
  EXPECT_TRUE(std::equal(source.begin(), source.end(), copy.begin() + 5));
  std::uint32_t expected = ::crc32(0L, reinterpret_cast<const Bytef*>("head"), 4);
  expected = ::crc32(expected, source.data(), static_cast<uInt>(source.size()));
  EXPECT_EQ(crc, expected);
}

}  // namespace
}  // namespace naoloop
