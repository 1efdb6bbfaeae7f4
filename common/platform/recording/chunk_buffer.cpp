#include "platform/recording/chunk_buffer.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace naoloop::recording {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kHugeFrom = std::size_t{1} << 20;  // smaller buffers: plain malloc

std::size_t rounded_size(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

// The large buffers freed last, kept for the next ones of the same rounded size (at most
// kKeptChunkMemoryBytes in all). Never destroyed: a writer may free its buffers at exit.
class KeptBuffers {
 public:
  void* take(std::size_t rounded) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it =
        std::find_if(kept_.begin(), kept_.end(), [&](const Block& b) { return b.bytes == rounded; });
    if (it == kept_.end()) return nullptr;
    void* p = it->p;
    kept_bytes_ -= rounded;
    *it = kept_.back();
    kept_.pop_back();
    return p;
  }
  bool keep(void* p, std::size_t rounded) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (kept_bytes_ + rounded > kKeptChunkMemoryBytes) return false;
    kept_.push_back({p, rounded});
    kept_bytes_ += rounded;
    return true;
  }
  std::size_t bytes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return kept_bytes_;
  }

 private:
  struct Block {
    void* p;
    std::size_t bytes;
  };
  std::mutex mutex_;
  std::vector<Block> kept_;
  std::size_t kept_bytes_ = 0;
};

KeptBuffers& kept_buffers() {
  static auto* kept = new KeptBuffers();  // NOLINT: deliberately never destroyed
  return *kept;
}

}  // namespace

void* allocate_chunk_memory(std::size_t bytes) {
  if (bytes < kHugeFrom) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (p == nullptr) throw std::bad_alloc();
    return p;
  }
  const std::size_t rounded = rounded_size(bytes);
  if (void* p = kept_buffers().take(rounded)) return p;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
  // Advice only: where huge pages are off or unavailable the memory is ordinary pages.
  (void)::madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_chunk_memory(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  if (bytes >= kHugeFrom) {
    try {
      if (kept_buffers().keep(p, rounded_size(bytes))) return;
    } catch (...) {  // no room to remember it: freed below
    }
  }
  std::free(p);
}

std::size_t kept_chunk_memory_bytes() { return kept_buffers().bytes(); }

}  // namespace naoloop::recording
