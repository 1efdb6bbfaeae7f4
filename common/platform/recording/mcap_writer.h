// Writes an MCAP file: messages go into zstd-compressed chunks, each followed by its Message Index
// records; close() appends Data End, the summary (schemas, channels, chunk indexes, statistics),
// summary offsets and the footer, with every CRC the format defines.
//
// Crash safety: the file is written as `<path>.part` and renamed to `<path>` by close(). Schema and
// Channel records go into the data section when added, after the chunks submitted before them (the
// same calls make the same file, however the workers are timed), and every finished chunk is
// handed to the kernel at once, so after a kill -9 the .part file holds every complete chunk and
// `recover()` (mcap_reader.h) turns it into a valid file. The kernel is also asked to start writing
// each chunk to the disk at once, and the file is made durable every `durable_every_bytes` in the
// background, so close()'s fsync has only the last chunks left to wait for.
//
// Chunks are compressed on `compression_threads` worker threads (chunk_pipeline.h) and written in
// order as soon as each is compressed; the caller's thread only copies records into the open chunk
// (computing the chunk's CRC as it copies).
// Not thread-safe: one thread calls the writer (the recorder queues messages to its writer thread).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "platform/recording/chunk_pipeline.h"
#include "platform/recording/file_sink.h"
#include "platform/recording/mcap_format.h"
#include "platform/recording/mcap_types.h"

namespace naoloop::recording {

struct McapWriterOptions {
  std::size_t chunk_size_bytes = 4 << 20;       // a chunk closes when its records reach this size
  std::uint64_t chunk_span_ns = 1'000'000'000;  // ... or when it spans this much log time
  int zstd_level = 1;                           // 1 .. 19, or -1 .. -50 (zstd's fast levels, faster
                                                // still); 0 stores chunks uncompressed
  int compression_threads = 2;                  // workers compressing chunks; 0: on the caller's thread
  std::size_t chunks_in_flight = 4;             // chunks waiting to be compressed or written, at most
  std::uint64_t durable_every_bytes = 4 << 20;  // fdatasync on a thread of its own each time the file
                                                // grew this much (mcap::FileSink); 0: only on close
  bool direct_io = true;                        // compressed chunks skip the page cache (O_DIRECT,
                                                // file_sink.h) where the file system takes it
  std::string profile;                          // MCAP profile: "" (no well-known profile applies)
  std::string library = "naoloop";              // MCAP header: who wrote the file
};

class McapWriter {
 public:
  // Creates `path + ".part"` and writes the magic and the header; throws McapError.
  explicit McapWriter(std::string path, McapWriterOptions options = {});
  // Closes the file if close() was not called; errors are then lost (call close() to see them).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Adds a schema or a channel and returns its id (schemas from 1, channels from 1).
  std::uint16_t add_schema(std::string name, std::string encoding, std::string data);
  std::uint16_t add_channel(std::uint16_t schema_id, std::string topic, std::string message_encoding,
                            std::map<std::string, std::string> metadata);

  // Appends one message to the open chunk; closes the chunk when it is full or spans too long.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  // The same for a payload the caller gives up: it is not copied on the caller's thread but by a
  // compression worker, just before it compresses the chunk (the file is the same byte for byte).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, std::vector<std::uint8_t>&& payload);

  // Writes the open chunk (if it has messages) to the file now, and waits for every chunk before it.
  void flush();
  // Hands the open chunk to the compressors if its first message was logged at least chunk_span_ns
  // before `now_ns` (so a quiet recording still reaches the disk chunk by chunk).
  void flush_if_older(std::uint64_t now_ns);
  // Finishes the file and renames it to its final path; throws McapError.
  void close();

  const std::string& path() const { return path_; }
  std::string temp_path() const { return path_ + ".part"; }
  // Bytes in the file so far plus the open chunk's uncompressed records (an upper bound of the
  // size the file would have if flushed now, short of the summary).
  std::uint64_t size_estimate() const;
  std::uint64_t message_count() const { return state_.statistics.message_count; }
  std::uint64_t payload_bytes() const { return payload_bytes_; }
  bool closed() const { return closed_; }

 private:
  void write_record_after_chunks(const mcap::Bytes& record);  // a schema or channel, in call order
  // Checks the channel and counts a message of `size` bytes whose record starts at chunk_.size().
  void count_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::size_t size);
  void write_chunk_if_full();
  void write_chunk();                     // hands the open chunk to the pipeline
  void write_chunk_group(ChunkJob& job);  // the pipeline's in-order write
  void write_uncompressed_chunk(const ChunkJob& job, ChunkIndex& index);

  std::string path_;
  McapWriterOptions options_;
  std::unique_ptr<mcap::FileSink> sink_;
  mutable std::mutex sink_mutex_;  // the sink and state_.chunk_indexes: the caller and the pipeline
  mcap::SummaryState state_;
  // The open chunk: its uncompressed records and, per channel, (log_time, offset) of each message.
  ChunkBytes chunk_;
  std::uint32_t chunk_crc_ = 0;      // CRC-32 of chunk_ so far (while moved_ is empty)
  std::vector<MovedPayload> moved_;  // payloads moved in, for their places in chunk_
  std::map<std::uint16_t, std::vector<mcap::IndexEntry>> chunk_index_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  mcap::Bytes scratch_;
  std::uint64_t payload_bytes_ = 0;
  bool closed_ = false;
  std::unique_ptr<ChunkPipeline> pipeline_;  // last: stopped before the members it writes to
};

}  // namespace naoloop::recording
