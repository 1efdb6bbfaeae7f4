#include "platform/recording/mcap_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <queue>
#include <set>
#include <tuple>

#include "platform/recording/file_sink.h"
#include "platform/recording/mcap_format.h"

namespace naoloop::recording {

using mcap::ByteReader;
using mcap::Bytes;
using mcap::IndexEntry;
using mcap::Opcode;

namespace {

constexpr std::uint64_t kFooterRecordSize = mcap::kRecordPrefixSize + 8 + 8 + 4;
constexpr std::uint64_t kDataEndRecordSize = mcap::kRecordPrefixSize + 4;
constexpr std::uint64_t kMessageFixedSize = 2 + 4 + 8 + 8;

int open_input(const std::string& path, std::uint64_t& size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw McapError("cannot open " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw McapError("cannot stat " + path + ": " + std::strerror(errno));
  }
  size = static_cast<std::uint64_t>(st.st_size);
  return fd;
}

// Reads exactly `n` bytes at `offset`; throws McapError if the file is shorter.
Bytes read_at(int fd, std::uint64_t offset, std::uint64_t n, const std::string& path) {
  // Sizes and offsets come from the file: check a large read against the file before allocating.
  constexpr std::uint64_t kLargeRead = 1 << 16;
  struct stat st {};
  if (n > kLargeRead && ::fstat(fd, &st) == 0 &&
      (offset > static_cast<std::uint64_t>(st.st_size) ||
       n > static_cast<std::uint64_t>(st.st_size) - offset)) {
    throw McapError(path + " is " + std::to_string(st.st_size) + " bytes, shorter than a record of " +
                    std::to_string(n) + " bytes at " + std::to_string(offset) + " says");
  }
  Bytes out(n);
  std::uint64_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd, out.data() + done, n - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw McapError("cannot read " + path + ": " + std::strerror(errno));
    if (got == 0) throw McapError(path + " ends at " + std::to_string(offset + done) + ", inside a record");
    done += static_cast<std::uint64_t>(got);
  }
  return out;
}

std::uint64_t le64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// A message record at `offset` in a chunk's uncompressed records.
struct ParsedMessage {
  std::uint16_t channel_id;
  std::uint32_t sequence;
  std::uint64_t log_time;
  std::uint64_t publish_time;
  const std::uint8_t* data;
  std::size_t size;
};

ParsedMessage parse_message_at(const Bytes& records, std::uint64_t offset) {
  if (offset > records.size() || records.size() - offset < mcap::kRecordPrefixSize) {
    throw McapError("message index offset " + std::to_string(offset) + " lies outside its chunk");
  }
  ByteReader r(records.data() + offset, records.size() - offset);
  if (r.u8() != static_cast<std::uint8_t>(Opcode::kMessage)) {
    throw McapError("message index offset " + std::to_string(offset) + " does not point to a Message record");
  }
  const std::uint64_t length = r.u64();
  if (length < kMessageFixedSize || length > r.remaining())
    throw McapError("message record runs past its chunk");
  ParsedMessage m{};
  m.channel_id = r.u16();
  m.sequence = r.u32();
  m.log_time = r.u64();
  m.publish_time = r.u64();
  m.size = length - kMessageFixedSize;
  m.data = r.take(m.size);
  return m;
}

std::vector<IndexEntry> parse_message_index_entries(ByteReader r, std::uint16_t& channel_id) {
  channel_id = r.u16();
  const std::uint32_t bytes = r.u32();
  if (bytes % 16 != 0) throw McapError("message index array length is not a multiple of 16");
  ByteReader a(r.take(bytes), bytes);
  std::vector<IndexEntry> entries;
  entries.reserve(bytes / 16);
  while (a.remaining() > 0) {
    const std::uint64_t time = a.u64();
    entries.emplace_back(time, a.u64());
  }
  return entries;
}

// --- a linear walk of the data section (verification and recovery) ---

struct ScannedChunk {
  ChunkIndex index;                                           // offsets, length, times, sizes
  std::uint64_t chunk_end = 0;                                // end of the Chunk record
  std::uint64_t indexes_end = 0;                              // end of its last Message Index found
  std::map<std::uint16_t, std::vector<IndexEntry>> contents;  // from its messages
  std::map<std::uint16_t, std::vector<IndexEntry>> found;     // from the Message Index records after it
  std::set<std::uint16_t> schema_ids;                         // of the Schema records inside it
  std::set<std::uint16_t> channel_ids;                        // of the Channel records inside it
};

// A record of the data section as recovery finds it, in file order. Message Index records are
// not among them: recovery writes every kept chunk's indexes anew.
struct FoundRecord {
  std::uint64_t offset = 0;
  std::uint64_t end = 0;
  Opcode opcode{};
  std::uint16_t id = 0;        // Schema, Channel: its id; Message: its channel
  std::uint64_t log_time = 0;  // Message
  std::size_t chunk = 0;       // Chunk: its position in Scan::chunks
};

struct Scan {
  Header header;
  mcap::SummaryState state;  // schemas, channels and statistics as found in the data
  std::vector<ScannedChunk> chunks;
  std::uint64_t good_end = 0;  // end of the last complete, sound record
  bool data_end_found = false;
  std::uint32_t data_end_crc = 0;
  std::string stop_reason;  // why the walk ended before Data End (empty if it reached it)
  // Resynchronising walks (recovery) only:
  std::vector<FoundRecord> records;
  std::vector<DroppedRange> dropped;
  std::set<std::uint16_t> conflicting_schemas;   // ids given to two different schemas
  std::set<std::uint16_t> conflicting_channels;  // ids given to two different channels
};

void count_message(mcap::SummaryState& state, std::uint16_t channel, std::uint64_t log_time) {
  auto& s = state.statistics;
  if (s.message_count == 0) {
    s.message_start_time = s.message_end_time = log_time;
  } else {
    s.message_start_time = std::min(s.message_start_time, log_time);
    s.message_end_time = std::max(s.message_end_time, log_time);
  }
  ++s.message_count;
  ++s.channel_message_counts[channel];
}

bool same_schema(const Schema& a, const Schema& b) {
  return std::tie(a.name, a.encoding, a.data) == std::tie(b.name, b.encoding, b.data);
}

bool same_channel(const Channel& a, const Channel& b) {
  return std::tie(a.schema_id, a.topic, a.message_encoding, a.metadata) ==
         std::tie(b.schema_id, b.topic, b.message_encoding, b.metadata);
}

void add_schema(Scan& scan, Schema schema) {
  if (schema.id == 0) return;  // invalid by the specification; readers ignore it
  auto [it, added] = scan.state.schemas.emplace(schema.id, schema);
  if (!added && !same_schema(it->second, schema)) scan.conflicting_schemas.insert(schema.id);
  scan.state.statistics.schema_count = static_cast<std::uint16_t>(scan.state.schemas.size());
}

void add_channel(Scan& scan, Channel channel) {
  const auto id = channel.id;
  auto [it, added] = scan.state.channels.emplace(id, channel);
  if (!added && !same_channel(it->second, channel)) scan.conflicting_channels.insert(id);
  scan.state.statistics.channel_message_counts.emplace(id, 0);
  scan.state.statistics.channel_count = static_cast<std::uint32_t>(scan.state.channels.size());
}

// The Chunk record at `offset` (content `r`, ending at `end`): decompressed, CRC-checked and
// parsed whole, so a torn chunk counts for nothing. Throws McapError.
ScannedChunk read_chunk(const ByteReader& r, std::uint64_t offset, std::uint64_t end,
                        std::vector<Schema>& schemas, std::vector<Channel>& channels) {
  const mcap::ChunkHeader header = mcap::parse_chunk(r);
  const Bytes records = mcap::decompress_chunk(header);
  ScannedChunk chunk;
  ByteReader inner(records.data(), records.size());
  while (inner.remaining() > 0) {
    const std::uint64_t at = inner.offset();
    const auto inner_opcode = static_cast<Opcode>(inner.u8());
    const std::uint64_t inner_length = inner.u64();
    const ByteReader body(inner.take(inner_length), inner_length);
    if (inner_opcode == Opcode::kMessage) {
      ByteReader m = body;
      const std::uint16_t channel = m.u16();
      m.u32();
      chunk.contents[channel].emplace_back(m.u64(), at);
    } else if (inner_opcode == Opcode::kSchema) {
      schemas.push_back(mcap::parse_schema(body));
      chunk.schema_ids.insert(schemas.back().id);
    } else if (inner_opcode == Opcode::kChannel) {
      channels.push_back(mcap::parse_channel(body));
      chunk.channel_ids.insert(channels.back().id);
    }
  }
  chunk.index.message_start_time = header.message_start_time;
  chunk.index.message_end_time = header.message_end_time;
  chunk.index.chunk_start_offset = offset;
  chunk.index.chunk_length = end - offset;
  chunk.index.compression = header.compression;
  chunk.index.compressed_size = header.records_size;
  chunk.index.uncompressed_size = header.uncompressed_size;
  chunk.chunk_end = chunk.indexes_end = end;
  return chunk;
}

// --- resynchronisation: where the next sound record starts after unreadable bytes ---

std::uint64_t schema_content_size(const Schema& s) {
  return 2 + 4 + s.name.size() + 4 + s.encoding.size() + 4 + s.data.size();
}

std::uint64_t channel_content_size(const Channel& c) {
  std::uint64_t metadata = 0;
  for (const auto& [key, value] : c.metadata) metadata += 4 + key.size() + 4 + value.size();
  return 2 + 2 + 4 + c.topic.size() + 4 + c.message_encoding.size() + 4 + metadata;
}

// A record prefix at `at` with a known opcode and a length that fits the file (or the file's end).
bool plausible_prefix_at(int fd, std::uint64_t size, std::uint64_t at, const std::string& path) {
  if (at == size) return true;
  if (at + mcap::kRecordPrefixSize > size) return false;
  const Bytes prefix = read_at(fd, at, mcap::kRecordPrefixSize, path);
  return prefix[0] >= static_cast<std::uint8_t>(Opcode::kHeader) &&
         prefix[0] <= static_cast<std::uint8_t>(Opcode::kDataEnd) &&
         le64(prefix.data() + 1) <= size - at - mcap::kRecordPrefixSize;
}

// Whether a sound record starts at `at` (`prefix`: its first 9 bytes): a Chunk whose header is
// consistent and whose records decompress and match their CRC; a Message Index whose array fills
// its length; a Schema or Channel whose fields fill its length exactly, followed by a plausible
// record; or Data End.
bool sound_record_at(int fd, std::uint64_t size, std::uint64_t at, const std::uint8_t* prefix,
                     const std::string& path) {
  constexpr std::uint64_t kMaxSchemaOrChannelBytes = 64 << 20;
  const auto opcode = static_cast<Opcode>(prefix[0]);
  const std::uint64_t length = le64(prefix + 1);
  if (length > size - at - mcap::kRecordPrefixSize) return false;
  const std::uint64_t content = at + mcap::kRecordPrefixSize;
  try {
    switch (opcode) {
      case Opcode::kDataEnd:
        return length == 4;
      case Opcode::kMessageIndex: {
        if (length < 6) return false;
        const Bytes head = read_at(fd, content, 6, path);
        ByteReader r(head.data(), head.size());
        r.u16();
        const std::uint32_t bytes = r.u32();
        // The array fills the record, but for padding after it (chunk_group.h: fields a later
        // MCAP may add, which readers skip), less than a block of zeros.
        if (bytes % 16 != 0 || bytes > length - 6 || length - 6 - bytes >= mcap::kFileBlockBytes)
          return false;
        if (length - 6 == bytes) return true;
        const Bytes padding = read_at(fd, content + 6 + bytes, length - 6 - bytes, path);
        return std::all_of(padding.begin(), padding.end(), [](std::uint8_t b) { return b == 0; });
      }
      case Opcode::kSchema:
      case Opcode::kChannel: {
        if (length > kMaxSchemaOrChannelBytes) return false;
        const Bytes body = read_at(fd, content, length, path);
        const ByteReader r(body.data(), body.size());
        const std::uint64_t fields = opcode == Opcode::kSchema ? schema_content_size(mcap::parse_schema(r))
                                                               : channel_content_size(mcap::parse_channel(r));
        return fields == length && plausible_prefix_at(fd, size, content + length, path);
      }
      case Opcode::kChunk: {
        constexpr std::uint64_t kFixed = 8 + 8 + 8 + 4;  // times, uncompressed size, CRC
        constexpr std::uint64_t kMaxCompressionName = 16;
        if (length < kFixed + 4 + 8) return false;
        const Bytes head = read_at(fd, content, std::min(length, kFixed + 4 + kMaxCompressionName + 8), path);
        ByteReader r(head.data(), head.size());
        r.take(kFixed);
        const std::uint32_t name_size = r.u32();
        if (name_size > kMaxCompressionName) return false;
        const std::string compression(reinterpret_cast<const char*>(r.take(name_size)), name_size);
        if (!compression.empty() && compression != "zstd") return false;
        if (r.u64() != length - kFixed - 4 - name_size - 8) return false;  // records fill the record
        const Bytes body = read_at(fd, content, length, path);
        std::vector<Schema> schemas;
        std::vector<Channel> channels;
        read_chunk(ByteReader(body.data(), body.size()), at, content + length, schemas, channels);
        return true;
      }
      default:
        return false;
    }
  } catch (const McapError&) {
    return false;
  }
}

constexpr std::uint64_t kNotFound = ~std::uint64_t{0};

// The offset of the first sound record at or after `from`, or kNotFound.
std::uint64_t find_next_record(int fd, std::uint64_t size, std::uint64_t from, const std::string& path) {
  constexpr std::uint64_t kWindow = 1 << 20;
  for (std::uint64_t start = from; start + mcap::kRecordPrefixSize <= size; start += kWindow) {
    const std::uint64_t n = std::min(kWindow + mcap::kRecordPrefixSize - 1, size - start);
    const Bytes window = read_at(fd, start, n, path);
    for (std::uint64_t i = 0; i < kWindow && i + mcap::kRecordPrefixSize <= n; ++i) {
      switch (static_cast<Opcode>(window[i])) {
        case Opcode::kChunk:
        case Opcode::kMessageIndex:
        case Opcode::kSchema:
        case Opcode::kChannel:
        case Opcode::kDataEnd:
          if (sound_record_at(fd, size, start + i, window.data() + i, path)) return start + i;
          break;
        default:
          break;
      }
    }
  }
  return kNotFound;
}

// What the walk carries from one record to the next: the last chunk while Message Index records
// may follow it, or a dropped chunk while its Message Index records may follow it.
struct Trailing {
  ScannedChunk* pending = nullptr;
  DroppedRange* lost = nullptr;
};

// A Chunk record: its schemas, channels and messages counted; its position in scan.chunks.
std::size_t take_chunk(Scan& scan, const ByteReader& r, std::uint64_t offset, std::uint64_t end) {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  ScannedChunk chunk = read_chunk(r, offset, end, schemas, channels);
  for (auto& s : schemas) add_schema(scan, std::move(s));
  for (auto& c : channels) add_channel(scan, std::move(c));
  for (const auto& [channel, entries] : chunk.contents) {
    for (const auto& entry : entries) count_message(scan.state, channel, entry.first);
  }
  scan.chunks.push_back(std::move(chunk));
  ++scan.state.statistics.chunk_count;
  return scan.chunks.size() - 1;
}

// A Message Index record: kept with the chunk before it, or counted as lost with a dropped chunk.
void take_message_index(Trailing& trailing, const ByteReader& r, std::uint64_t offset, std::uint64_t end) {
  if (trailing.pending != nullptr) {
    ScannedChunk* pending = trailing.pending;
    std::uint16_t channel = 0;
    auto entries = parse_message_index_entries(r, channel);
    if (pending->found.count(channel) != 0) throw McapError("two Message Index records for one channel");
    pending->found.emplace(channel, std::move(entries));
    pending->index.message_index_offsets[channel] = offset;
    pending->index.message_index_length += end - offset;
    pending->indexes_end = end;
  } else if (trailing.lost != nullptr) {
    std::uint16_t channel = 0;
    trailing.lost->messages += parse_message_index_entries(r, channel).size();
  }
}

// One record of the data section before Data End, its content in `r`, taken into the scan;
// McapError when it does not parse.
void take_record(Scan& scan, Trailing& trailing, Opcode opcode, const ByteReader& r, std::uint64_t offset,
                 std::uint64_t end, bool first) {
  if (opcode != Opcode::kMessageIndex) trailing.pending = nullptr;
  if (opcode != Opcode::kMessageIndex) trailing.lost = nullptr;
  FoundRecord found{offset, end, opcode, 0, 0, 0};
  switch (opcode) {
    case Opcode::kHeader:
      if (!first) throw McapError("second Header record");
      scan.header = mcap::parse_header(r);
      break;
    case Opcode::kSchema: {
      Schema schema = mcap::parse_schema(r);
      found.id = schema.id;
      add_schema(scan, std::move(schema));
      break;
    }
    case Opcode::kChannel: {
      Channel channel = mcap::parse_channel(r);
      found.id = channel.id;
      add_channel(scan, std::move(channel));
      break;
    }
    case Opcode::kMessage: {
      ByteReader m = r;
      found.id = m.u16();
      m.u32();
      found.log_time = m.u64();
      count_message(scan.state, found.id, found.log_time);
      break;
    }
    case Opcode::kChunk:
      found.chunk = take_chunk(scan, r, offset, end);
      trailing.pending = &scan.chunks.back();
      break;
    case Opcode::kMessageIndex:
      take_message_index(trailing, r, offset, end);
      break;
    case Opcode::kFooter:
    case Opcode::kChunkIndex:
    case Opcode::kStatistics:
    case Opcode::kSummaryOffset:
      throw McapError("summary record in the data section");
    default:
      break;  // attachments, metadata, unknown records: kept as they are
  }
  if (opcode != Opcode::kMessageIndex) scan.records.push_back(found);
}

// Walks the data section record by record. Without `resync` the walk stops at the first record
// that is cut short or does not parse (stop_reason says which); with it (recovery) the walk drops
// that record, continues at the next sound record and lists what it dropped.
Scan scan_data_section(int fd, std::uint64_t size, const std::string& path, bool resync = false) {
  Scan scan;
  if (size < sizeof(mcap::kMagic) + mcap::kRecordPrefixSize) throw McapError(path + " is too short for MCAP");
  const Bytes magic = read_at(fd, 0, sizeof(mcap::kMagic), path);
  if (!std::equal(magic.begin(), magic.end(), mcap::kMagic))
    throw McapError(path + " does not start with the MCAP magic");
  std::uint64_t offset = sizeof(mcap::kMagic);
  bool first = true;
  Trailing trailing;
  // Drops the bytes from `offset` to the next sound record; false when none follows.
  const auto skip = [&](const std::string& reason, std::uint8_t opcode) {
    const std::uint64_t next = find_next_record(fd, size, offset + 1, path);
    DroppedRange range;
    range.begin = offset;
    range.end = next == kNotFound ? size : next;
    range.reason = reason;
    range.chunks = opcode == static_cast<std::uint8_t>(Opcode::kChunk) ? 1 : 0;
    scan.dropped.push_back(std::move(range));
    trailing.lost = &scan.dropped.back();
    trailing.pending = nullptr;
    offset = next;
    return next != kNotFound;
  };
  while (true) {
    if (offset + mcap::kRecordPrefixSize > size) {
      scan.stop_reason = "file ends after " + std::to_string(offset) + " bytes, before Data End";
      if (resync && offset < size) scan.dropped.push_back({offset, size, 0, 0, "torn record at the end"});
      break;
    }
    const Bytes prefix = read_at(fd, offset, mcap::kRecordPrefixSize, path);
    const auto opcode = static_cast<Opcode>(prefix[0]);
    const std::uint64_t length = le64(prefix.data() + 1);
    if (first && opcode != Opcode::kHeader) throw McapError(path + " has no MCAP header");
    if (length > size - offset - mcap::kRecordPrefixSize) {
      scan.stop_reason = "record at " + std::to_string(offset) + " is cut short";
      if (resync && !first && skip("record runs past the end of the file", prefix[0])) continue;
      if (resync && first) throw McapError(path + " ends inside its MCAP header");
      break;
    }
    const std::uint64_t end = offset + mcap::kRecordPrefixSize + length;
    if (opcode == Opcode::kDataEnd) {
      const Bytes content = read_at(fd, offset + mcap::kRecordPrefixSize, length, path);
      scan.data_end_crc = ByteReader(content.data(), content.size()).u32();
      scan.data_end_found = true;
      break;
    }
    try {
      const Bytes content = read_at(fd, offset + mcap::kRecordPrefixSize, length, path);
      take_record(scan, trailing, opcode, ByteReader(content.data(), content.size()), offset, end, first);
    } catch (const McapError& e) {
      scan.stop_reason = "record at " + std::to_string(offset) + ": " + e.what();
      if (resync && !first && skip(e.what(), prefix[0])) continue;
      if (resync && first) throw McapError(path + " has an unreadable MCAP header: " + e.what());
      break;
    }
    first = false;
    scan.good_end = end;
    offset = end;
  }
  return scan;
}

// The chunks that may hold a wanted channel, by start time (then offset).
std::vector<const ChunkIndex*> chunks_in_time_order(const std::vector<ChunkIndex>& chunk_indexes,
                                                    const std::set<std::uint16_t>& wanted) {
  std::vector<const ChunkIndex*> order;
  for (const auto& index : chunk_indexes) {
    const auto& offsets = index.message_index_offsets;
    if (!offsets.empty() &&
        std::none_of(wanted.begin(), wanted.end(), [&](auto id) { return offsets.count(id) != 0; })) {
      continue;  // nothing wanted in this chunk
    }
    order.push_back(&index);
  }
  std::stable_sort(order.begin(), order.end(), [](const ChunkIndex* a, const ChunkIndex* b) {
    return std::tie(a->message_start_time, a->chunk_start_offset) <
           std::tie(b->message_start_time, b->chunk_start_offset);
  });
  return order;
}

// A message due in the k-way merge: its log time, its chunk's position in the merge order and its
// offset in the chunk's records.
struct DueMessage {
  std::uint64_t time;
  std::size_t chunk;
  std::uint64_t offset;
  std::shared_ptr<const Bytes> records;
  bool operator>(const DueMessage& o) const {
    return std::tie(time, chunk, offset) > std::tie(o.time, o.chunk, o.offset);
  }
};
using DueQueue = std::priority_queue<DueMessage, std::vector<DueMessage>, std::greater<DueMessage>>;

// The wanted messages of a decompressed chunk from its Message Index records.
void queue_indexed_messages(int fd, const std::string& path, const ChunkIndex& index, std::size_t position,
                            const std::set<std::uint16_t>& wanted,
                            const std::shared_ptr<const Bytes>& records, DueQueue& due) {
  const auto& offsets = index.message_index_offsets;
  const std::uint64_t region_start = index.chunk_start_offset + index.chunk_length;
  const Bytes region = read_at(fd, region_start, index.message_index_length, path);
  for (const auto id : wanted) {
    auto it = offsets.find(id);
    if (it == offsets.end()) continue;
    if (it->second < region_start || region.size() < mcap::kRecordPrefixSize ||
        it->second - region_start > region.size() - mcap::kRecordPrefixSize) {
      throw McapError(path + ": message index offset outside its chunk's index records");
    }
    ByteReader r(region.data() + (it->second - region_start), region.size() - (it->second - region_start));
    if (r.u8() != static_cast<std::uint8_t>(Opcode::kMessageIndex)) {
      throw McapError(path + ": chunk index does not point to a Message Index record");
    }
    const std::uint64_t length = r.u64();
    std::uint16_t channel = 0;
    for (const auto& [time, offset] :
         parse_message_index_entries(ByteReader(r.take(length), length), channel)) {
      due.push({time, position, offset, records});
    }
    if (channel != id) throw McapError(path + ": message index of the wrong channel");
  }
}

// No message indexes: the wanted messages found by walking the chunk's records.
void queue_walked_messages(std::size_t position, const std::set<std::uint16_t>& wanted,
                           const std::shared_ptr<const Bytes>& records, DueQueue& due) {
  ByteReader r(records->data(), records->size());
  while (r.remaining() > 0) {
    const std::uint64_t at = r.offset();
    const auto opcode = static_cast<Opcode>(r.u8());
    const std::uint64_t length = r.u64();
    ByteReader body(r.take(length), length);
    if (opcode != Opcode::kMessage) continue;
    const std::uint16_t channel = body.u16();
    body.u32();
    if (wanted.count(channel) != 0) due.push({body.u64(), position, at, records});
  }
}

// Reads and decompresses the chunk at `position` of the merge order and queues its wanted messages.
void load_chunk(int fd, const std::string& path, const ChunkIndex& index, std::size_t position,
                const std::set<std::uint16_t>& wanted, DueQueue& due) {
  const Bytes record = read_at(fd, index.chunk_start_offset, index.chunk_length, path);
  if (record.size() < mcap::kRecordPrefixSize || record[0] != static_cast<std::uint8_t>(Opcode::kChunk)) {
    throw McapError(path + ": chunk index points to offset " + std::to_string(index.chunk_start_offset) +
                    ", which is not a chunk");
  }
  auto records = std::make_shared<const Bytes>(mcap::decompress_chunk(mcap::parse_chunk(
      ByteReader(record.data() + mcap::kRecordPrefixSize, record.size() - mcap::kRecordPrefixSize))));
  if (!index.message_index_offsets.empty()) {
    queue_indexed_messages(fd, path, index, position, wanted, records, due);
  } else {
    queue_walked_messages(position, wanted, records, due);
  }
}

}  // namespace

// --- McapReader ---

McapReader::McapReader(const std::string& path) : path_(path) {
  fd_ = open_input(path, file_size_);
  try {
    constexpr std::uint64_t kMagicSize = sizeof(mcap::kMagic);
    if (file_size_ < 2 * kMagicSize + kFooterRecordSize) throw McapError("too short for MCAP");
    const Bytes head = read_at(fd_, 0, kMagicSize + mcap::kRecordPrefixSize, path_);
    if (!std::equal(head.begin(), head.begin() + kMagicSize, mcap::kMagic)) {
      throw McapError("does not start with the MCAP magic");
    }
    if (head[kMagicSize] != static_cast<std::uint8_t>(Opcode::kHeader)) throw McapError("has no MCAP header");
    const std::uint64_t header_length = le64(head.data() + kMagicSize + 1);
    if (header_length > file_size_) throw McapError("has a corrupt header");
    const Bytes header = read_at(fd_, kMagicSize + mcap::kRecordPrefixSize, header_length, path_);
    header_ = mcap::parse_header(ByteReader(header.data(), header.size()));

    const std::uint64_t footer_offset = file_size_ - kMagicSize - kFooterRecordSize;
    const Bytes tail = read_at(fd_, footer_offset, kFooterRecordSize + kMagicSize, path_);
    if (!std::equal(tail.end() - kMagicSize, tail.end(), mcap::kMagic) ||
        tail[0] != static_cast<std::uint8_t>(Opcode::kFooter) || le64(tail.data() + 1) != 20) {
      throw McapError(
          "is not a finished MCAP file (no footer): the recording was interrupted; "
          "`naoloop bag recover` rebuilds it");
    }
    ByteReader footer(tail.data() + mcap::kRecordPrefixSize, 20);
    summary_start_ = footer.u64();
    footer.u64();  // summary offset start: the summary is read whole
    const std::uint32_t summary_crc = footer.u32();
    if (summary_start_ == 0) throw McapError("has no summary section (not indexed)");
    if (summary_start_ < kDataEndRecordSize || summary_start_ > footer_offset) {
      throw McapError("has a footer that points outside the file");
    }
    const std::uint64_t data_end_offset = summary_start_ - kDataEndRecordSize;
    const Bytes summary = read_at(fd_, data_end_offset, footer_offset - data_end_offset, path_);
    if (summary_crc != 0) {
      std::uint32_t crc =
          mcap::crc32(0, summary.data() + kDataEndRecordSize, summary.size() - kDataEndRecordSize);
      crc = mcap::crc32(crc, tail.data(), mcap::kRecordPrefixSize + 16);
      if (crc != summary_crc) throw McapError("summary CRC mismatch");
    }
    ByteReader r(summary.data(), summary.size());
    bool first = true;
    while (r.remaining() > 0) {
      const auto opcode = static_cast<Opcode>(r.u8());
      const std::uint64_t length = r.u64();
      const ByteReader content(r.take(length), length);
      if (first && opcode != Opcode::kDataEnd) throw McapError("has no Data End record before its summary");
      first = false;
      switch (opcode) {
        case Opcode::kDataEnd:
          data_section_crc_ = ByteReader(content).u32();
          break;
        case Opcode::kSchema: {
          Schema s = mcap::parse_schema(content);
          if (s.id != 0) schemas_.emplace(s.id, std::move(s));
          break;
        }
        case Opcode::kChannel: {
          Channel c = mcap::parse_channel(content);
          channels_.emplace(c.id, std::move(c));
          break;
        }
        case Opcode::kChunkIndex:
          chunk_indexes_.push_back(mcap::parse_chunk_index(content));
          break;
        case Opcode::kStatistics:
          statistics_ = mcap::parse_statistics(content);
          has_statistics_ = true;
          break;
        default:
          break;  // summary offsets, attachment and metadata indexes
      }
    }
  } catch (const McapError& e) {
    ::close(fd_);
    fd_ = -1;
    throw McapError(path_ + " " + e.what());
  }
}

McapReader::~McapReader() {
  if (fd_ >= 0) ::close(fd_);
}

const Channel* McapReader::channel_for_topic(std::string_view topic) const {
  for (const auto& [id, channel] : channels_) {
    if (channel.topic == topic) return &channel;
  }
  return nullptr;
}

const Schema* McapReader::schema_of(const Channel& channel) const {
  auto it = schemas_.find(channel.schema_id);
  return it == schemas_.end() ? nullptr : &it->second;
}

void McapReader::for_each_message(const std::vector<std::string>& topics,
                                  const MessageCallback& callback) const {
  for_each_message_while(topics, [&callback](const MessageView& view) {
    callback(view);
    return true;
  });
}

bool McapReader::for_each_message_while(const std::vector<std::string>& topics,
                                        const std::function<bool(const MessageView&)>& callback) const {
  std::set<std::uint16_t> wanted;
  for (const auto& [id, channel] : channels_) {
    if (topics.empty() || std::find(topics.begin(), topics.end(), channel.topic) != topics.end())
      wanted.insert(id);
  }
  if (wanted.empty()) return true;
  const std::vector<const ChunkIndex*> order = chunks_in_time_order(chunk_indexes_, wanted);

  // A k-way merge by log time: a chunk is loaded once the next message due is not earlier than its
  // start, so chunks that overlap in time interleave correctly and others are read one at a time.
  DueQueue due;
  std::size_t next_chunk = 0;
  while (true) {
    while (next_chunk < order.size() &&
           (due.empty() || order[next_chunk]->message_start_time <= due.top().time)) {
      load_chunk(fd_, path_, *order[next_chunk], next_chunk, wanted, due);
      ++next_chunk;
    }
    if (due.empty()) return true;
    const DueMessage e = due.top();
    due.pop();
    const ParsedMessage m = parse_message_at(*e.records, e.offset);
    auto channel = channels_.find(m.channel_id);
    if (channel == channels_.end() || wanted.count(m.channel_id) == 0 || m.log_time != e.time) {
      throw McapError(path_ + ": message index entry does not match the message it points to");
    }
    MessageView view;
    view.channel = &channel->second;
    view.schema = schema_of(channel->second);
    view.sequence = m.sequence;
    view.log_time_ns = m.log_time;
    view.publish_time_ns = m.publish_time;
    view.data = m.data;
    view.size = m.size;
    if (!callback(view)) return false;
  }
}

McapReader::Verification McapReader::verify() const {
  Verification v;
  auto problem = [&v](std::string text) { v.problems.push_back(std::move(text)); };
  const Scan scan = scan_data_section(fd_, file_size_, path_);
  if (!scan.data_end_found) problem("data section: " + scan.stop_reason);
  const std::uint64_t data_end_offset = summary_start_ - kDataEndRecordSize;
  if (scan.data_end_found && scan.good_end != data_end_offset) {
    problem("Data End at " + std::to_string(scan.good_end) + ", the footer implies " +
            std::to_string(data_end_offset));
  }
  if (data_section_crc_ != 0) {
    std::uint32_t crc = 0;
    constexpr std::uint64_t kBlock = 4 << 20;
    for (std::uint64_t at = 0; at < data_end_offset; at += kBlock) {
      const Bytes block = read_at(fd_, at, std::min(kBlock, data_end_offset - at), path_);
      crc = mcap::crc32(crc, block.data(), block.size());
    }
    if (crc != data_section_crc_) problem("data section CRC mismatch");
  }
  for (const auto& chunk : scan.chunks) {
    ++v.chunks;
    const std::string where = "chunk at " + std::to_string(chunk.index.chunk_start_offset) + ": ";
    for (const auto& [channel, entries] : chunk.contents) {
      v.messages += entries.size();
      auto found = chunk.found.find(channel);
      if (found == chunk.found.end()) {
        problem(where + "no message index for channel " + std::to_string(channel));
        continue;
      }
      auto sorted = entries;
      auto indexed = found->second;
      std::sort(sorted.begin(), sorted.end());
      std::sort(indexed.begin(), indexed.end());
      if (sorted != indexed)
        problem(where + "message index of channel " + std::to_string(channel) + " is wrong");
    }
    for (const auto& [channel, entries] : chunk.found) {
      if (chunk.contents.count(channel) == 0) problem(where + "message index for a channel without messages");
    }
  }
  if (scan.chunks.size() != chunk_indexes_.size()) {
    problem(std::to_string(scan.chunks.size()) + " chunks, " + std::to_string(chunk_indexes_.size()) +
            " chunk indexes");
  } else {
    for (std::size_t i = 0; i < scan.chunks.size(); ++i) {
      const ChunkIndex& a = scan.chunks[i].index;
      const ChunkIndex& b = chunk_indexes_[i];
      if (std::tie(a.chunk_start_offset, a.chunk_length, a.message_start_time, a.message_end_time,
                   a.message_index_offsets, a.message_index_length, a.compression, a.compressed_size,
                   a.uncompressed_size) != std::tie(b.chunk_start_offset, b.chunk_length,
                                                    b.message_start_time, b.message_end_time,
                                                    b.message_index_offsets, b.message_index_length,
                                                    b.compression, b.compressed_size, b.uncompressed_size)) {
        problem("chunk index " + std::to_string(i) + " does not match its chunk");
      }
    }
  }
  if (has_statistics_) {
    const Statistics& found = scan.state.statistics;
    if (found.message_count != statistics_.message_count) problem("statistics: message count is wrong");
    if (found.chunk_count != statistics_.chunk_count) problem("statistics: chunk count is wrong");
    if (found.message_count > 0 && (found.message_start_time != statistics_.message_start_time ||
                                    found.message_end_time != statistics_.message_end_time)) {
      problem("statistics: message times are wrong");
    }
    for (const auto& [channel, count] : found.channel_message_counts) {
      auto it = statistics_.channel_message_counts.find(channel);
      if (count > 0 && (it == statistics_.channel_message_counts.end() || it->second != count)) {
        problem("statistics: message count of channel " + std::to_string(channel) + " is wrong");
      }
    }
  }
  for (const auto& [id, channel] : scan.state.channels) {
    if (channels_.count(id) == 0) problem("channel " + std::to_string(id) + " is missing from the summary");
  }
  for (const auto& [id, schema] : scan.state.schemas) {
    if (schemas_.count(id) == 0) problem("schema " + std::to_string(id) + " is missing from the summary");
  }
  return v;
}

// --- recovery ---

namespace {

bool is_text(const std::string& s, bool multiline) {
  return std::all_of(s.begin(), s.end(), [multiline](char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u == '\n' || u == '\r' || u == '\t') return multiline;
    return u >= 0x20 && u != 0x7f;
  });
}

// Why `schema` cannot be used, or "" if it is well-formed: a name, an encoding with its data (or
// neither), and text where text belongs.
std::string schema_problem(const Schema& schema) {
  if (schema.name.empty()) return "has no name";
  if (!is_text(schema.name, false)) return "has a name that is not text";
  if (!is_text(schema.encoding, false)) return "has an encoding that is not text";
  if (schema.encoding.empty() && !schema.data.empty()) return "has data but no encoding";
  if (!schema.encoding.empty() && schema.data.empty()) return "has an encoding but no data";
  // Every encoding but the binary ones (protobuf and flatbuffer descriptors) is text.
  if (schema.encoding != "protobuf" && schema.encoding != "flatbuffer" && !is_text(schema.data, true))
    return "has " + schema.encoding + " data that is not text";
  return {};
}

std::string describe(const Schema& s) { return "schema " + std::to_string(s.id) + " (" + s.name + ")"; }
std::string describe(const Channel& c) { return "channel " + std::to_string(c.id) + " (" + c.topic + ")"; }

// A chunk's records without the messages of channels not in `channels` and without the Schema and
// Channel records recovery dropped, as an uncompressed Chunk record; `contents` and the times get
// the kept messages. Returns the number of messages left out.
std::uint64_t filter_chunk(const Bytes& record, const std::map<std::uint16_t, Schema>& schemas,
                           const std::map<std::uint16_t, Channel>& channels, Bytes& out,
                           std::map<std::uint16_t, std::vector<IndexEntry>>& contents, ChunkIndex& index) {
  const mcap::ChunkHeader header = mcap::parse_chunk(
      ByteReader(record.data() + mcap::kRecordPrefixSize, record.size() - mcap::kRecordPrefixSize));
  const Bytes records = mcap::decompress_chunk(header);
  Bytes kept;
  std::uint64_t left_out = 0;
  contents.clear();
  ByteReader r(records.data(), records.size());
  while (r.remaining() > 0) {
    const std::uint64_t at = r.offset();
    const auto opcode = static_cast<Opcode>(r.u8());
    const std::uint64_t length = r.u64();
    ByteReader body(r.take(length), length);
    if (opcode == Opcode::kMessage) {
      const std::uint16_t channel = body.u16();
      body.u32();
      if (channels.count(channel) == 0) {
        ++left_out;
        continue;
      }
      const std::uint64_t log_time = body.u64();
      if (contents.empty()) {
        index.message_start_time = index.message_end_time = log_time;
      } else {
        index.message_start_time = std::min(index.message_start_time, log_time);
        index.message_end_time = std::max(index.message_end_time, log_time);
      }
      contents[channel].emplace_back(log_time, kept.size());
    } else if ((opcode == Opcode::kSchema && schemas.count(body.u16()) == 0) ||
               (opcode == Opcode::kChannel && channels.count(body.u16()) == 0)) {
      continue;
    }
    kept.insert(kept.end(), records.begin() + static_cast<std::ptrdiff_t>(at),
                records.begin() + static_cast<std::ptrdiff_t>(r.offset()));
  }
  out.clear();
  mcap::RecordBuilder b(out);
  b.u8(static_cast<std::uint8_t>(Opcode::kChunk));
  b.u64(8 + 8 + 8 + 4 + 4 + 8 + kept.size());
  b.u64(index.message_start_time);
  b.u64(index.message_end_time);
  b.u64(kept.size());
  b.u32(mcap::crc32(0, kept.data(), kept.size()));
  b.string("");
  b.u64(kept.size());
  b.raw(kept.data(), kept.size());
  index.compression.clear();
  index.compressed_size = index.uncompressed_size = kept.size();
  return left_out;
}

// What the walk dropped, in the report.
RecoveryReport report_of_scan(const Scan& scan) {
  RecoveryReport report;
  report.input_was_finished = scan.data_end_found;
  report.dropped = scan.dropped;
  for (const auto& range : scan.dropped) {
    report.bytes_dropped += range.end - range.begin;
    report.messages_dropped += range.messages;
  }
  if (!scan.chunks.empty()) {
    const ScannedChunk& last = scan.chunks.back();
    report.rebuilt_last_indexes = last.found.size() != last.contents.size();
  }
  return report;
}

// Schemas that are well-formed, and the channels whose schema is among them; the others listed in
// the report.
mcap::SummaryState kept_schemas_and_channels(const Scan& scan, RecoveryReport& report) {
  mcap::SummaryState state;
  for (const auto& [id, schema] : scan.state.schemas) {
    std::string problem = scan.conflicting_schemas.count(id) != 0 ? "is given to two different schemas"
                                                                  : schema_problem(schema);
    if (problem.empty()) {
      state.schemas.emplace(id, schema);
    } else {
      report.dropped_records.push_back(describe(schema) + " " + problem);
    }
  }
  for (const auto& [id, channel] : scan.state.channels) {
    std::string problem;
    if (scan.conflicting_channels.count(id) != 0) {
      problem = "is given to two different channels";
    } else if (channel.schema_id != 0 && state.schemas.count(channel.schema_id) == 0) {
      problem = "refers to schema " + std::to_string(channel.schema_id) + ", which " +
                (scan.state.schemas.count(channel.schema_id) != 0 ? "was dropped" : "is missing");
    }
    if (problem.empty()) {
      state.channels.emplace(id, channel);
      state.statistics.channel_message_counts.emplace(id, 0);
    } else {
      report.dropped_records.push_back(describe(channel) + " " + problem);
    }
  }
  return state;
}

// Writes a chunk with what is kept of it and its Message Index records; the messages left out
// (of channels dropped or never found) are added to `orphans`.
void copy_chunk(const ScannedChunk& chunk, Bytes record, mcap::SummaryState& state, mcap::FileSink& sink,
                std::uint64_t& orphans) {
  ChunkIndex index = chunk.index;
  auto contents = chunk.contents;
  const bool clean = std::all_of(contents.begin(), contents.end(),
                                 [&](const auto& c) { return state.channels.count(c.first); }) &&
                     std::all_of(chunk.schema_ids.begin(), chunk.schema_ids.end(),
                                 [&](std::uint16_t id) { return id == 0 || state.schemas.count(id) != 0; }) &&
                     std::all_of(chunk.channel_ids.begin(), chunk.channel_ids.end(),
                                 [&](std::uint16_t id) { return state.channels.count(id) != 0; });
  if (!clean) {
    Bytes filtered;
    orphans += filter_chunk(record, state.schemas, state.channels, filtered, contents, index);
    record = std::move(filtered);
    if (contents.empty()) return;  // nothing of it is left
  }
  index.chunk_start_offset = sink.offset();
  index.chunk_length = record.size();
  sink.write(record);
  Bytes indexes;
  index.message_index_offsets.clear();
  for (const auto& [channel, entries] : contents) {
    index.message_index_offsets[channel] = sink.offset() + indexes.size();
    mcap::append_message_index(indexes, channel, entries);
    for (const auto& entry : entries) count_message(state, channel, entry.first);
  }
  index.message_index_length = indexes.size();
  sink.write(indexes);
  state.chunk_indexes.push_back(std::move(index));
  ++state.statistics.chunk_count;
}

// Copies the sound records the walk found whose schemas and channels are kept; the number of
// messages left out.
std::uint64_t copy_records(int fd, const std::string& input, const Scan& scan, mcap::SummaryState& state,
                           mcap::FileSink& sink, RecoveryReport& report) {
  std::uint64_t orphans = 0;  // messages of channels that are dropped or were never found
  for (const FoundRecord& found : scan.records) {
    Bytes record = read_at(fd, found.offset, found.end - found.offset, input);
    report.bytes_kept += record.size();
    switch (found.opcode) {
      case Opcode::kSchema:
        if (state.schemas.count(found.id) == 0) continue;
        break;
      case Opcode::kChannel:
        if (state.channels.count(found.id) == 0) continue;
        break;
      case Opcode::kMessage:
        if (state.channels.count(found.id) == 0) {
          ++orphans;
          continue;
        }
        count_message(state, found.id, found.log_time);
        break;
      case Opcode::kChunk:
        copy_chunk(scan.chunks[found.chunk], std::move(record), state, sink, orphans);
        continue;
      default:
        break;  // the header, attachments, metadata, unknown records: as they are
    }
    sink.write(record);
  }
  return orphans;
}

}  // namespace

RecoveryReport recover(const std::string& input, const std::string& output) {
  std::uint64_t size = 0;
  const int fd = open_input(input, size);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};

  const Scan scan = scan_data_section(fd, size, input, /*resync=*/true);
  RecoveryReport report = report_of_scan(scan);
  mcap::SummaryState state = kept_schemas_and_channels(scan, report);

  // Not output + ".part": that is usually the input.
  const std::string temp = output + ".recovering";
  if (temp == input) throw McapError("cannot recover " + input + " onto itself");
  mcap::FileSink sink(temp);
  sink.write(mcap::kMagic, sizeof(mcap::kMagic));
  const std::uint64_t orphans = copy_records(fd, input, scan, state, sink, report);
  state.statistics.schema_count = static_cast<std::uint16_t>(state.schemas.size());
  state.statistics.channel_count = static_cast<std::uint32_t>(state.channels.size());
  mcap::write_tail(sink, state);
  sink.sync_and_close();
  if (std::rename(temp.c_str(), output.c_str()) != 0) {
    throw McapError("cannot rename " + temp + " to " + output + ": " + std::strerror(errno));
  }
  report.messages = state.statistics.message_count;
  report.chunks = state.chunk_indexes.size();
  report.messages_dropped += orphans;
  if (orphans > 0) {
    report.dropped_records.push_back(std::to_string(orphans) +
                                     " messages of channels dropped or never found");
  }
  return report;
}

}  // namespace naoloop::recording
