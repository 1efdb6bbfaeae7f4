#include "recording/mcap_reader.h"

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

#include "recording/mcap_format.h"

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
  if (offset + mcap::kRecordPrefixSize > records.size()) {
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
};

struct Scan {
  Header header;
  mcap::SummaryState state;  // schemas, channels and statistics as found in the data
  std::vector<ScannedChunk> chunks;
  std::uint64_t good_end = 0;  // end of the last complete, sound record
  bool data_end_found = false;
  std::uint32_t data_end_crc = 0;
  std::string stop_reason;  // why the walk ended before Data End (empty if it reached it)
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

void add_schema(mcap::SummaryState& state, Schema schema) {
  if (schema.id == 0) return;  // invalid by the specification; readers ignore it
  state.schemas.emplace(schema.id, std::move(schema));
  state.statistics.schema_count = static_cast<std::uint16_t>(state.schemas.size());
}

void add_channel(mcap::SummaryState& state, Channel channel) {
  const auto id = channel.id;
  state.channels.emplace(id, std::move(channel));
  state.statistics.channel_message_counts.emplace(id, 0);
  state.statistics.channel_count = static_cast<std::uint32_t>(state.channels.size());
}

Scan scan_data_section(int fd, std::uint64_t size, const std::string& path) {
  Scan scan;
  if (size < sizeof(mcap::kMagic) + mcap::kRecordPrefixSize) throw McapError(path + " is too short for MCAP");
  const Bytes magic = read_at(fd, 0, sizeof(mcap::kMagic), path);
  if (!std::equal(magic.begin(), magic.end(), mcap::kMagic))
    throw McapError(path + " does not start with the MCAP magic");
  std::uint64_t offset = sizeof(mcap::kMagic);
  bool first = true;
  ScannedChunk* pending = nullptr;  // the last chunk, while Message Index records may follow it
  while (true) {
    if (offset + mcap::kRecordPrefixSize > size) {
      scan.stop_reason = "file ends after " + std::to_string(offset) + " bytes, before Data End";
      break;
    }
    const Bytes prefix = read_at(fd, offset, mcap::kRecordPrefixSize, path);
    const auto opcode = static_cast<Opcode>(prefix[0]);
    const std::uint64_t length = le64(prefix.data() + 1);
    if (length > size - offset - mcap::kRecordPrefixSize) {
      scan.stop_reason = "record at " + std::to_string(offset) + " is cut short";
      break;
    }
    const std::uint64_t end = offset + mcap::kRecordPrefixSize + length;
    if (first && opcode != Opcode::kHeader) throw McapError(path + " has no MCAP header");
    if (opcode == Opcode::kDataEnd) {
      const Bytes content = read_at(fd, offset + mcap::kRecordPrefixSize, length, path);
      scan.data_end_crc = ByteReader(content.data(), content.size()).u32();
      scan.data_end_found = true;
      break;
    }
    try {
      const Bytes content = read_at(fd, offset + mcap::kRecordPrefixSize, length, path);
      const ByteReader r(content.data(), content.size());
      if (opcode != Opcode::kMessageIndex) pending = nullptr;
      switch (opcode) {
        case Opcode::kHeader:
          if (!first) throw McapError("second Header record");
          scan.header = mcap::parse_header(r);
          break;
        case Opcode::kSchema:
          add_schema(scan.state, mcap::parse_schema(r));
          break;
        case Opcode::kChannel:
          add_channel(scan.state, mcap::parse_channel(r));
          break;
        case Opcode::kMessage: {
          ByteReader m = r;
          const std::uint16_t channel = m.u16();
          m.u32();
          count_message(scan.state, channel, m.u64());
          break;
        }
        case Opcode::kChunk: {
          const mcap::ChunkHeader header = mcap::parse_chunk(r);
          const Bytes records = mcap::decompress_chunk(header);
          // Parse the whole chunk before taking anything from it: a torn chunk counts for nothing.
          ScannedChunk chunk;
          std::vector<Schema> schemas;
          std::vector<Channel> channels;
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
            } else if (inner_opcode == Opcode::kChannel) {
              channels.push_back(mcap::parse_channel(body));
            }
          }
          for (auto& s : schemas) add_schema(scan.state, std::move(s));
          for (auto& c : channels) add_channel(scan.state, std::move(c));
          for (const auto& [channel, entries] : chunk.contents) {
            for (const auto& entry : entries) count_message(scan.state, channel, entry.first);
          }
          chunk.index.message_start_time = header.message_start_time;
          chunk.index.message_end_time = header.message_end_time;
          chunk.index.chunk_start_offset = offset;
          chunk.index.chunk_length = end - offset;
          chunk.index.compression = header.compression;
          chunk.index.compressed_size = header.records_size;
          chunk.index.uncompressed_size = header.uncompressed_size;
          chunk.chunk_end = chunk.indexes_end = end;
          scan.chunks.push_back(std::move(chunk));
          ++scan.state.statistics.chunk_count;
          pending = &scan.chunks.back();
          break;
        }
        case Opcode::kMessageIndex:
          if (pending != nullptr) {
            std::uint16_t channel = 0;
            auto entries = parse_message_index_entries(r, channel);
            if (pending->found.count(channel) != 0)
              throw McapError("two Message Index records for one channel");
            pending->found.emplace(channel, std::move(entries));
            pending->index.message_index_offsets[channel] = offset;
            pending->index.message_index_length += end - offset;
            pending->indexes_end = end;
          }
          break;
        case Opcode::kFooter:
        case Opcode::kChunkIndex:
        case Opcode::kStatistics:
        case Opcode::kSummaryOffset:
          throw McapError("summary record in the data section");
        default:
          break;  // attachments, metadata, unknown records: kept as they are
      }
    } catch (const McapError& e) {
      scan.stop_reason = "record at " + std::to_string(offset) + ": " + e.what();
      break;
    }
    first = false;
    scan.good_end = end;
    offset = end;
  }
  return scan;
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
  std::vector<const ChunkIndex*> order;
  for (const auto& index : chunk_indexes_) {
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

  // A k-way merge by log time: a chunk is loaded once the next message due is not earlier than its
  // start, so chunks that overlap in time interleave correctly and others are read one at a time.
  struct Pending {
    std::uint64_t time;
    std::size_t chunk;  // position in `order`
    std::uint64_t offset;
    std::shared_ptr<const Bytes> records;
    bool operator>(const Pending& o) const {
      return std::tie(time, chunk, offset) > std::tie(o.time, o.chunk, o.offset);
    }
  };
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> due;
  const auto load = [&](std::size_t position) {
    const ChunkIndex& index = *order[position];
    const Bytes record = read_at(fd_, index.chunk_start_offset, index.chunk_length, path_);
    if (record.size() < mcap::kRecordPrefixSize || record[0] != static_cast<std::uint8_t>(Opcode::kChunk)) {
      throw McapError(path_ + ": chunk index points to offset " + std::to_string(index.chunk_start_offset) +
                      ", which is not a chunk");
    }
    auto records = std::make_shared<const Bytes>(mcap::decompress_chunk(mcap::parse_chunk(
        ByteReader(record.data() + mcap::kRecordPrefixSize, record.size() - mcap::kRecordPrefixSize))));
    const auto& offsets = index.message_index_offsets;
    if (!offsets.empty()) {
      const std::uint64_t region_start = index.chunk_start_offset + index.chunk_length;
      const Bytes region = read_at(fd_, region_start, index.message_index_length, path_);
      for (const auto id : wanted) {
        auto it = offsets.find(id);
        if (it == offsets.end()) continue;
        if (it->second < region_start ||
            it->second - region_start + mcap::kRecordPrefixSize > region.size()) {
          throw McapError(path_ + ": message index offset outside its chunk's index records");
        }
        ByteReader r(region.data() + (it->second - region_start),
                     region.size() - (it->second - region_start));
        if (r.u8() != static_cast<std::uint8_t>(Opcode::kMessageIndex)) {
          throw McapError(path_ + ": chunk index does not point to a Message Index record");
        }
        const std::uint64_t length = r.u64();
        std::uint16_t channel = 0;
        for (const auto& [time, offset] :
             parse_message_index_entries(ByteReader(r.take(length), length), channel)) {
          due.push({time, position, offset, records});
        }
        if (channel != id) throw McapError(path_ + ": message index of the wrong channel");
      }
    } else {
      // No message indexes: find the messages by walking the chunk.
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
  };

  std::size_t next_chunk = 0;
  while (true) {
    while (next_chunk < order.size() &&
           (due.empty() || order[next_chunk]->message_start_time <= due.top().time)) {
      load(next_chunk++);
    }
    if (due.empty()) return true;
    const Pending e = due.top();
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

RecoveryReport recover(const std::string& input, const std::string& output) {
  std::uint64_t size = 0;
  const int fd = open_input(input, size);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};

  Scan scan = scan_data_section(fd, size, input);
  RecoveryReport report;
  report.input_was_finished = scan.data_end_found;
  std::uint64_t cut = scan.good_end;
  // A cut among the last chunk's message indexes: drop those found and write them all anew.
  bool rebuild = false;
  if (!scan.chunks.empty()) {
    ScannedChunk& last = scan.chunks.back();
    if (last.found.size() != last.contents.size() && last.indexes_end == scan.good_end) {
      rebuild = true;
      cut = last.chunk_end;
      last.found.clear();
      last.index.message_index_offsets.clear();
      last.index.message_index_length = 0;
    }
  }

  // Not output + ".part": that is usually the input.
  const std::string temp = output + ".recovering";
  if (temp == input) throw McapError("cannot recover " + input + " onto itself");
  mcap::FileSink sink(temp);
  constexpr std::uint64_t kBlock = 4 << 20;
  for (std::uint64_t at = 0; at < cut; at += kBlock)
    sink.write(read_at(fd, at, std::min(kBlock, cut - at), input));
  if (rebuild) {
    ScannedChunk& last = scan.chunks.back();
    Bytes indexes;
    for (const auto& [channel, entries] : last.contents) {
      last.index.message_index_offsets[channel] = sink.offset() + indexes.size();
      mcap::append_message_index(indexes, channel, entries);
    }
    last.index.message_index_length = indexes.size();
    sink.write(indexes);
    report.rebuilt_last_indexes = true;
  }
  for (const auto& chunk : scan.chunks) scan.state.chunk_indexes.push_back(chunk.index);
  mcap::write_tail(sink, scan.state);
  sink.sync_and_close();
  if (std::rename(temp.c_str(), output.c_str()) != 0) {
    throw McapError("cannot rename " + temp + " to " + output + ": " + std::strerror(errno));
  }
  report.messages = scan.state.statistics.message_count;
  report.chunks = scan.chunks.size();
  report.bytes_kept = cut;
  report.bytes_dropped = size - cut;
  if (scan.data_end_found) report.bytes_dropped = 0;
  return report;
}

}  // namespace naoloop::recording
