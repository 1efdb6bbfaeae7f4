#include "platform/recording/chunk_buffer.h"

#include <sys/mman.h>

#include <cstdlib>

namespace naoloop::recording {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kHugeFrom = std::size_t{1} << 20;  // smaller buffers: plain malloc

}  // namespace

void* allocate_chunk_memory(std::size_t bytes) {
  if (bytes < kHugeFrom) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (p == nullptr) throw std::bad_alloc();
    return p;
  }
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
  // Advice only: where huge pages are off or unavailable the memory is ordinary pages.
  (void)::madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_chunk_memory(void* p) noexcept { std::free(p); }

}  // namespace naoloop::recording
