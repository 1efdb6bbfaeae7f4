#include "platform/recording/mcap_format.h"

#include <isa-l/crc.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "platform/recording/file_sink.h"

namespace naoloop::recording::mcap {

// --- RecordBuilder ---

std::size_t RecordBuilder::begin(Opcode opcode) {
  const std::size_t start = out_.size();
  u8(static_cast<std::uint8_t>(opcode));
  u64(0);  // content length, filled in by end()
  return start;
}

void RecordBuilder::end(std::size_t record_start) {
  const std::uint64_t length = out_.size() - record_start - kRecordPrefixSize;
  for (int i = 0; i < 8; ++i) out_[record_start + 1 + i] = static_cast<std::uint8_t>(length >> (8 * i));
}

void RecordBuilder::le(std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void RecordBuilder::raw(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out_.insert(out_.end(), p, p + size);
}

void RecordBuilder::string(std::string_view s) {
  u32(static_cast<std::uint32_t>(s.size()));
  raw(s.data(), s.size());
}

void RecordBuilder::string_map(const std::map<std::string, std::string>& map) {
  const std::size_t length_at = out_.size();
  u32(0);
  for (const auto& [key, value] : map) {
    string(key);
    string(value);
  }
  const auto length = static_cast<std::uint32_t>(out_.size() - length_at - 4);
  for (int i = 0; i < 4; ++i) out_[length_at + i] = static_cast<std::uint8_t>(length >> (8 * i));
}

void RecordBuilder::u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& map) {
  u32(static_cast<std::uint32_t>(map.size() * 10));
  for (const auto& [key, value] : map) {
    u16(key);
    u64(value);
  }
}

// --- ByteReader ---

const std::uint8_t* ByteReader::take(std::size_t n) {
  if (n > remaining()) {
    throw McapError("record field of " + std::to_string(n) + " bytes runs past the end (" +
                    std::to_string(remaining()) + " left)");
  }
  const std::uint8_t* p = data_ + offset_;
  offset_ += n;
  return p;
}

std::uint8_t ByteReader::u8() { return *take(1); }

std::uint64_t ByteReader::le(int bytes) {
  const std::uint8_t* p = take(static_cast<std::size_t>(bytes));
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::string ByteReader::string() {
  const std::uint32_t n = u32();
  const auto* p = take(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::map<std::string, std::string> ByteReader::string_map() {
  const std::uint32_t n = u32();
  ByteReader entries(take(n), n);
  std::map<std::string, std::string> out;
  while (entries.remaining() > 0) {
    std::string key = entries.string();
    out[std::move(key)] = entries.string();
  }
  return out;
}

std::map<std::uint16_t, std::uint64_t> ByteReader::u16_u64_map() {
  const std::uint32_t n = u32();
  ByteReader entries(take(n), n);
  std::map<std::uint16_t, std::uint64_t> out;
  while (entries.remaining() > 0) {
    const std::uint16_t key = entries.u16();
    out[key] = entries.u64();
  }
  return out;
}

// --- records ---

void append_header(Bytes& out, const Header& header) {
  RecordBuilder b(out);
  const auto start = b.begin(Opcode::kHeader);
  b.string(header.profile);
  b.string(header.library);
  b.end(start);
}

void append_schema(Bytes& out, const Schema& schema) {
  RecordBuilder b(out);
  const auto start = b.begin(Opcode::kSchema);
  b.u16(schema.id);
  b.string(schema.name);
  b.string(schema.encoding);
  b.string(schema.data);
  b.end(start);
}

void append_channel(Bytes& out, const Channel& channel) {
  RecordBuilder b(out);
  const auto start = b.begin(Opcode::kChannel);
  b.u16(channel.id);
  b.u16(channel.schema_id);
  b.string(channel.topic);
  b.string(channel.message_encoding);
  b.string_map(channel.metadata);
  b.end(start);
}

std::size_t append_message_head(ChunkBytes& out, std::uint16_t channel_id, std::uint32_t sequence,
                                std::uint64_t log_time, std::uint64_t publish_time, std::size_t size) {
  constexpr std::size_t kHead = 1 + 8 + 2 + 4 + 8 + 8;  // opcode, length, channel, sequence, 2 times
  std::uint8_t head[kHead];
  const auto put = [&head](std::size_t at, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) head[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  head[0] = static_cast<std::uint8_t>(Opcode::kMessage);
  put(1, kHead - 9 + size, 8);
  put(9, channel_id, 2);
  put(11, sequence, 4);
  put(15, log_time, 8);
  put(23, publish_time, 8);
  const std::size_t at = out.size();
  out.resize(at + kHead + size);  // not zeroed (ChunkAllocator): the head now, the data by the caller
  std::memcpy(out.data() + at, head, kHead);
  return at + kHead;
}

std::uint32_t append_message(ChunkBytes& out, std::uint16_t channel_id, std::uint32_t sequence,
                             std::uint64_t log_time, std::uint64_t publish_time, const std::uint8_t* data,
                             std::size_t size, std::uint32_t crc) {
  const std::size_t head_at = out.size();
  const std::size_t data_at = append_message_head(out, channel_id, sequence, log_time, publish_time, size);
  crc = crc32(crc, out.data() + head_at, data_at - head_at);
  return copy_with_crc32(out.data() + data_at, data, size, crc);
}

void append_message_index(Bytes& out, std::uint16_t channel_id, const std::vector<IndexEntry>& entries) {
  RecordBuilder b(out);
  const auto start = b.begin(Opcode::kMessageIndex);
  b.u16(channel_id);
  b.u32(static_cast<std::uint32_t>(entries.size() * 16));
  for (const auto& [time, offset] : entries) {
    b.u64(time);
    b.u64(offset);
  }
  b.end(start);
}

void append_chunk_head(Bytes& out, std::uint64_t start_time, std::uint64_t end_time,
                       std::uint64_t uncompressed_size, std::uint32_t uncompressed_crc,
                       const std::string& compression, std::uint64_t records_size) {
  RecordBuilder b(out);
  b.u8(static_cast<std::uint8_t>(Opcode::kChunk));
  b.u64(8 + 8 + 8 + 4 + 4 + compression.size() + 8 + records_size);
  b.u64(start_time);
  b.u64(end_time);
  b.u64(uncompressed_size);
  b.u32(uncompressed_crc);
  b.string(compression);
  b.u64(records_size);
}

namespace {

void append_chunk_index(Bytes& out, const ChunkIndex& index) {
  RecordBuilder b(out);
  const auto start = b.begin(Opcode::kChunkIndex);
  b.u64(index.message_start_time);
  b.u64(index.message_end_time);
  b.u64(index.chunk_start_offset);
  b.u64(index.chunk_length);
  b.u16_u64_map(index.message_index_offsets);
  b.u64(index.message_index_length);
  b.string(index.compression);
  b.u64(index.compressed_size);
  b.u64(index.uncompressed_size);
  b.end(start);
}

void append_statistics(Bytes& out, const Statistics& s) {
  RecordBuilder b(out);
  const auto start = b.begin(Opcode::kStatistics);
  b.u64(s.message_count);
  b.u16(s.schema_count);
  b.u32(s.channel_count);
  b.u32(s.attachment_count);
  b.u32(s.metadata_count);
  b.u32(s.chunk_count);
  b.u64(s.message_start_time);
  b.u64(s.message_end_time);
  b.u16_u64_map(s.channel_message_counts);
  b.end(start);
}

}  // namespace

Header parse_header(ByteReader r) {
  Header h;
  h.profile = r.string();
  h.library = r.string();
  return h;
}

Schema parse_schema(ByteReader r) {
  Schema s;
  s.id = r.u16();
  s.name = r.string();
  s.encoding = r.string();
  s.data = r.string();
  return s;
}

Channel parse_channel(ByteReader r) {
  Channel c;
  c.id = r.u16();
  c.schema_id = r.u16();
  c.topic = r.string();
  c.message_encoding = r.string();
  c.metadata = r.string_map();
  return c;
}

ChunkIndex parse_chunk_index(ByteReader r) {
  ChunkIndex c;
  c.message_start_time = r.u64();
  c.message_end_time = r.u64();
  c.chunk_start_offset = r.u64();
  c.chunk_length = r.u64();
  c.message_index_offsets = r.u16_u64_map();
  c.message_index_length = r.u64();
  c.compression = r.string();
  c.compressed_size = r.u64();
  c.uncompressed_size = r.u64();
  return c;
}

Statistics parse_statistics(ByteReader r) {
  Statistics s;
  s.message_count = r.u64();
  s.schema_count = r.u16();
  s.channel_count = r.u32();
  s.attachment_count = r.u32();
  s.metadata_count = r.u32();
  s.chunk_count = r.u32();
  s.message_start_time = r.u64();
  s.message_end_time = r.u64();
  s.channel_message_counts = r.u16_u64_map();
  return s;
}

ChunkHeader parse_chunk(ByteReader r) {
  ChunkHeader c;
  c.message_start_time = r.u64();
  c.message_end_time = r.u64();
  c.uncompressed_size = r.u64();
  c.uncompressed_crc = r.u32();
  c.compression = r.string();
  c.records_size = r.u64();
  c.records = r.take(c.records_size);
  return c;
}

namespace {

// Decompresses zstd frames, growing the output as it is produced: the size a file claims is a
// limit, never an allocation, so a corrupt header cannot make a reader take gigabytes. Returns at
// most `limit` + 1 bytes (more than `limit` is the caller's size mismatch).
Bytes zstd_decompress(const std::uint8_t* data, std::size_t size, std::uint64_t limit) {
  const std::unique_ptr<ZSTD_DCtx, std::size_t (*)(ZSTD_DCtx*)> context(ZSTD_createDCtx(), ZSTD_freeDCtx);
  if (!context) throw McapError("cannot create a zstd context");
  const std::uint64_t capacity = limit + 1;
  Bytes out(static_cast<std::size_t>(
      std::min<std::uint64_t>(capacity, std::max<std::uint64_t>(size * 4, 1 << 16))));
  ZSTD_inBuffer in{data, size, 0};
  std::size_t produced = 0;
  while (true) {
    ZSTD_outBuffer o{out.data(), out.size(), produced};
    const std::size_t hint = ZSTD_decompressStream(context.get(), &o, &in);
    if (ZSTD_isError(hint))
      throw McapError(std::string("zstd chunk does not decompress: ") + ZSTD_getErrorName(hint));
    produced = o.pos;
    if (in.pos == in.size && hint == 0) break;  // every frame complete
    if (produced == out.size()) {
      if (out.size() >= capacity) break;  // more than `limit`
      out.resize(static_cast<std::size_t>(
          std::min<std::uint64_t>(capacity, 2 * static_cast<std::uint64_t>(out.size()))));
    } else if (in.pos == in.size) {
      throw McapError("zstd chunk ends inside a frame");
    }
  }
  out.resize(produced);
  return out;
}

}  // namespace

Bytes decompress_chunk(const ChunkHeader& chunk) {
  Bytes out;
  if (chunk.compression.empty()) {
    out.assign(chunk.records, chunk.records + chunk.records_size);
  } else if (chunk.compression == "zstd") {
    out = zstd_decompress(chunk.records, chunk.records_size, chunk.uncompressed_size);
  } else {
    throw McapError("unsupported chunk compression '" + chunk.compression + "'");
  }
  if (out.size() != chunk.uncompressed_size) {
    throw McapError("chunk decompresses to " + std::to_string(out.size()) + " bytes, its header says " +
                    std::to_string(chunk.uncompressed_size));
  }
  if (chunk.uncompressed_crc != 0) {
    const std::uint32_t crc = crc32(0, out.data(), out.size());
    if (crc != chunk.uncompressed_crc) {
      throw McapError("chunk CRC mismatch: computed " + std::to_string(crc) + ", recorded " +
                      std::to_string(chunk.uncompressed_crc));
    }
  }
  return out;
}

std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t size) {
  if (size == 0) return crc;  // an empty vector's data() may be null
  // ISA-L's reflected CRC-32 is zlib's (the same init and final inversion), folded 512 bits at a time
  // where the processor has VPCLMULQDQ: about 3.5x libdeflate's on the development machine.
  return ::crc32_gzip_refl(crc, static_cast<const unsigned char*>(data), size);
}

std::uint32_t copy_with_crc32(std::uint8_t* dst, const void* src, std::size_t size, std::uint32_t crc) {
  constexpr std::size_t kBlock = 64 << 10;  // well inside the first two cache levels
  const auto* from = static_cast<const std::uint8_t*>(src);
  for (std::size_t done = 0; done < size;) {
    const std::size_t n = std::min(kBlock, size - done);
    std::memcpy(dst + done, from + done, n);
    crc = crc32(crc, dst + done, n);
    done += n;
  }
  return crc;
}

std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::size_t size_b) {
  return static_cast<std::uint32_t>(::crc32_combine64(crc_a, crc_b, static_cast<z_off64_t>(size_b)));
}

// --- the tail ---

void write_tail(FileSink& sink, const SummaryState& state) {
  {
    Bytes data_end;
    RecordBuilder b(data_end);
    const auto start = b.begin(Opcode::kDataEnd);
    b.u32(sink.crc());
    b.end(start);
    sink.write(data_end);
  }
  const std::uint64_t summary_start = sink.offset();
  sink.reset_crc();

  struct Group {
    Opcode opcode;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  Bytes summary;
  const auto group = [&](Opcode opcode, auto&& append_all) {
    const std::size_t before = summary.size();
    append_all();
    if (summary.size() > before) groups.push_back({opcode, summary_start + before, summary.size() - before});
  };
  group(Opcode::kSchema, [&] {
    for (const auto& [id, schema] : state.schemas) append_schema(summary, schema);
  });
  group(Opcode::kChannel, [&] {
    for (const auto& [id, channel] : state.channels) append_channel(summary, channel);
  });
  group(Opcode::kChunkIndex, [&] {
    for (const auto& index : state.chunk_indexes) append_chunk_index(summary, index);
  });
  group(Opcode::kStatistics, [&] { append_statistics(summary, state.statistics); });

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  RecordBuilder b(summary);
  for (const auto& g : groups) {
    const auto start = b.begin(Opcode::kSummaryOffset);
    b.u8(static_cast<std::uint8_t>(g.opcode));
    b.u64(g.start);
    b.u64(g.length);
    b.end(start);
  }
  // Footer: the summary CRC covers everything from the summary start through summary_offset_start.
  b.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  b.u64(8 + 8 + 4);
  b.u64(summary_start);
  b.u64(summary_offset_start);
  const std::uint32_t summary_crc = crc32(0, summary.data(), summary.size());
  b.u32(summary_crc);
  b.raw(kMagic, sizeof(kMagic));
  sink.write(summary);
}

}  // namespace naoloop::recording::mcap
