// How a process that receives and frees large samples (a recorder: camera frames of 600 KB, 30 a
// second, each freed once it is in a chunk) keeps their memory. glibc's defaults give such blocks
// back to the kernel: a block above a threshold that moves with what was freed before is mapped and
// unmapped on its own, and a heap whose top is free beyond another threshold is trimmed, so the next
// frame is faulted in again page by page. With the thresholds fixed, freed frames stay in the heap
// for the next ones: on the 2-core development machine that took 25 ms of processor time off 186 MB
// written at zstd level -50 (the recording benchmark's writer, 10 % of its time beside zstd).
// Call it at the start of the process's main, before its threads start.
#pragma once

#include <malloc.h>

#include <string>

namespace naoloop::util {

// Blocks below this come from the heap, never from a mapping of their own.
inline constexpr int kHeapBlocksBelowBytes = 32 << 20;  // glibc's largest (HEAP_MAX_SIZE / 2)
// A heap keeps up to this much free memory at its top instead of giving it back.
inline constexpr int kKeptFreeHeapBytes = 64 << 20;

// Returns "" on success, else what glibc refused (the process then goes on with its defaults).
inline std::string keep_freed_sample_memory() {
  if (::mallopt(M_MMAP_THRESHOLD, kHeapBlocksBelowBytes) != 1) return "malloc refuses M_MMAP_THRESHOLD";
  if (::mallopt(M_TRIM_THRESHOLD, kKeptFreeHeapBytes) != 1) return "malloc refuses M_TRIM_THRESHOLD";
  return "";
}

}  // namespace naoloop::util
