#include "platform/recording/chunk_pipeline.h"

#include <sched.h>

#include <string>

#include "platform/recording/mcap_types.h"

namespace naoloop::recording {
namespace {

// The processors this process may run on (its affinity mask; 1 if it cannot be read).
int processors_available() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof(set), &set) != 0) return 1;
  const int count = CPU_COUNT(&set);
  return count > 0 ? count : 1;
}

}  // namespace

ChunkPipeline::ChunkPipeline(int zstd_level, int threads, std::size_t max_in_flight, WriteFn write)
    : zstd_level_(zstd_level),
      max_in_flight_(max_in_flight < 1 ? 1 : max_in_flight),
      caller_helps_(threads < processors_available()),
      write_(std::move(write)) {
  caller_compressor_ = std::make_unique<ZstdChunkCompressor>(zstd_level_);
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
  if (threads > 0) writer_ = std::thread([this] { writer_loop(); });
}

ChunkPipeline::~ChunkPipeline() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    try {
      finish_locked(lock, 0);
    } catch (...) {  // kept in error_; the caller did not ask for it
    }
    stop_ = true;
  }
  work_ready_.notify_all();
  oldest_done_.notify_all();
  for (auto& worker : workers_) worker.join();
  if (writer_.joinable()) writer_.join();
}

std::unique_ptr<ChunkJob> ChunkPipeline::take_empty() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.empty()) return std::make_unique<ChunkJob>();
  auto job = std::move(free_.back());
  free_.pop_back();
  return job;
}

void ChunkPipeline::submit(std::unique_ptr<ChunkJob> job) {
  job->done = job->failed = false;
  std::unique_lock<std::mutex> lock(mutex_);
  rethrow_locked();
  pending_bytes_ += job->records.size();
  to_compress_.push_back(job.get());
  in_order_.push_back(std::move(job));
  if (!workers_.empty()) work_ready_.notify_one();
  finish_locked(lock, workers_.empty() ? 0 : max_in_flight_);
}

void ChunkPipeline::wait_idle() {
  std::unique_lock<std::mutex> lock(mutex_);
  finish_locked(lock, 0);
}

// Until at most `keep` chunks are in flight. Where a processor is left beside the workers, the
// caller compresses the oldest waiting chunk itself rather than sleep while there is work; where the
// workers have every processor, it waits: a third compressor could only take turns with them, and
// while it compressed it would fill no chunk, so the workers would run dry (measured on 2 cores).
void ChunkPipeline::finish_locked(std::unique_lock<std::mutex>& lock, std::size_t keep) {
  while (in_order_.size() > keep && error_ == nullptr) {
    if (to_compress_.empty() || !caller_helps_) {
      progress_.wait(lock);
      continue;
    }
    ChunkJob* job = to_compress_.front();
    to_compress_.pop_front();
    compress_and_write(caller_compressor_.get(), *job, lock);
  }
  rethrow_locked();
}

std::uint64_t ChunkPipeline::pending_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_bytes_;
}

void ChunkPipeline::worker_loop() {
  // Null if zstd could not set one up (the caller's, with the same level, could): each chunk then fails.
  std::unique_ptr<ZstdChunkCompressor> compressor;
  try {
    compressor = std::make_unique<ZstdChunkCompressor>(zstd_level_);
  } catch (...) {
  }
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [this] { return stop_ || !to_compress_.empty(); });
    if (to_compress_.empty()) return;  // stop_ and nothing left
    ChunkJob* job = to_compress_.front();
    to_compress_.pop_front();
    compress_and_write(compressor.get(), *job, lock);
  }
}

// Writes the chunks in order as they are compressed, so that no compressing thread waits for the
// disk (a write can block while the kernel writes the file back or commits its journal).
void ChunkPipeline::writer_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    oldest_done_.wait(lock, [this] { return stop_ || (!in_order_.empty() && in_order_.front()->done); });
    if (in_order_.empty() || !in_order_.front()->done) return;  // stop_ and nothing left
    write_done_in_order(lock);
  }
}

// Called with the lock held; compresses without it, then has what is ready written in order (by
// the writer thread if there is one, else here).
void ChunkPipeline::compress_and_write(ZstdChunkCompressor* compressor, ChunkJob& job,
                                       std::unique_lock<std::mutex>& lock) {
  lock.unlock();
  std::exception_ptr failure;
  try {
    if (compressor == nullptr) throw McapError("cannot create a zstd compression context");
    compress(*compressor, job);
  } catch (...) {
    failure = std::current_exception();
  }
  lock.lock();
  job.done = true;
  if (failure) {
    job.failed = true;
    if (!error_) error_ = failure;
    progress_.notify_all();
  }
  if (!writer_.joinable()) {
    write_done_in_order(lock);
  } else if (in_order_.front()->done) {
    oldest_done_.notify_one();
  }
}

namespace {

// Copies the moved payloads into their places in the records and returns the records' CRC-32,
// computed in one pass in file order (each payload as it is copied in, from the cache).
std::uint32_t place_moved_payloads(ChunkJob& job) {
  std::uint32_t crc = 0;
  std::size_t done = 0;
  for (const auto& payload : job.moved) {
    crc = mcap::crc32(crc, job.records.data() + done, payload.offset - done);
    crc = mcap::copy_with_crc32(job.records.data() + payload.offset, payload.bytes.data(),
                                payload.bytes.size(), crc);
    done = payload.offset + payload.bytes.size();
  }
  crc = mcap::crc32(crc, job.records.data() + done, job.records.size() - done);
  job.moved.clear();  // the payloads' memory goes back now, not when the chunk is written
  return crc;
}

}  // namespace

void ChunkPipeline::compress(ZstdChunkCompressor& compressor, ChunkJob& job) const {
  if (!job.moved.empty()) job.crc = place_moved_payloads(job);
  job.group.size = 0;
  if (zstd_level_ == 0) return;
  const std::size_t frame_size =
      compressor.compress(job.records.data(), job.records.size(), job.group.bytes, mcap::kZstdChunkHeadBytes,
                          mcap::chunk_group_tail_room(job.index));
  mcap::take_frame(job.group, frame_size);
  mcap::lay_out(job.group, job.fields(), job.index, 0);  // chunks after chunks start on a block boundary
}

// Called with the lock held. One thread at a time writes; it keeps going while the oldest pending
// job is done, so a job finished while another thread writes is picked up by that thread.
void ChunkPipeline::write_done_in_order(std::unique_lock<std::mutex>& lock) {
  if (writing_) return;
  writing_ = true;
  while (!in_order_.empty() && in_order_.front()->done) {
    // The job stays in in_order_ while it is written, so that wait_idle() and flush() return only
    // once it is in the file (submit() only appends: the reference stays valid).
    ChunkJob& oldest = *in_order_.front();
    if (!oldest.failed && !error_) {
      lock.unlock();
      std::exception_ptr failure;
      try {
        write_(oldest);
      } catch (...) {
        failure = std::current_exception();
      }
      lock.lock();
      if (failure && !error_) error_ = failure;
    }
    std::unique_ptr<ChunkJob> job = std::move(in_order_.front());
    in_order_.pop_front();
    pending_bytes_ -= job->records.size();
    job->records.clear();
    job->moved.clear();
    job->index.clear();
    free_.push_back(std::move(job));
    progress_.notify_all();
  }
  writing_ = false;
}

void ChunkPipeline::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

}  // namespace naoloop::recording
