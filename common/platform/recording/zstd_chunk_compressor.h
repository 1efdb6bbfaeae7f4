// One zstd compression context with the recorder's settings for a level, used by one thread at a
// time: levels 1..19 as zstd's, and zstd's fast (negative) levels with the literals still
// Huffman-coded. Camera images are mostly sensor noise, which LZ matching cannot use: the entropy
// coding of their literals is nearly all the gain, and zstd's fast levels would store literals raw
// (1.0-1.1x instead of 1.33-1.38x on the benchmark's YUV422 frames); with it kept, a fast level
// only shortens the match search (level -50: 2.4x level 1's speed for files 10 % larger).
#pragma once

#include <cstddef>
#include <cstdint>

#include "platform/recording/chunk_buffer.h"

struct ZSTD_CCtx_s;

namespace naoloop::recording {

// The zstd levels the recorder offers: zstd's fast levels go further than -50 for little more speed
// on images, and its levels above 19 need much more memory for little more compression.
inline constexpr int kMinZstdLevel = -50;
inline constexpr int kMaxZstdLevel = 19;

// Throws McapError naming `zstd_level` unless it is 0 (uncompressed) or a level offered.
void check_zstd_level(int zstd_level);

class ZstdChunkCompressor {
 public:
  // Throws McapError for a level outside kMinZstdLevel..kMaxZstdLevel (or 0), if zstd cannot make a
  // context, or (for a fast level) if the zstd library at run time is not the one built against.
  explicit ZstdChunkCompressor(int zstd_level);
  ~ZstdChunkCompressor();
  ZstdChunkCompressor(const ZstdChunkCompressor&) = delete;
  ZstdChunkCompressor& operator=(const ZstdChunkCompressor&) = delete;

  // Compresses `size` bytes into one zstd frame at out[at] (`out` too small for it and `room_after`
  // bytes more is replaced by a larger buffer, its old bytes dropped; never shrunk or zeroed);
  // returns the frame's size. Throws McapError.
  std::size_t compress(const std::uint8_t* data, std::size_t size, ChunkBytes& out, std::size_t at = 0,
                       std::size_t room_after = 0);

 private:
  ZSTD_CCtx_s* cctx_;
};

}  // namespace naoloop::recording
