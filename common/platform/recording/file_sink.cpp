#include "platform/recording/file_sink.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "platform/recording/mcap_types.h"

namespace naoloop::recording::mcap {
namespace {

constexpr std::size_t kBlock = kFileBlockBytes;
// Smaller records are not worth gathering: they go through the page cache.
constexpr std::size_t kDirectFrom = 256 << 10;

}  // namespace

FileSink::FileSink(const std::string& path, std::uint64_t durable_every_bytes, bool direct_io)
    : path_(path), durable_every_bytes_(durable_every_bytes) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw McapError("cannot create " + path + ": " + std::strerror(errno));
  if (direct_io) direct_fd_ = ::open(path.c_str(), O_WRONLY | O_DIRECT | O_CLOEXEC);  // -1: not here
  if (durable_every_bytes_ > 0) syncer_ = std::thread([this] { sync_loop(); });
}

FileSink::~FileSink() {
  stop_syncing();
  stop_direct();
  if (fd_ >= 0) ::close(fd_);
}

void FileSink::sync_loop() {
  std::unique_lock<std::mutex> lock(sync_mutex_);
  std::uint64_t durable_to = 0;
  for (;;) {
    sync_wanted_.wait(lock, [&] { return sync_stop_ || sync_target_ > durable_to; });
    if (sync_stop_) return;
    const std::uint64_t target = sync_target_;
    lock.unlock();
    const int result = ::fdatasync(fd_);  // fd_ stays open until this thread is joined
    const int error = errno;
    lock.lock();
    if (result != 0 && sync_errno_ == 0) sync_errno_ = error;
    durable_to = target;
  }
}

void FileSink::stop_syncing() noexcept {
  if (!syncer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(sync_mutex_);
    sync_stop_ = true;
  }
  sync_wanted_.notify_one();
  syncer_.join();
}

void FileSink::stop_direct() noexcept {
  if (direct_fd_ >= 0) ::close(direct_fd_);
  direct_fd_ = -1;
}

// Through the page cache, at `at` (both descriptors write at explicit offsets).
void FileSink::write_at(const std::uint8_t* data, std::size_t size, std::uint64_t at) {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd_, data, size, static_cast<off_t>(at));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw McapError("cannot write " + path_ + ": " + std::strerror(errno));
    }
    data += n;
    at += static_cast<std::uint64_t>(n);
    size -= static_cast<std::size_t>(n);
  }
}

// Whole blocks with O_DIRECT; returns how many bytes went. At the first refusal (alignment the file
// system does not take, or any error) direct I/O stops for good and the caller writes the rest
// through the page cache, where a real error shows again and is thrown.
std::size_t FileSink::write_direct(const std::uint8_t* data, std::size_t size, std::uint64_t at) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pwrite(direct_fd_, data + done, size - done, static_cast<off_t>(at + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || static_cast<std::size_t>(n) % kBlock != 0) {
      if (n > 0) done += static_cast<std::size_t>(n);
      stop_direct();
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  return done;
}

void FileSink::append(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  write_at(bytes, size, offset_);
  offset_ += size;
}

void FileSink::write(const void* data, std::size_t size) {
  append(data, size);
  crc_ = crc32(crc_, data, size);
}

void FileSink::write(const void* data, std::size_t size, std::uint32_t crc_of_data) {
  append(data, size);
  crc_ = crc32_combine(crc_, crc_of_data, size);
}

void FileSink::write_pieces(std::initializer_list<Piece> pieces) {
  std::size_t total = 0;
  for (const auto& piece : pieces) total += piece.size;
  if (!direct() || total < kDirectFrom) {
    for (const auto& piece : pieces) {
      piece.has_crc ? write(piece.data, piece.size, piece.crc) : write(piece.data, piece.size);
    }
    return;
  }
  // The staging buffer starts at the file's last block boundary (the `lead` bytes before the end are
  // in the file already, and staged nowhere): the end of that block goes through the page cache, the
  // whole blocks after it with O_DIRECT, what is left of the last one through the page cache again.
  // No direct write touches a block the page cache holds.
  const std::size_t lead = static_cast<std::size_t>(offset_ % kBlock);
  const std::size_t used = lead + total;
  if (staging_.size() < used) {  // a fresh buffer: resize() would copy the old bytes over first
    ChunkBytes().swap(staging_);
    staging_.resize(std::max<std::size_t>(used + (1 << 20), 2 << 20));
  }
  std::size_t at = lead;
  for (const auto& piece : pieces) {
    if (piece.size == 0) continue;
    std::uint32_t crc = piece.crc;
    if (piece.has_crc) {
      std::memcpy(staging_.data() + at, piece.data, piece.size);
    } else {
      crc = copy_with_crc32(staging_.data() + at, piece.data, piece.size, 0);  // one pass over the piece
    }
    crc_ = crc32_combine(crc_, crc, piece.size);
    at += piece.size;
  }
  const std::uint64_t block_start = offset_ - lead;
  const std::size_t first_whole = lead == 0 ? 0 : kBlock;
  const std::size_t whole_end = used / kBlock * kBlock;  // > first_whole: total >= kDirectFrom
  write_at(staging_.data() + lead, first_whole - lead, block_start + lead);
  const std::size_t direct_end =
      first_whole +
      write_direct(staging_.data() + first_whole, whole_end - first_whole, block_start + first_whole);
  write_at(staging_.data() + direct_end, used - direct_end, block_start + direct_end);
  offset_ += total;
}

void FileSink::write_blocks(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  const bool on_blocks =
      offset_ % kBlock == 0 && size % kBlock == 0 && reinterpret_cast<std::uintptr_t>(data) % kBlock == 0;
  if (!direct() || !on_blocks || size < kDirectFrom) {
    write_pieces({{data, size, true, crc}});
    return;
  }
  const std::size_t done = write_direct(data, size, offset_);
  write_at(data + done, size - done, offset_ + done);  // after a refusal: through the page cache
  crc_ = crc32_combine(crc_, crc, size);
  offset_ += size;
}

void FileSink::start_writeback() {
  if (fd_ < 0 || offset_ <= writeback_from_) return;
  (void)::sync_file_range(fd_, static_cast<off64_t>(writeback_from_),
                          static_cast<off64_t>(offset_ - writeback_from_), SYNC_FILE_RANGE_WRITE);
  writeback_from_ = offset_;
  if (durable_every_bytes_ > 0 && offset_ - sync_asked_to_ >= durable_every_bytes_) {
    sync_asked_to_ = offset_;
    {
      std::lock_guard<std::mutex> lock(sync_mutex_);
      sync_target_ = offset_;
    }
    sync_wanted_.notify_one();
  }
}

void FileSink::sync_and_close() {
  if (fd_ < 0) return;
  stop_syncing();
  stop_direct();
  const int synced = ::fsync(fd_);
  const int error = synced != 0 ? errno : 0;
  const int closed = ::close(fd_);
  const int close_error = closed != 0 ? errno : 0;
  fd_ = -1;
  const int first = sync_errno_ != 0 ? sync_errno_ : error != 0 ? error : close_error;
  if (first != 0) throw McapError("cannot finish writing " + path_ + ": " + std::strerror(first));
}

}  // namespace naoloop::recording::mcap
