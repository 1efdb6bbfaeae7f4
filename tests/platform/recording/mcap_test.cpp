// The MCAP library without DDS: writing, reading through the indexes, verification, CRC checks,
// recovery of files cut short, the IDL schema text, typed decoding; and the independent Node
// checker on a file holding every project type.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <random>
#include <regex>

#include "platform/recording/cdr_decode.h"
#include "platform/recording/chunk_group.h"
#include "platform/recording/file_sink.h"
#include "platform/recording/idl_schema.h"
#include "platform/recording/mcap_format.h"
#include "platform/recording/mcap_reader.h"
#include "platform/recording/mcap_writer.h"
#include "recording_test_support.h"

namespace naoloop {
namespace {

using recording::McapError;
using recording::McapReader;
using recording::McapWriter;
using recording::McapWriterOptions;
using recording::MessageView;
using test::ScratchDir;

std::vector<std::uint8_t> payload(int channel, int i) {
  std::vector<std::uint8_t> p(5 + static_cast<std::size_t>(i % 13) * 7);
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<std::uint8_t>(channel * 31 + i + k);
  return p;
}

struct Written {
  std::uint16_t channel;
  std::uint64_t log_time;
  std::vector<std::uint8_t> data;
};

// Three channels, `n` messages interleaved, log times 1 ms apart.
std::vector<Written> write_three_channels(McapWriter& w, int n, int flush_every = 0) {
  const auto schema =
      w.add_schema("test::Blob", "omgidl", "module test { struct Blob { sequence<octet> d; }; };");
  std::vector<std::uint16_t> channels;
  for (const char* topic : {"a", "b", "c"})
    channels.push_back(w.add_channel(schema, topic, "cdr", {{"k", topic}}));
  std::vector<Written> out;
  for (int i = 0; i < n; ++i) {
    const int c = i % 3;
    Written m{channels[c], 1'000'000'000ull + 1'000'000ull * static_cast<unsigned>(i), payload(c, i)};
    w.write(m.channel, static_cast<std::uint32_t>(i), m.log_time, m.log_time - 5, m.data.data(),
            m.data.size());
    out.push_back(std::move(m));
    if (flush_every > 0 && (i + 1) % flush_every == 0) w.flush();
  }
  return out;
}

// A byte near the end of a compressed chunk's zstd frame (after it comes the padding, chunk_group.h).
std::uint64_t inside_frame(const recording::ChunkIndex& chunk) {
  return chunk.chunk_start_offset + recording::mcap::kZstdChunkHeadBytes + chunk.compressed_size - 3;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
}

TEST(McapWriter, WritesThePartFileAndRenamesItOnClose) {
  ScratchDir dir("rename");
  const std::string path = dir.file("a.mcap");
  McapWriter w(path);
  write_three_channels(w, 10);
  w.flush();
  EXPECT_TRUE(test::fs::exists(path + ".part"));
  EXPECT_FALSE(test::fs::exists(path));
  w.close();
  EXPECT_TRUE(test::fs::exists(path));
  EXPECT_FALSE(test::fs::exists(path + ".part"));
  const auto bytes = read_bytes(path);
  const std::uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  ASSERT_GT(bytes.size(), 16u);
  EXPECT_TRUE(std::equal(magic, magic + 8, bytes.begin()));
  EXPECT_TRUE(std::equal(magic, magic + 8, bytes.end() - 8));
}

TEST(McapReader, ReadsEveryMessageBackThroughTheIndexesInLogTimeOrder) {
  ScratchDir dir("roundtrip");
  const std::string path = dir.file("a.mcap");
  McapWriterOptions options;
  options.chunk_size_bytes = 2048;  // many chunks
  std::vector<Written> written;
  {
    McapWriter w(path, options);
    written = write_three_channels(w, 600);
    w.close();
  }
  const McapReader r(path);
  EXPECT_EQ(r.header().library, "naoloop");
  EXPECT_EQ(r.header().profile, "");
  ASSERT_TRUE(r.has_statistics());
  EXPECT_EQ(r.statistics().message_count, 600u);
  EXPECT_EQ(r.statistics().channel_count, 3u);
  EXPECT_EQ(r.statistics().schema_count, 1u);
  EXPECT_EQ(r.statistics().channel_message_counts.at(1), 200u);
  EXPECT_EQ(r.statistics().message_start_time, written.front().log_time);
  EXPECT_EQ(r.statistics().message_end_time, written.back().log_time);
  EXPECT_GT(r.chunk_indexes().size(), 10u);
  EXPECT_EQ(r.statistics().chunk_count, r.chunk_indexes().size());
  for (const auto& c : r.chunk_indexes()) {
    EXPECT_EQ(c.compression, "zstd");
    EXPECT_EQ(c.message_index_offsets.size(), 3u);
    EXPECT_LE(c.message_start_time, c.message_end_time);
  }
  EXPECT_EQ(r.channel_for_topic("b")->metadata.at("k"), "b");
  EXPECT_EQ(r.schema_of(*r.channel_for_topic("b"))->encoding, "omgidl");

  std::size_t i = 0;
  r.for_each_message({}, [&](const MessageView& m) {
    ASSERT_LT(i, written.size());
    EXPECT_EQ(m.channel->id, written[i].channel);
    EXPECT_EQ(m.log_time_ns, written[i].log_time);
    EXPECT_EQ(m.publish_time_ns, written[i].log_time - 5);
    EXPECT_EQ(m.sequence, i);
    EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), written[i].data);
    ++i;
  });
  EXPECT_EQ(i, written.size());

  std::size_t only_c = 0;
  r.for_each_message({"c"}, [&](const MessageView& m) {
    EXPECT_EQ(m.channel->topic, "c");
    ++only_c;
  });
  EXPECT_EQ(only_c, 200u);

  const auto v = r.verify();
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(v.messages, 600u);
}

TEST(McapReader, MergesChunksThatOverlapInTime) {
  ScratchDir dir("overlap");
  const std::string path = dir.file("a.mcap");
  {
    McapWriter w(path);
    const auto channel = w.add_channel(0, "t", "cdr", {});
    const std::uint8_t byte = 0;
    for (const std::uint64_t t : {0, 10, 20}) w.write(channel, 0, t, t, &byte, 1);
    w.flush();
    for (const std::uint64_t t : {5, 15, 25}) w.write(channel, 0, t, t, &byte, 1);
    w.close();
  }
  const McapReader r(path);
  ASSERT_EQ(r.chunk_indexes().size(), 2u);
  std::vector<std::uint64_t> times;
  r.for_each_message({}, [&](const MessageView& m) { times.push_back(m.log_time_ns); });
  EXPECT_EQ(times, (std::vector<std::uint64_t>{0, 5, 10, 15, 20, 25}));
  EXPECT_TRUE(r.verify().ok());
}

TEST(McapReader, AnEmptyRecordingIsValid) {
  ScratchDir dir("empty");
  const std::string path = dir.file("a.mcap");
  McapWriter(path).close();
  const McapReader r(path);
  EXPECT_EQ(r.statistics().message_count, 0u);
  EXPECT_TRUE(r.chunk_indexes().empty());
  EXPECT_TRUE(r.verify().ok());
}

TEST(McapReader, RejectsACorruptChunkAndAnUnfinishedFile) {
  ScratchDir dir("corrupt");
  const std::string path = dir.file("a.mcap");
  {
    McapWriter w(path);
    write_three_channels(w, 90, 30);
    // The unfinished file, as a killed recorder leaves it.
    test::fs::copy_file(path + ".part", dir.file("unfinished.mcap"));
    w.close();
  }
  try {
    McapReader unfinished(dir.file("unfinished.mcap"));
    FAIL() << "an unfinished file opened";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("recover"), std::string::npos) << e.what();
  }

  McapReader good(path);
  const auto& chunk = good.chunk_indexes().at(1);
  auto bytes = read_bytes(path);
  bytes[inside_frame(chunk)] ^= 0x5a;
  write_bytes(dir.file("bad.mcap"), bytes, bytes.size());
  const McapReader bad(dir.file("bad.mcap"));
  EXPECT_THROW(bad.for_each_message({}, [](const MessageView&) {}), McapError);
  const auto v = bad.verify();
  EXPECT_FALSE(v.ok());

  // A flipped byte in the summary is caught by the summary CRC.
  bytes = read_bytes(path);
  bytes[bytes.size() - 8 - 20 - 9 - 40] ^= 0x01;
  write_bytes(dir.file("bad_summary.mcap"), bytes, bytes.size());
  EXPECT_THROW(McapReader(dir.file("bad_summary.mcap")), McapError);
}

// A file cut at `cut` bytes recovers to exactly the messages of the chunks completed before it.
TEST(McapRecover, KeepsEveryCompleteChunkWhereverTheFileWasCut) {
  ScratchDir dir("recover");
  const std::string path = dir.file("full.mcap");
  constexpr int kPerChunk = 30;
  constexpr int kChunks = 5;
  McapWriterOptions options;
  options.chunk_size_bytes = 1 << 24;  // chunks end by flush() only: kPerChunk messages each
  std::vector<Written> written;
  {
    McapWriter w(path, options);
    written = write_three_channels(w, kPerChunk * kChunks, kPerChunk);
    w.close();
  }
  const auto bytes = read_bytes(path);
  const McapReader full(path);
  const auto& chunks = full.chunk_indexes();
  ASSERT_EQ(chunks.size(), static_cast<std::size_t>(kChunks));
  const std::uint64_t data_end =
      chunks.back().chunk_start_offset + chunks.back().chunk_length + chunks.back().message_index_length;

  struct Cut {
    std::uint64_t at;
    std::uint64_t messages;
    bool rebuilt;
  };
  const auto& c2 = chunks[2];
  const std::vector<Cut> cuts = {
      {data_end, kChunks * kPerChunk, false},                               // killed after the last chunk
      {c2.chunk_start_offset + c2.chunk_length / 2, 2 * kPerChunk, false},  // torn chunk
      {c2.chunk_start_offset, 2 * kPerChunk, false},                        // at a chunk boundary
      {c2.chunk_start_offset + c2.chunk_length + 4, 3 * kPerChunk, true},   // torn first index
      {c2.chunk_start_offset + c2.chunk_length + c2.message_index_length - 1, 3 * kPerChunk, true},
      {chunks[0].chunk_start_offset, 0, false},    // before any chunk
      {bytes.size(), kChunks * kPerChunk, false},  // a finished file
  };
  for (const auto& cut : cuts) {
    SCOPED_TRACE("cut at " + std::to_string(cut.at));
    const std::string cut_path = dir.file("cut.mcap.part");
    write_bytes(cut_path, bytes, cut.at);
    const std::string out = dir.file("cut.mcap");  // beside its own .part, as `bag recover` does
    const auto report = recording::recover(cut_path, out);
    EXPECT_EQ(report.messages, cut.messages);
    EXPECT_EQ(report.rebuilt_last_indexes, cut.rebuilt);
    const McapReader r(out);
    const auto v = r.verify();
    EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
    EXPECT_EQ(r.statistics().message_count, cut.messages);
    std::size_t i = 0;
    r.for_each_message({}, [&](const MessageView& m) {
      ASSERT_LT(i, written.size());
      EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), written[i].data);
      ++i;
    });
    EXPECT_EQ(i, cut.messages);
    EXPECT_EQ(r.channels().size(), 3u);  // channels written before the first chunk survive
  }
  write_bytes(dir.file("junk.mcap"), bytes, 5);
  EXPECT_THROW(recording::recover(dir.file("junk.mcap"), dir.file("out.mcap")), McapError);
}

// The offset of the `nth` record (from 0) with `opcode` in the data section of `bytes`.
std::uint64_t record_offset(const std::vector<std::uint8_t>& bytes, std::uint8_t opcode, int nth = 0) {
  std::uint64_t at = 8;  // after the magic
  while (at + 9 <= bytes.size()) {
    std::uint64_t length = 0;
    for (int i = 8; i >= 1; --i) length = (length << 8) | bytes[at + static_cast<std::uint64_t>(i)];
    if (bytes[at] == opcode && nth-- == 0) return at;
    at += 9 + length;
  }
  ADD_FAILURE() << "no record " << int{opcode};
  return 0;
}

struct RecoveredFile {
  std::vector<std::uint64_t> log_times;  // of every message read back through the indexes
  std::vector<std::string> topics;       // of its channels
};

RecoveredFile read_recovered(const std::string& path) {
  const McapReader r(path);
  const auto v = r.verify();
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  RecoveredFile out;
  r.for_each_message({}, [&](const MessageView& m) { out.log_times.push_back(m.log_time_ns); });
  for (const auto& [id, channel] : r.channels()) out.topics.push_back(channel.topic);
  return out;
}

// A chunk header's uncompressed size is a claim of the file: a corrupt one is refused as a bad
// chunk, never allocated.
TEST(McapReader, RefusesAChunkWhoseHeaderClaimsAHugeUncompressedSize) {
  ScratchDir dir("huge_chunk");
  const std::string path = dir.file("a.mcap");
  {
    McapWriter w(path);
    write_three_channels(w, 9);
    w.close();
  }
  auto bytes = read_bytes(path);
  const auto chunk = McapReader(path).chunk_indexes().at(0);
  ASSERT_EQ(chunk.compression, "zstd");
  const std::uint64_t size_field = chunk.chunk_start_offset + 9 + 8 + 8;  // after the two times
  bytes[size_field + 6] = 0x04;                                           // 2^50 bytes and more
  write_bytes(dir.file("huge.mcap"), bytes, bytes.size());
  const McapReader reader(dir.file("huge.mcap"));
  EXPECT_THROW(reader.for_each_message({}, [](const MessageView&) {}), McapError);
  EXPECT_FALSE(reader.verify().ok());
}

// Writing nothing (an empty buffer, as for a chunk left without messages) keeps the running
// CRC: zlib would restart it for the null data() of an empty vector.
TEST(McapFormat, AnEmptyWriteKeepsTheRunningCrc) {
  ScratchDir dir("empty_write");
  recording::mcap::FileSink sink(dir.file("a.bin"));
  const std::vector<std::uint8_t> some = {1, 2, 3};
  sink.write(some);
  const std::uint32_t crc = sink.crc();
  ASSERT_NE(crc, 0u);
  sink.write(std::vector<std::uint8_t>{});
  EXPECT_EQ(sink.crc(), crc);
  sink.sync_and_close();
}

// The CRC-32 is zlib's, MCAP's: for every length around the widths a folding CRC works in (16, 64 and
// 256 bytes), from unaligned starts, and continued from a CRC of the bytes before.
TEST(McapFormat, TheCrcIsZlibsForEveryLengthStartAndContinuation) {
  std::mt19937 random(7);
  std::vector<std::uint8_t> bytes(3 * 4096 + 64);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(random());
  const auto zlib = [&](std::size_t from, std::size_t size) {
    return static_cast<std::uint32_t>(::crc32(0, bytes.data() + from, static_cast<uInt>(size)));
  };
  for (std::size_t size = 0; size <= 1100; ++size) {
    const std::size_t from = size % 61;
    ASSERT_EQ(recording::mcap::crc32(0, bytes.data() + from, size), zlib(from, size)) << size;
  }
  for (const std::size_t size : {4095u, 4096u, 4097u, 3 * 4096u + 63}) {
    ASSERT_EQ(recording::mcap::crc32(0, bytes.data() + 1, size - 1), zlib(1, size - 1)) << size;
    const std::uint32_t head = recording::mcap::crc32(0, bytes.data(), 1000);
    EXPECT_EQ(recording::mcap::crc32(head, bytes.data() + 1000, size - 1000), zlib(0, size)) << size;
  }
}

// A corrupt chunk in the middle (its records, or its length so that its end is lost) costs that
// chunk only: recovery continues at the next sound chunk and reports what it dropped.
TEST(McapRecover, ContinuesPastACorruptChunkToTheChunksAfterIt) {
  ScratchDir dir("recover_middle");
  const std::string path = dir.file("full.mcap");
  constexpr int kPerChunk = 30;
  constexpr int kChunks = 5;
  McapWriterOptions options;
  options.chunk_size_bytes = 1 << 24;
  std::vector<Written> written;
  {
    McapWriter w(path, options);
    written = write_three_channels(w, kPerChunk * kChunks, kPerChunk);
    w.close();
  }
  const auto bytes = read_bytes(path);
  const auto chunks = McapReader(path).chunk_indexes();
  ASSERT_EQ(chunks.size(), static_cast<std::size_t>(kChunks));
  const auto& bad = chunks[2];
  std::vector<std::uint64_t> expected;  // every log time but those of chunk 2
  for (std::size_t i = 0; i < written.size(); ++i) {
    if (i / kPerChunk != 2) expected.push_back(written[i].log_time);
  }

  struct Corruption {
    std::string what;
    std::uint64_t at;
    std::uint8_t mask;
    bool finished;  // the file keeps its summary (else it is cut after the last chunk, as a .part)
  };
  const std::vector<Corruption> corruptions = {
      {"records", inside_frame(bad), 0x5a, true},
      {"length", bad.chunk_start_offset + 1 + 4, 0x01, true},  // 4 GiB longer: its end is lost
      {"records of a .part", inside_frame(bad), 0x5a, false},
      {"length in a .part", bad.chunk_start_offset + 1 + 4, 0x01, false},
  };
  for (const auto& c : corruptions) {
    SCOPED_TRACE(c.what);
    auto damaged = bytes;
    damaged[c.at] ^= c.mask;
    const std::uint64_t size = c.finished ? damaged.size()
                                          : chunks.back().chunk_start_offset + chunks.back().chunk_length +
                                                chunks.back().message_index_length;
    const std::string in = dir.file("damaged.mcap.part");
    write_bytes(in, damaged, size);
    const std::string out = dir.file("damaged.mcap");
    const auto report = recording::recover(in, out);
    EXPECT_EQ(report.messages, expected.size());
    EXPECT_EQ(report.chunks, static_cast<std::uint64_t>(kChunks - 1));
    ASSERT_EQ(report.dropped.size(), 1u);
    EXPECT_EQ(report.dropped[0].begin, bad.chunk_start_offset);
    EXPECT_EQ(report.dropped[0].end, bad.chunk_start_offset + bad.chunk_length);
    EXPECT_EQ(report.dropped[0].chunks, 1u);
    EXPECT_EQ(report.dropped[0].messages, static_cast<std::uint64_t>(kPerChunk));  // its message indexes tell
    EXPECT_EQ(report.messages_dropped, static_cast<std::uint64_t>(kPerChunk));
    EXPECT_EQ(report.bytes_dropped, bad.chunk_length);
    EXPECT_EQ(read_recovered(out).log_times, expected);
  }
}

// A Schema record that does not parse, or parses into a malformed schema, is dropped with the
// channels that use it and their messages; the other channels and every chunk stay.
TEST(McapRecover, DropsACorruptSchemaWithTheChannelsThatUseIt) {
  ScratchDir dir("recover_schema");
  const std::string path = dir.file("full.mcap");
  {
    McapWriter w(path);
    const auto blob =
        w.add_schema("test::Blob", "omgidl", "module test { struct Blob { sequence<octet> d; }; };");
    const auto other = w.add_schema("test::Other", "omgidl", "module test { struct Other { long x; }; };");
    const std::uint16_t a = w.add_channel(blob, "a", "cdr", {});
    const std::uint16_t b = w.add_channel(other, "b", "cdr", {});
    const std::uint16_t c = w.add_channel(0, "c", "", {});
    const std::uint8_t byte = 7;
    for (std::uint64_t t = 0; t < 60; ++t) {
      w.write(t % 3 == 0 ? a : t % 3 == 1 ? b : c, 0, 1000 + t, 1000 + t, &byte, 1);
      if (t % 20 == 19) w.flush();
    }
    w.close();
  }
  const auto bytes = read_bytes(path);
  const std::uint64_t schema = record_offset(bytes, 0x03);  // test::Blob
  // Schema content: u16 id, u32 name length, name, u32 encoding length, encoding, u32 data length, data.
  const std::uint64_t name_length = schema + 9 + 2;
  const std::uint64_t data_text = name_length + 4 + 10 + 4 + 6 + 4;
  struct Corruption {
    std::string what;
    std::uint64_t at;
    std::uint8_t value;
    std::string reason;  // expected in the report
  };
  const std::vector<Corruption> corruptions = {
      {"name length", name_length + 3, 0x40, "is missing"},  // runs past the record: unreadable
      {"schema text", data_text + 3, 0x00, "was dropped"},   // parses, but the IDL is not text
      {"name", name_length + 4, 0x00, "was dropped"},        // a name that is not text
  };
  for (const auto& c : corruptions) {
    SCOPED_TRACE(c.what);
    auto damaged = bytes;
    damaged[c.at] = c.value;
    const std::string in = dir.file("damaged.mcap");
    write_bytes(in, damaged, damaged.size());
    const std::string out = dir.file("recovered.mcap");
    const auto report = recording::recover(in, out);
    EXPECT_EQ(report.messages, 40u);
    EXPECT_EQ(report.chunks, 3u);
    EXPECT_EQ(report.messages_dropped, 20u);
    const auto recovered = read_recovered(out);
    EXPECT_EQ(recovered.topics, (std::vector<std::string>{"b", "c"}));
    EXPECT_EQ(recovered.log_times.size(), 40u);
    bool channel_reported = false;
    for (const auto& line : report.dropped_records) {
      if (line.find("channel 1 (a) refers to schema 1, which " + c.reason) != std::string::npos)
        channel_reported = true;
    }
    EXPECT_TRUE(channel_reported) << ::testing::PrintToString(report.dropped_records);
    const McapReader r(out);
    EXPECT_EQ(r.schemas().size(), 1u);
    EXPECT_EQ(r.schemas().begin()->second.name, "test::Other");
  }
}

TEST(IdlSchema, InlinesIncludesOnceInDependencyOrderWithoutPreprocessorLines) {
  const std::string idl = recording::omgidl_schema("naoloop::msg::CalibrationSample");
  EXPECT_EQ(idl.find('#'), std::string::npos);
  const auto count = [&](const std::string& pattern) {
    const std::regex re(pattern);
    return std::distance(std::sregex_iterator(idl.begin(), idl.end(), re), std::sregex_iterator());
  };
  EXPECT_EQ(count(R"(struct\s+CameraImage\s*\{)"), 1);
  EXPECT_EQ(count(R"(struct\s+MarkerDetection\s*\{)"), 1);
  EXPECT_EQ(count(R"(struct\s+CalibrationSample\s*\{)"), 1);
  const auto camera = idl.find("---- camera.idl");
  const auto marker = idl.find("---- marker.idl");
  const auto calibration = idl.find("---- calibration.idl");
  ASSERT_NE(camera, std::string::npos);
  EXPECT_LT(camera, marker);
  EXPECT_LT(marker, calibration);

  const std::string joints = recording::omgidl_schema("naoloop::msg::JointState");
  EXPECT_NE(joints.find("struct JointState"), std::string::npos);
  EXPECT_EQ(joints.find("CameraImage"), std::string::npos);
  EXPECT_THROW(recording::omgidl_schema("naoloop::msg::NoSuchType"), std::invalid_argument);

  const std::vector<recording::IdlFile> cycle = {{"a.idl", "#include \"b.idl\"\n"},
                                                 {"b.idl", "#include \"a.idl\"\n"}};
  EXPECT_THROW(recording::self_contained_idl("a.idl", cycle), std::invalid_argument);
  const std::vector<recording::IdlFile> missing = {{"a.idl", "#include \"gone.idl\"\n"}};
  EXPECT_THROW(recording::self_contained_idl("a.idl", missing), std::invalid_argument);
}

TEST(IdlSchema, EmbedsTheProjectsIdlFilesAsBuilt) {
  const auto& files = recording::embedded_idl_files();
  std::size_t on_disk = 0;
  for (const auto& entry : test::fs::directory_iterator(std::string(NAOLOOP_SOURCE_DIR) + "/idl")) {
    if (entry.path().extension() != ".idl") continue;
    ++on_disk;
    const auto it = std::find_if(files.begin(), files.end(),
                                 [&](const auto& f) { return f.name == entry.path().filename().string(); });
    ASSERT_NE(it, files.end()) << entry.path();
    const auto text = read_bytes(entry.path().string());
    EXPECT_EQ(it->text, std::string(text.begin(), text.end())) << entry.path();
  }
  EXPECT_EQ(files.size(), on_disk);
}

TEST(CdrDecode, DecodesRecordedMessagesIntoTheGeneratedType) {
  ScratchDir dir("decode");
  const std::string path = dir.file("a.mcap");
  {
    McapWriter w(path);
    const auto schema = w.add_schema("naoloop::msg::JointState", "omgidl",
                                     recording::omgidl_schema("naoloop::msg::JointState"));
    const auto channel = w.add_channel(schema, "naoloop/joint_state", "cdr", {});
    for (int i = 0; i < 20; ++i) {
      const auto bytes = recording::encode_cdr(test::joint_state(i));
      w.write(channel, static_cast<std::uint32_t>(i), 100 + static_cast<unsigned>(i), 100, bytes.data(),
              bytes.size());
    }
    w.close();
  }
  const McapReader r(path);
  const auto all = recording::read_all<msg::JointStatePubSubType>(r, "naoloop/joint_state");
  ASSERT_EQ(all.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(all[i] == test::joint_state(i)) << i;
  EXPECT_TRUE(recording::read_all<msg::JointStatePubSubType>(r, "naoloop/none").empty());
  EXPECT_THROW(recording::read_all<msg::InertialStatePubSubType>(r, "naoloop/joint_state"), McapError);
}

// Every project type written by this library, read and decoded by @mcap/core and
// @foxglove/omgidl-serialization against the recorded IDL.
TEST(NodeChecker, ReadsAndDecodesEveryProjectTypeAsWritten) {
  const std::string missing = test::node_checker_missing();
  if (!missing.empty()) GTEST_SKIP() << missing;
  ScratchDir dir("node");
  const std::string path = dir.file("all.mcap");
  constexpr int kN = 12;
  {
    McapWriterOptions options;
    options.chunk_size_bytes = 8192;
    McapWriter w(path, options);
    std::map<std::string, std::uint16_t> channels;
    std::uint64_t t = 1'700'000'000'000'000'000ull;
    const auto put = [&](const std::string& topic, const std::string& type,
                         const std::vector<std::uint8_t>& bytes, int i) {
      if (channels.count(topic) == 0) {
        const auto schema = w.add_schema(type, "omgidl", recording::omgidl_schema(type));
        channels[topic] = w.add_channel(schema, topic, "cdr", {{"reliability", "RELIABLE"}});
      }
      t += 1000;
      w.write(channels[topic], static_cast<std::uint32_t>(i), t, t - 10, bytes.data(), bytes.size());
    };
    for (int i = 0; i < kN; ++i) {
      put("naoloop/joint_state", "naoloop::msg::JointState", recording::encode_cdr(test::joint_state(i)), i);
      put("naoloop/inertial_state", "naoloop::msg::InertialState",
          recording::encode_cdr(test::inertial_state(i)), i);
      put("naoloop/camera_image", "naoloop::msg::CameraImage", recording::encode_cdr(test::camera_image(i)),
          i);
      put("naoloop/marker_detection", "naoloop::msg::MarkerDetection",
          recording::encode_cdr(test::marker_detection(i)), i);
      put("naoloop/calibration_command", "naoloop::msg::CalibrationCommand",
          recording::encode_cdr(test::calibration_command(i)), i);
      put("naoloop/calibration_sample", "naoloop::msg::CalibrationSample",
          recording::encode_cdr(test::calibration_sample(i)), i);
      put("naoloop/calibration_status", "naoloop::msg::CalibrationStatus",
          recording::encode_cdr(test::calibration_status(i)), i);
      put("naoloop/calibration_offsets", "naoloop::msg::CalibrationOffsets",
          recording::encode_cdr(test::calibration_offsets(i)), i);
    }
    w.close();
  }
  const auto report = test::run_node_checker(path);
  ASSERT_TRUE(report["ok"].get<bool>()) << report["errors"].dump(2);
  EXPECT_EQ(report["header"]["library"], "naoloop");
  EXPECT_EQ(report["statistics"]["message_count"], std::to_string(8 * kN));
  EXPECT_EQ(report["checks"]["data_section_crc"], "ok");
  EXPECT_GT(report["checks"]["message_index_entries"].get<int>(), 0);
  const auto& topics = report["topics"];
  ASSERT_EQ(topics.size(), 8u);
  const auto decoded = [&](const std::string& topic, int i) -> const test::json& {
    return topics[topic]["decoded"][static_cast<std::size_t>(i)]["message"];
  };
  for (const auto& [topic, entry] : topics.items()) {
    EXPECT_EQ(entry["count"], kN) << topic;
    EXPECT_EQ(entry["schema_encoding"], "omgidl") << topic;
    EXPECT_EQ(entry["message_encoding"], "cdr") << topic;
    EXPECT_EQ(entry["decode_errors"], 0) << topic;
  }
  for (int i = 0; i < kN; ++i) {
    SCOPED_TRACE("sample " + std::to_string(i));
    test::expect_decoded(decoded("naoloop/joint_state", i), test::joint_state(i));
    test::expect_decoded(decoded("naoloop/inertial_state", i), test::inertial_state(i));
    test::expect_decoded(decoded("naoloop/camera_image", i), test::camera_image(i));
    test::expect_decoded(decoded("naoloop/marker_detection", i), test::marker_detection(i));
    test::expect_decoded(decoded("naoloop/calibration_command", i), test::calibration_command(i));
    test::expect_decoded(decoded("naoloop/calibration_sample", i), test::calibration_sample(i));
    test::expect_decoded(decoded("naoloop/calibration_status", i), test::calibration_status(i));
    test::expect_decoded(decoded("naoloop/calibration_offsets", i), test::calibration_offsets(i));
  }
}

// A fast level's chunks are ordinary zstd frames: the independent reader decodes them.
TEST(NodeChecker, ReadsAFileWrittenAtTheFastestZstdLevel) {
  const std::string missing = test::node_checker_missing();
  if (!missing.empty()) GTEST_SKIP() << missing;
  ScratchDir dir("node-fast");
  const std::string path = dir.file("fast.mcap");
  constexpr int kN = 6;
  {
    McapWriterOptions options;
    options.zstd_level = recording::kMinZstdLevel;
    McapWriter w(path, options);
    const auto schema = w.add_schema("naoloop::msg::CameraImage", "omgidl",
                                     recording::omgidl_schema("naoloop::msg::CameraImage"));
    const auto channel = w.add_channel(schema, "naoloop/camera_image", "cdr", {});
    for (int i = 0; i < kN; ++i) {
      const auto bytes = recording::encode_cdr(test::camera_image(i));
      w.write(channel, static_cast<std::uint32_t>(i), 1000u + i, 1000u + i, bytes.data(), bytes.size());
    }
    w.close();
  }
  const auto report = test::run_node_checker(path);
  ASSERT_TRUE(report["ok"].get<bool>()) << report["errors"].dump(2);
  EXPECT_EQ(report["checks"]["data_section_crc"], "ok");
  const auto& images = report["topics"]["naoloop/camera_image"];
  ASSERT_EQ(images["count"], kN);
  EXPECT_EQ(images["decode_errors"], 0);
  for (int i = 0; i < kN; ++i) {
    test::expect_decoded(images["decoded"][static_cast<std::size_t>(i)]["message"], test::camera_image(i));
  }
}

// The chunk pipeline: chunks compressed on worker threads are written in the order they were
// filled, so the file is byte for byte the one a writer compressing on its own thread writes.
TEST(McapWriter, ChunksCompressedOnWorkerThreadsMakeTheSameFileAsOneThread) {
  ScratchDir dir("pipeline");
  auto write_file = [&](const std::string& name, int threads) {
    McapWriterOptions options;
    options.chunk_size_bytes = 1024;  // about 80 chunks: many in flight at once
    options.compression_threads = threads;
    options.chunks_in_flight = 3;
    const std::string path = dir.file(name);
    McapWriter w(path, options);
    write_three_channels(w, 2000, 700);  // flushes in the middle as well
    w.close();
    return path;
  };
  const std::string inline_path = write_file("inline.mcap", 0);
  const std::string pipelined_path = write_file("pipelined.mcap", 3);
  const McapReader r(pipelined_path);
  EXPECT_GT(r.chunk_indexes().size(), 50u);
  const auto v = r.verify();
  EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
  EXPECT_EQ(v.messages, 2000u);
  std::uint64_t sequence = 0;
  r.for_each_message({}, [&](const MessageView& m) { EXPECT_EQ(m.sequence, sequence++); });
  EXPECT_EQ(sequence, 2000u);
  EXPECT_EQ(read_bytes(pipelined_path), read_bytes(inline_path));
}

// Payloads handed over (write with a vector, copied into the chunk by a compression worker) make
// the same file byte for byte as payloads copied in by the caller, mixed with copied ones, with
// chunks compressed on workers, on the caller's thread, or stored uncompressed.
TEST(McapWriter, HandedOverPayloadsMakeTheSameFileAsCopiedOnes) {
  ScratchDir dir("moved");
  std::mt19937 random(9);
  std::vector<std::vector<std::uint8_t>> payloads;
  for (int i = 0; i < 300; ++i) {
    std::vector<std::uint8_t> bytes(i % 5 == 0 ? 20'000 + static_cast<std::size_t>(i) * 7 : i % 40);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(random() % 64);
    payloads.push_back(std::move(bytes));
  }
  for (const int level : {1, 0}) {
    for (const int threads : {0, 2}) {
      std::vector<std::vector<std::uint8_t>> files;
      for (const bool hand_over : {false, true}) {
        McapWriterOptions options;
        options.zstd_level = level;
        options.compression_threads = threads;
        options.chunk_size_bytes = 64 << 10;  // about twenty chunks
        const std::string path = dir.file("f" + std::to_string(level) + std::to_string(threads) +
                                          (hand_over ? "moved.mcap" : "copied.mcap"));
        McapWriter w(path, options);
        const auto schema =
            w.add_schema("test::Blob", "omgidl", "module test { struct Blob { sequence<octet> d; }; };");
        const auto channel = w.add_channel(schema, "blob", "cdr", {});
        for (std::size_t i = 0; i < payloads.size(); ++i) {
          const auto n = static_cast<std::uint32_t>(i);
          if (hand_over && i % 3 != 1) {  // every third copied in between
            w.write(channel, n, 1000 + i, 999 + i, std::vector<std::uint8_t>(payloads[i]));
          } else {
            w.write(channel, n, 1000 + i, 999 + i, payloads[i].data(), payloads[i].size());
          }
          if (i == 150) w.flush();
        }
        w.close();
        const auto v = McapReader(path).verify();
        EXPECT_TRUE(v.ok()) << (v.problems.empty() ? "" : v.problems.front());
        EXPECT_EQ(v.messages, payloads.size());
        files.push_back(read_bytes(path));
      }
      EXPECT_EQ(files[0], files[1]) << "level " << level << ", " << threads << " threads";
    }
  }
  const McapReader r(dir.file("f12moved.mcap"));
  std::size_t i = 0;
  r.for_each_message({}, [&](const MessageView& m) {
    ASSERT_LT(i, payloads.size());
    EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), payloads[i]);
    ++i;
  });
  EXPECT_EQ(i, payloads.size());
}

// A channel added while a chunk is still being compressed is written after that chunk: the file's
// order is the order of the calls (a slow level keeps the chunk on its worker long enough).
TEST(McapWriter, AChannelAddedWhileAChunkCompressesFollowsThatChunk) {
  ScratchDir dir("record-order");
  std::mt19937 random(9);
  std::vector<std::uint8_t> image(1 << 20);
  for (auto& b : image) b = static_cast<std::uint8_t>(random() % 32);
  McapWriterOptions options;
  options.zstd_level = 12;
  options.chunk_size_bytes = 512 << 10;
  const std::string path = dir.file("order.mcap");
  {
    McapWriter w(path, options);
    const auto schema =
        w.add_schema("test::Image", "omgidl", "module test { struct Image { sequence<octet> d; }; };");
    const auto camera = w.add_channel(schema, "image", "cdr", {});
    w.write(camera, 0, 1000, 1000, image.data(), image.size());  // fills a chunk: handed to a worker
    w.add_channel(schema, "late-topic", "cdr", {});
    w.close();
  }
  const McapReader r(path);
  ASSERT_EQ(r.chunk_indexes().size(), 1u);
  const auto bytes = read_bytes(path);
  const std::string topic = "late-topic";
  const auto found = std::search(bytes.begin(), bytes.end(), topic.begin(), topic.end());
  ASSERT_NE(found, bytes.end());
  const auto& chunk = r.chunk_indexes()[0];
  EXPECT_GE(static_cast<std::uint64_t>(found - bytes.begin()),
            chunk.chunk_start_offset + chunk.chunk_length + chunk.message_index_length);
}

// Chunks of camera-sized messages (300 KB and more: the sink writes them with direct I/O where the
// file system takes it) make the same file as through the page cache, and after a flush the .part
// file recovers every message while the writer runs on, as a kill -9 would leave it.
TEST(McapWriter, DirectIoMakesTheSameFileAndKeepsEveryChunkInThePartFile) {
  ScratchDir dir("direct-io");
  std::mt19937 random(5);
  std::vector<std::vector<std::uint8_t>> images;
  for (int i = 0; i < 9; ++i) {
    std::vector<std::uint8_t> image(300'000 + static_cast<std::size_t>(i) * 1237);
    for (auto& b : image) b = static_cast<std::uint8_t>(random() % 32);
    images.push_back(std::move(image));
  }
  std::vector<std::vector<std::uint8_t>> files;
  for (const bool direct : {true, false}) {
    McapWriterOptions options;
    options.chunk_size_bytes = 700 << 10;  // about two images a chunk
    options.direct_io = direct;
    const std::string path = dir.file(direct ? "direct.mcap" : "buffered.mcap");
    McapWriter w(path, options);
    const auto schema =
        w.add_schema("test::Image", "omgidl", "module test { struct Image { sequence<octet> d; }; };");
    const auto camera = w.add_channel(schema, "image", "cdr", {});
    for (std::size_t i = 0; i < images.size(); ++i) {
      if (i == 4) w.add_channel(schema, "image2", "cdr", {});  // a small record between chunks
      w.write(camera, static_cast<std::uint32_t>(i), 1000 + i, 1000 + i, images[i].data(), images[i].size());
      if (i == 6) {
        w.flush();
        const std::string copy = dir.file(direct ? "killed-direct.mcap.part" : "killed-buffered.mcap.part");
        test::fs::copy_file(path + ".part", copy);
        const auto report = recording::recover(copy, copy + ".mcap");
        EXPECT_EQ(report.messages, 7u) << (direct ? "direct" : "buffered");
      }
    }
    w.close();
    const McapReader r(path);
    EXPECT_TRUE(r.verify().ok());
    std::size_t i = 0;
    r.for_each_message({}, [&](const MessageView& m) {
      ASSERT_LT(i, images.size());
      EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), images[i]) << "image " << i;
      ++i;
    });
    EXPECT_EQ(i, images.size());
    files.push_back(read_bytes(path));
  }
  EXPECT_EQ(files[0], files[1]);
}

// A camera-like image: a smooth scene with sensor noise, Y and UV bytes interleaved (YUV422).
std::vector<std::uint8_t> noisy_yuv422_image(unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<std::uint8_t> image(320 * 240 * 2);
  for (std::size_t p = 0; p < image.size(); p += 2) {
    const double x = static_cast<double>((p / 2) % 320);
    const double luma = 60 + 0.4 * x + noise(random);
    image[p] = static_cast<std::uint8_t>(std::clamp(luma, 0.0, 255.0));
    image[p + 1] = static_cast<std::uint8_t>(120 + static_cast<int>(x) / 64);
  }
  return image;
}

// zstd's fast levels would store such images' literals raw (little gain left); the writer keeps them
// Huffman-coded, so a fast level compresses them nearly as well as level 1. Both read back.
TEST(McapWriter, FastLevelsStillEntropyCodeNoisyCameraImages) {
  ScratchDir dir("fast-level");
  std::vector<std::vector<std::uint8_t>> images;
  for (unsigned i = 0; i < 12; ++i) images.push_back(noisy_yuv422_image(i));
  const auto compression = [&](int level) {
    McapWriterOptions options;
    options.zstd_level = level;
    options.chunk_size_bytes = 512 << 10;
    const std::string path = dir.file("level" + std::to_string(level) + ".mcap");
    {
      McapWriter w(path, options);
      const auto schema =
          w.add_schema("test::Image", "omgidl", "module test { struct Image { sequence<octet> d; }; };");
      const auto channel = w.add_channel(schema, "image", "cdr", {});
      for (std::size_t i = 0; i < images.size(); ++i) {
        w.write(channel, static_cast<std::uint32_t>(i), 1000 + i, 1000 + i, images[i].data(),
                images[i].size());
      }
      w.close();
    }
    const McapReader r(path);
    std::uint64_t stored = 0;
    std::uint64_t uncompressed = 0;
    for (const auto& c : r.chunk_indexes()) {
      EXPECT_EQ(c.compression, level == 0 ? "" : "zstd");
      stored += c.compressed_size;
      uncompressed += c.uncompressed_size;
    }
    std::size_t i = 0;
    r.for_each_message({}, [&](const MessageView& m) {
      ASSERT_LT(i, images.size());
      EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), images[i]) << "image " << i;
      ++i;
    });
    EXPECT_EQ(i, images.size());
    EXPECT_TRUE(r.verify().ok());
    return static_cast<double>(uncompressed) / static_cast<double>(stored);
  };
  const double level_1 = compression(1);
  const double fast = compression(-5);
  const double fastest = compression(recording::kMinZstdLevel);
  EXPECT_DOUBLE_EQ(compression(0), 1.0);
  EXPECT_GT(level_1, 1.3);
  EXPECT_GT(fast, 1.25) << "level 1: " << level_1;
  EXPECT_GT(fastest, 1.2) << "level 1: " << level_1;
}

TEST(McapWriter, RefusesAZstdLevelOutsideTheRangeNamingIt) {
  ScratchDir dir("bad-level");
  for (const int level : {recording::kMinZstdLevel - 1, 20}) {
    McapWriterOptions options;
    options.zstd_level = level;
    try {
      McapWriter w(dir.file("bad.mcap"), options);
      ADD_FAILURE() << "level " << level << " accepted";
    } catch (const McapError& e) {
      EXPECT_NE(std::string(e.what()).find("zstd level " + std::to_string(level)), std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.mcap.part")));
  }
}

// Crash safety with the pipeline: once flush() returns, every chunk so far is in the .part file,
// so a recorder killed at that moment loses nothing written before it.
TEST(McapWriter, AfterAFlushThePartFileRecoversEveryMessageWhileTheWriterRuns) {
  ScratchDir dir("pipeline-crash");
  McapWriterOptions options;
  options.chunk_size_bytes = 512;
  options.compression_threads = 2;
  const std::string path = dir.file("live.mcap");
  McapWriter w(path, options);
  const auto written = write_three_channels(w, 900);
  w.flush();
  const std::string copy = dir.file("killed.mcap.part");
  test::fs::copy_file(path + ".part", copy);  // the file as a kill -9 now would leave it
  const auto report = recording::recover(copy, dir.file("recovered.mcap"));
  EXPECT_EQ(report.messages, written.size());
  const McapReader r(dir.file("recovered.mcap"));
  std::size_t i = 0;
  r.for_each_message({}, [&](const MessageView& m) {
    ASSERT_LT(i, written.size());
    EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), written[i].data);
    ++i;
  });
  EXPECT_EQ(i, written.size());
  w.close();
}

}  // namespace
}  // namespace naoloop
