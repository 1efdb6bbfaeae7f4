// The file an MCAP writer or recovery writes: every write goes to the kernel at once (no user-space
// buffer, so whatever returned is in the file and survives the process being killed), with the
// offset and a running CRC-32 of everything written.
//
// With `durable_every_bytes` > 0 the sink also makes the file durable as it grows: a thread of its
// own calls fdatasync(2) each time start_writeback() finds that many more bytes written, so the
// data is on the disk a few chunks behind the writer (a power cut loses at most that much) and
// sync_and_close() waits only for the rest. The thread sleeps in the kernel while the disk works.
//
// With `direct_io`, large records (write_pieces(): a chunk, its records and its indexes) mostly skip
// the page cache: they are gathered in a block-aligned staging buffer of the sink's own, the whole
// 4 KB blocks go from there to the disk (O_DIRECT) and the partial blocks at either end through the
// page cache, so the file holds every byte as soon as the call returns, as with write(2). The
// kernel's copy into the page cache costs several times the gathering copy (on the development
// machine it was the writer's largest cost after zstd). Where the file system refuses direct I/O
// the sink writes through the page cache.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "platform/recording/chunk_buffer.h"
#include "platform/recording/mcap_format.h"

namespace naoloop::recording::mcap {

// Direct I/O's unit: file offsets, lengths and buffer addresses on multiples of it. 4 KB is a
// multiple of every common disk's logical block (512 B or 4 KB); a file system that needs more
// refuses the first write, and the sink then goes on through the page cache.
inline constexpr std::size_t kFileBlockBytes = 4096;

class FileSink {
 public:
  // Creates or truncates `path`; throws McapError.
  explicit FileSink(const std::string& path, std::uint64_t durable_every_bytes = 0, bool direct_io = false);
  ~FileSink();
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  void write(const void* data, std::size_t size);
  void write(const Bytes& bytes) { write(bytes.data(), bytes.size()); }
  // The same, for bytes whose CRC-32 the caller already has (computed on another thread).
  void write(const void* data, std::size_t size, std::uint32_t crc_of_data);

  // Bytes to write one after the other; `crc` is theirs when `has_crc` (else the sink computes it,
  // with direct I/O as it gathers them).
  struct Piece {
    const void* data;
    std::size_t size;
    bool has_crc;
    std::uint32_t crc;
  };
  // Writes the pieces in order, as the writes above would, with direct I/O where it applies.
  void write_pieces(std::initializer_list<Piece> pieces);
  // Bytes whose CRC-32 the caller has, in a buffer that starts on a block boundary: where they also
  // start and end on block boundaries of the file (a chunk group after another), they go to the disk
  // with direct I/O from where they are, without the gathering copy; else as write_pieces() writes.
  void write_blocks(const std::uint8_t* data, std::size_t size, std::uint32_t crc);

  // Asks the kernel to start writing what was written since the last call to the disk, without
  // waiting for it (advice: ignored where the call is not supported), and wakes the sink's sync
  // thread when durable_every_bytes more were written since it was last woken.
  void start_writeback();
  std::uint64_t offset() const { return offset_; }
  std::uint32_t crc() const { return crc_; }
  void reset_crc() { crc_ = 0; }
  // True while large records go to the disk with direct I/O.
  bool direct() const { return direct_fd_ >= 0; }
  // fsync, close; throws McapError, also for a failed background sync.
  void sync_and_close();

 private:
  void append(const void* data, std::size_t size);  // at offset_, through the page cache
  void write_at(const std::uint8_t* data, std::size_t size, std::uint64_t at);
  std::size_t write_direct(const std::uint8_t* data, std::size_t size, std::uint64_t at);
  void stop_direct() noexcept;
  void sync_loop();
  void stop_syncing() noexcept;

  int fd_ = -1;
  int direct_fd_ = -1;  // the same file opened with O_DIRECT, or -1
  std::string path_;
  std::uint64_t offset_ = 0;
  std::uint64_t writeback_from_ = 0;  // the first byte start_writeback() has not yet handed on
  std::uint32_t crc_ = 0;
  ChunkBytes staging_;  // with direct I/O: block-aligned (chunk_buffer.h: 2 MB aligned from 1 MB on)

  const std::uint64_t durable_every_bytes_;
  std::uint64_t sync_asked_to_ = 0;  // the offset the sync thread was last asked to make durable
  std::mutex sync_mutex_;            // the fields below
  std::condition_variable sync_wanted_;
  std::uint64_t sync_target_ = 0;  // make the file durable up to here
  bool sync_stop_ = false;
  int sync_errno_ = 0;  // the first background fdatasync failure (fsync reports an error only once)
  std::thread syncer_;  // last: started once the fields it uses exist
};

}  // namespace naoloop::recording::mcap
