// Compresses MCAP chunks on worker threads and hands them back in the order they were submitted.
//
// The thread that fills chunks (the MCAP writer's caller) only copies records (and computes their
// CRC as it copies them); each finished chunk is submitted, a worker compresses it (zstd, one
// context per worker) and lays it out for the disk with its indexes (chunk_group.h), and the
// chunks are written, one at a time and strictly in submission order, by a writer thread of the
// pipeline's own, so no compressing thread waits while a write blocks (the kernel may hold a write
// while it writes the file back or commits its journal). At most `max_in_flight` chunks wait at once, so a
// writer faster than the compressors is slowed down, never buffered without end: beyond that submit()
// waits for room, or, where the process has more processors than workers, compresses waiting chunks
// itself (and waits only for chunks a worker holds). Where the workers have every processor a third
// compressor could only take turns with them, and the chunks it did not fill meanwhile would leave them
// idle (on 2 cores it cost 10-15 % of the writer's speed).
//
// With 0 threads everything happens inside submit() on the caller's thread.
// A failure (compression or the write callback throwing) is kept and thrown by the next submit()
// or wait_idle(); chunks after it are not written.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "platform/recording/chunk_group.h"
#include "platform/recording/mcap_format.h"
#include "platform/recording/zstd_chunk_compressor.h"

namespace naoloop::recording {

// A payload the caller gave up (McapWriter::write with a vector): the pipeline copies it into the
// chunk's records at `offset` before compressing them, on a worker instead of the caller's thread.
struct MovedPayload {
  std::size_t offset;
  std::vector<std::uint8_t> bytes;
};

struct ChunkJob {
  // Filled by the submitter.
  ChunkBytes records;               // the chunk's uncompressed records (without the moved payloads)
  std::vector<MovedPayload> moved;  // in offset order; the pipeline empties it
  std::uint32_t crc = 0;            // CRC-32 of `records` (with `moved`: computed by the pipeline)
  std::map<std::uint16_t, std::vector<mcap::IndexEntry>> index;  // per channel: (log time, offset)
  std::uint64_t start_time_ns = 0;
  std::uint64_t end_time_ns = 0;
  // Filled by the pipeline before the write callback sees the job: compressed, the Chunk record and
  // its Message Index records laid out for a file offset on a block boundary (chunk_group.h; the
  // buffer keeps its size across chunks: no zeroing each time); uncompressed, left empty.
  mcap::ChunkGroup group;

  bool compressed() const { return group.size > 0; }
  mcap::ChunkFields fields() const { return {start_time_ns, end_time_ns, records.size(), crc}; }
  bool done = false;
  bool failed = false;
};

class ChunkPipeline {
 public:
  using WriteFn = std::function<void(ChunkJob&)>;  // may lay the group out again for its offset

  // `zstd_level` 1..19 as zstd's, kMinZstdLevel..-1 its fast levels (with literals still entropy
  // coded), 0 stores chunks uncompressed. Throws McapError for a level outside these or if zstd
  // cannot be set up.
  ChunkPipeline(int zstd_level, int threads, std::size_t max_in_flight, WriteFn write);
  // Waits for the submitted chunks, then stops the workers (errors are lost: call wait_idle()).
  ~ChunkPipeline();
  ChunkPipeline(const ChunkPipeline&) = delete;
  ChunkPipeline& operator=(const ChunkPipeline&) = delete;

  // An empty job to fill (recycled: its buffers keep their capacity).
  std::unique_ptr<ChunkJob> take_empty();
  void submit(std::unique_ptr<ChunkJob> job);
  // Returns once every submitted chunk is written; rethrows a failure.
  void wait_idle();
  // Uncompressed bytes submitted but not yet written.
  std::uint64_t pending_bytes() const;

 private:
  void worker_loop();
  void writer_loop();
  void finish_locked(std::unique_lock<std::mutex>& lock, std::size_t keep);
  void compress_and_write(ZstdChunkCompressor* compressor, ChunkJob& job, std::unique_lock<std::mutex>& lock);
  void compress(ZstdChunkCompressor& compressor, ChunkJob& job) const;
  void write_done_in_order(std::unique_lock<std::mutex>& lock);
  void rethrow_locked();

  const int zstd_level_;
  const std::size_t max_in_flight_;
  const bool caller_helps_;  // fewer workers than processors: submit() compresses when in_flight is full
  WriteFn write_;
  std::unique_ptr<ZstdChunkCompressor> caller_compressor_;  // the submitting thread's, when it helps

  mutable std::mutex mutex_;
  std::condition_variable work_ready_;   // a job to compress, or stop
  std::condition_variable progress_;     // a job written (room to submit, maybe idle)
  std::condition_variable oldest_done_;  // the oldest job is compressed (for writer_), or stop
  std::deque<ChunkJob*> to_compress_;
  std::deque<std::unique_ptr<ChunkJob>> in_order_;  // every job submitted and not yet written
  std::vector<std::unique_ptr<ChunkJob>> free_;
  std::uint64_t pending_bytes_ = 0;
  bool writing_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
  std::thread writer_;  // with workers: writes every chunk, in order
};

}  // namespace naoloop::recording
