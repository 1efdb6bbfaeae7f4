#include "platform/recording/mcap_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

namespace naoloop::recording {

using mcap::Bytes;
using mcap::Opcode;

McapWriter::McapWriter(std::string path, McapWriterOptions options)
    : path_(std::move(path)), options_(std::move(options)) {
  check_zstd_level(options_.zstd_level);  // before the file exists
  // Direct I/O saves the processor the page-cache copy, which counts where zstd keeps it busy;
  // uncompressed chunks come faster than one synchronous write at a time takes them to the disk,
  // and the page cache's write-behind serves them better.
  const bool direct = options_.direct_io && options_.zstd_level != 0;
  sink_ = std::make_unique<mcap::FileSink>(temp_path(), options_.durable_every_bytes, direct);
  Bytes head(mcap::kMagic, mcap::kMagic + sizeof(mcap::kMagic));
  mcap::append_header(head, Header{options_.profile, options_.library});
  sink_->write(head);
  chunk_.reserve(options_.chunk_size_bytes + (1 << 20));
  pipeline_ = std::make_unique<ChunkPipeline>(options_.zstd_level, options_.compression_threads,
                                              options_.chunks_in_flight,
                                              [this](ChunkJob& job) { write_chunk_group(job); });
}

std::uint64_t McapWriter::size_estimate() const {
  std::lock_guard<std::mutex> lock(sink_mutex_);
  return sink_->offset() + (pipeline_ ? pipeline_->pending_bytes() : 0) + chunk_.size();
}

McapWriter::~McapWriter() {
  if (closed_) return;
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcap: could not finish %s: %s\n", path_.c_str(), e.what());
  }
}

std::uint16_t McapWriter::add_schema(std::string name, std::string encoding, std::string data) {
  if (closed_) throw McapError("add_schema on a closed MCAP writer");
  Schema schema;
  schema.id = static_cast<std::uint16_t>(state_.schemas.size() + 1);
  schema.name = std::move(name);
  schema.encoding = std::move(encoding);
  schema.data = std::move(data);
  scratch_.clear();
  mcap::append_schema(scratch_, schema);
  write_record_after_chunks(scratch_);
  const auto id = schema.id;
  state_.schemas.emplace(id, std::move(schema));
  state_.statistics.schema_count = static_cast<std::uint16_t>(state_.schemas.size());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string topic,
                                      std::string message_encoding,
                                      std::map<std::string, std::string> metadata) {
  if (closed_) throw McapError("add_channel on a closed MCAP writer");
  if (schema_id != 0 && state_.schemas.count(schema_id) == 0) {
    throw McapError("channel " + topic + " refers to unknown schema " + std::to_string(schema_id));
  }
  Channel channel;
  channel.id = static_cast<std::uint16_t>(state_.channels.size() + 1);
  channel.schema_id = schema_id;
  channel.topic = std::move(topic);
  channel.message_encoding = std::move(message_encoding);
  channel.metadata = std::move(metadata);
  scratch_.clear();
  mcap::append_channel(scratch_, channel);
  write_record_after_chunks(scratch_);
  const auto id = channel.id;
  state_.channels.emplace(id, std::move(channel));
  state_.statistics.channel_count = static_cast<std::uint32_t>(state_.channels.size());
  state_.statistics.channel_message_counts[id] = 0;
  return id;
}

// Chunks submitted before the record are in the file before it: the file's order is the order of
// the calls, whatever the workers' timing (a new topic mid-recording waits for the chunks in flight).
void McapWriter::write_record_after_chunks(const Bytes& record) {
  pipeline_->wait_idle();
  std::lock_guard<std::mutex> lock(sink_mutex_);
  sink_->write(record);
}

void McapWriter::count_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::size_t size) {
  if (closed_) throw McapError("write on a closed MCAP writer");
  auto count = state_.statistics.channel_message_counts.find(channel_id);
  if (count == state_.statistics.channel_message_counts.end()) {
    throw McapError("message on unknown channel " + std::to_string(channel_id));
  }
  if (chunk_index_.empty()) {
    chunk_start_time_ = chunk_end_time_ = log_time_ns;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, log_time_ns);
    chunk_end_time_ = std::max(chunk_end_time_, log_time_ns);
  }
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());

  auto& stats = state_.statistics;
  if (stats.message_count == 0) {
    stats.message_start_time = stats.message_end_time = log_time_ns;
  } else {
    stats.message_start_time = std::min(stats.message_start_time, log_time_ns);
    stats.message_end_time = std::max(stats.message_end_time, log_time_ns);
  }
  ++stats.message_count;
  ++count->second;
  payload_bytes_ += size;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  count_message(channel_id, log_time_ns, size);
  chunk_crc_ = mcap::append_message(chunk_, channel_id, sequence, log_time_ns, publish_time_ns, data, size,
                                    chunk_crc_);
  write_chunk_if_full();
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::vector<std::uint8_t>&& payload) {
  count_message(channel_id, log_time_ns, payload.size());
  const std::size_t at =
      mcap::append_message_head(chunk_, channel_id, sequence, log_time_ns, publish_time_ns, payload.size());
  moved_.push_back({at, std::move(payload)});
  write_chunk_if_full();
}

void McapWriter::write_chunk_if_full() {
  if (chunk_.size() >= options_.chunk_size_bytes ||
      chunk_end_time_ - chunk_start_time_ >= options_.chunk_span_ns) {
    write_chunk();
  }
}

void McapWriter::flush() {
  if (closed_) return;
  if (!chunk_index_.empty()) write_chunk();
  pipeline_->wait_idle();
}

void McapWriter::flush_if_older(std::uint64_t now_ns) {
  if (!closed_ && !chunk_index_.empty() && now_ns >= chunk_start_time_ &&
      now_ns - chunk_start_time_ >= options_.chunk_span_ns) {
    write_chunk();
  }
}

void McapWriter::write_chunk() {
  std::unique_ptr<ChunkJob> job = pipeline_->take_empty();
  job->records.swap(chunk_);  // the recycled job's buffer keeps its capacity for the next chunk
  job->crc = chunk_crc_;      // replaced by the pipeline's if payloads were moved in
  job->moved.swap(moved_);
  moved_.clear();
  chunk_crc_ = 0;
  job->index.swap(chunk_index_);
  job->start_time_ns = chunk_start_time_;
  job->end_time_ns = chunk_end_time_;
  chunk_.clear();
  chunk_.reserve(options_.chunk_size_bytes + (1 << 20));
  chunk_index_.clear();
  pipeline_->submit(std::move(job));
}

void McapWriter::write_chunk_group(ChunkJob& job) {
  std::lock_guard<std::mutex> lock(sink_mutex_);
  ChunkIndex index;
  index.message_start_time = job.start_time_ns;
  index.message_end_time = job.end_time_ns;
  index.chunk_start_offset = sink_->offset();
  index.uncompressed_size = job.records.size();
  if (job.compressed()) {
    mcap::ChunkGroup& group = job.group;
    // Laid out for a start on a block boundary; after a Schema or Channel record (or the header)
    // the padding changes so that this group ends on one and the ones after it start on one again.
    if (index.chunk_start_offset % mcap::kFileBlockBytes != 0) {
      mcap::lay_out(group, job.fields(), job.index, index.chunk_start_offset);
    }
    index.compression = "zstd";
    index.compressed_size = group.frame_size;
    index.chunk_length = group.chunk_size;
    for (const auto& [channel, at] : group.index_offsets) {
      index.message_index_offsets[channel] = index.chunk_start_offset + at;
    }
    index.message_index_length = group.indexes_size();
    sink_->write_blocks(group.bytes.data(), group.size, group.crc);
  } else {
    write_uncompressed_chunk(job, index);
  }
  sink_->start_writeback();
  state_.chunk_indexes.push_back(std::move(index));
  ++state_.statistics.chunk_count;
}

// The chunk record's fixed fields, the records as they are, then the indexes (through the page
// cache: uncompressed chunks come faster than direct writes, one at a time, take them to the disk).
void McapWriter::write_uncompressed_chunk(const ChunkJob& job, ChunkIndex& index) {
  Bytes head;
  mcap::append_chunk_head(head, job.start_time_ns, job.end_time_ns, job.records.size(), job.crc, "",
                          job.records.size());
  index.compressed_size = job.records.size();
  index.chunk_length = head.size() + job.records.size();

  Bytes indexes;
  const std::uint64_t indexes_start = index.chunk_start_offset + index.chunk_length;
  for (const auto& [channel, entries] : job.index) {
    index.message_index_offsets[channel] = indexes_start + indexes.size();
    mcap::append_message_index(indexes, channel, entries);
  }
  index.message_index_length = indexes.size();
  // The records come with their CRC (the caller's thread computed it as it copied them in).
  sink_->write_pieces({{head.data(), head.size(), false, 0},
                       {job.records.data(), job.records.size(), true, job.crc},
                       {indexes.data(), indexes.size(), false, 0}});
}

void McapWriter::close() {
  if (closed_) return;
  flush();
  closed_ = true;
  pipeline_.reset();  // every chunk is written: stop the workers
  mcap::write_tail(*sink_, state_);
  sink_->sync_and_close();
  if (std::rename(temp_path().c_str(), path_.c_str()) != 0) {
    throw McapError("cannot rename " + temp_path() + " to " + path_ + ": " + std::strerror(errno));
  }
  // Make the rename itself durable.
  const auto slash = path_.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path_.substr(0, slash + 1);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace naoloop::recording
