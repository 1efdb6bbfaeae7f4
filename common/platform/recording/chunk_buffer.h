// Byte buffers for chunks (a few MB each, recycled from chunk to chunk): the memory is requested on
// 2 MB boundaries with transparent huge pages advised, so a fresh buffer costs one page fault per
// 2 MB instead of one per 4 KB (page faults are most of a fresh writer's cost), and growing a
// vector does not zero what the next write overwrites anyway.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

namespace naoloop::recording {

// Buffers of 1 MB and more start on a 2 MB boundary with huge pages advised; smaller ones are malloc's.
void* allocate_chunk_memory(std::size_t bytes);
void free_chunk_memory(void* p) noexcept;

template <typename T>
struct ChunkAllocator {
  using value_type = T;
  ChunkAllocator() noexcept = default;
  template <typename U>
  ChunkAllocator(const ChunkAllocator<U>&) noexcept {}  // NOLINT: converting, as allocators are

  T* allocate(std::size_t n) { return static_cast<T*>(allocate_chunk_memory(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { free_chunk_memory(p); }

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
