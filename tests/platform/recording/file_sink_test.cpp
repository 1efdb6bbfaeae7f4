// The MCAP writer's file sink: large records written with direct I/O (O_DIRECT for the whole 4 KB
// blocks, the page cache for the partial ones at either end) make exactly the file, and the CRC,
// that plain writes make, and the file holds every byte as soon as each call returns.
#include "platform/recording/file_sink.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "recording_test_support.h"

namespace naoloop {
namespace {

using recording::mcap::FileSink;
using test::ScratchDir;

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> random_bytes(std::mt19937& random, std::size_t size) {
  std::vector<std::uint8_t> bytes(size);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(random());
  return bytes;
}

std::uint32_t zlib_crc(const std::vector<std::uint8_t>& bytes) {
  return static_cast<std::uint32_t>(::crc32(0, bytes.data(), static_cast<uInt>(bytes.size())));
}

// Small writes (schemas, channels) between large three-piece records (a chunk: its header, its
// records with a CRC from elsewhere, its indexes), so that the large ones start at every kind of
// offset in a block: on a boundary, just after one, just before one.
void write_mixed(FileSink& sink, std::vector<std::uint8_t>& expected, const std::string& path) {
  std::mt19937 random(11);
  const std::size_t small_sizes[] = {0, 1, 4095, 4096, 17, 3000, 4097, 123};
  for (int round = 0; round < 16; ++round) {
    const auto small = random_bytes(random, small_sizes[round % 8]);
    sink.write(small);
    expected.insert(expected.end(), small.begin(), small.end());
    const auto head = random_bytes(random, 41 + static_cast<std::size_t>(round));
    const auto body = random_bytes(random, (300 << 10) + static_cast<std::size_t>(round) * 4093);
    const auto indexes = random_bytes(random, round % 3 == 0 ? 0 : 60 + static_cast<std::size_t>(round) * 16);
    sink.write_pieces({{head.data(), head.size(), false, 0},
                       {body.data(), body.size(), true, zlib_crc(body)},
                       {indexes.data(), indexes.size(), false, 0}});
    for (const auto* piece : {&head, &body, &indexes})
      expected.insert(expected.end(), piece->begin(), piece->end());
    ASSERT_EQ(sink.offset(), expected.size());
    ASSERT_EQ(file_bytes(path), expected)
        << "round " << round;  // in the file at once, as a kill would find it
  }
}

TEST(FileSink, DirectWritesMakeTheFileAndCrcThatPlainWritesMake) {
  ScratchDir dir("file-sink");
  std::vector<std::vector<std::uint8_t>> files;
  for (const bool direct : {true, false}) {
    const std::string path = dir.file(direct ? "direct.bin" : "plain.bin");
    std::vector<std::uint8_t> expected;
    FileSink sink(path, 1 << 20, direct);
    if (!direct) {
      EXPECT_FALSE(sink.direct());
    } else if (!sink.direct()) {
      std::cout << "note: " << dir.file("") << " refuses O_DIRECT: both files went through the page cache\n";
    }
    write_mixed(sink, expected, path);
    if (direct && sink.direct()) std::cout << "direct I/O used for the whole-block parts\n";
    EXPECT_EQ(sink.crc(), zlib_crc(expected));
    sink.sync_and_close();
    files.push_back(file_bytes(path));
    EXPECT_EQ(files.back(), expected);
  }
  EXPECT_EQ(files[0], files[1]);
}

// Whole-block groups (as chunk groups are: block-aligned buffers, lengths that end on a block
// boundary of the file) written at an aligned offset, and at an unaligned one after a small write:
// the same file and CRC with direct I/O and without, and every byte in the file when the call returns.
TEST(FileSink, BlockGroupsMakeTheSameFileDirectOrNotWhereverTheyStart) {
  ScratchDir dir("file-sink-blocks");
  std::mt19937 random(23);
  std::vector<std::vector<std::uint8_t>> files;
  for (const bool direct : {true, false}) {
    random.seed(23);
    const std::string path = dir.file(direct ? "direct.bin" : "plain.bin");
    std::vector<std::uint8_t> expected;
    FileSink sink(path, 1 << 20, direct);
    for (int round = 0; round < 6; ++round) {
      if (round == 3) {  // a small record between groups: the next group starts off a block boundary
        const auto small = random_bytes(random, 1000);
        sink.write(small);
        expected.insert(expected.end(), small.begin(), small.end());
      }
      const std::size_t lead = static_cast<std::size_t>(sink.offset() % recording::mcap::kFileBlockBytes);
      const std::size_t size =
          (300 << 10) + static_cast<std::size_t>(round) * recording::mcap::kFileBlockBytes - lead;
      recording::ChunkBytes group(2 << 20);  // 2 MB aligned, as chunk buffers are
      for (std::size_t k = 0; k < size; ++k) group[k] = static_cast<std::uint8_t>(random());
      const std::vector<std::uint8_t> bytes(group.begin(), group.begin() + static_cast<std::ptrdiff_t>(size));
      sink.write_blocks(group.data(), size, zlib_crc(bytes));
      expected.insert(expected.end(), bytes.begin(), bytes.end());
      ASSERT_EQ(sink.offset() % recording::mcap::kFileBlockBytes, 0u);
      ASSERT_EQ(file_bytes(path), expected) << "round " << round;
    }
    EXPECT_EQ(sink.crc(), zlib_crc(expected));
    sink.sync_and_close();
    files.push_back(file_bytes(path));
  }
  EXPECT_EQ(files[0], files[1]);
}

}  // namespace
}  // namespace naoloop
