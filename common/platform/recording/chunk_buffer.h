// Byte buffers for chunks (a few MB each, recycled from chunk to chunk): the memory is requested on
// 2 MB boundaries with transparent huge pages advised, so a fresh buffer costs one page fault per
// 2 MB instead of one per 4 KB, and growing a vector does not zero what the next write overwrites
// anyway. Freed large buffers are kept for the process's next ones (up to kKeptChunkMemoryBytes,
// about what one writer with the default options holds), so a recorder that starts a new file
// (or the next writer of a benchmark) reuses memory that is already mapped: faulting in and
// unmapping a fresh writer's buffers cost 10-15 ms per writer, 5 % of its time at zstd level -50.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

namespace naoloop::recording {

// Freed buffers of 1 MB and more kept for reuse, at most this much in all (the rest is freed).
inline constexpr std::size_t kKeptChunkMemoryBytes = std::size_t{96} << 20;

// Buffers of 1 MB and more start on a 2 MB boundary with huge pages advised (or are a kept buffer
// of the same size rounded up to 2 MB); smaller ones are malloc's. `bytes` when freeing is the
// size asked for.
void* allocate_chunk_memory(std::size_t bytes);
void free_chunk_memory(void* p, std::size_t bytes) noexcept;
// The bytes kept for reuse now.
std::size_t kept_chunk_memory_bytes();

template <typename T>
struct ChunkAllocator {
  using value_type = T;
  ChunkAllocator() noexcept = default;
  template <typename U>
  ChunkAllocator(const ChunkAllocator<U>&) noexcept {}  // NOLINT: converting, as allocators are

  T* allocate(std::size_t n) { return static_cast<T*>(allocate_chunk_memory(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_chunk_memory(p, n * sizeof(T)); }

  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: not zeroed
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <typename U>
  bool operator==(const ChunkAllocator<U>&) const noexcept {
    return true;
  }
  template <typename U>
  bool operator!=(const ChunkAllocator<U>&) const noexcept {
    return false;
  }
};

using ChunkBytes = std::vector<std::uint8_t, ChunkAllocator<std::uint8_t>>;

}  // namespace naoloop::recording
