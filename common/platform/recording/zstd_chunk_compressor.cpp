#include "platform/recording/zstd_chunk_compressor.h"

// ZSTD_c_literalCompressionMode is in zstd's advanced API, whose values may change between zstd
// versions: the fast levels check that the library is the one compiled against (Debian 12: 1.5.4).
#define ZSTD_STATIC_LINKING_ONLY
#include <zstd.h>

#include <string>

#include "platform/recording/mcap_types.h"

namespace naoloop::recording {

namespace {

void set_parameter(ZSTD_CCtx* cctx, ZSTD_cParameter parameter, int value, const char* what) {
  const std::size_t result = ZSTD_CCtx_setParameter(cctx, parameter, value);
  if (ZSTD_isError(result)) {
    throw McapError(std::string("zstd refuses ") + what + " " + std::to_string(value) + ": " +
                    ZSTD_getErrorName(result));
  }
}

void configure(ZSTD_CCtx* cctx, int zstd_level) {
  if (zstd_level == 0) return;
  set_parameter(cctx, ZSTD_c_compressionLevel, zstd_level, "compression level");
  if (zstd_level > 0) return;
  if (ZSTD_versionNumber() != ZSTD_VERSION_NUMBER) {
    throw McapError(std::string("zstd fast levels need the zstd this program was built with (") +
                    ZSTD_VERSION_STRING + "), not " + ZSTD_versionString());
  }
  set_parameter(cctx, ZSTD_c_literalCompressionMode, ZSTD_ps_enable, "literal mode");
}

}  // namespace

void check_zstd_level(int zstd_level) {
  if (zstd_level != 0 && (zstd_level < kMinZstdLevel || zstd_level > kMaxZstdLevel)) {
    throw McapError("zstd level " + std::to_string(zstd_level) + " is outside " +
                    std::to_string(kMinZstdLevel) + ".." + std::to_string(kMaxZstdLevel) +
                    " (0: uncompressed)");
  }
}

ZstdChunkCompressor::ZstdChunkCompressor(int zstd_level) : cctx_(nullptr) {
  check_zstd_level(zstd_level);
  cctx_ = ZSTD_createCCtx();
  if (cctx_ == nullptr) throw McapError("cannot create a zstd compression context");
  try {
    configure(cctx_, zstd_level);
  } catch (...) {
    ZSTD_freeCCtx(cctx_);
    throw;
  }
}

ZstdChunkCompressor::~ZstdChunkCompressor() { ZSTD_freeCCtx(cctx_); }

std::size_t ZstdChunkCompressor::compress(const std::uint8_t* data, std::size_t size, ChunkBytes& out,
                                          std::size_t at, std::size_t room_after) {
  const std::size_t bound = ZSTD_compressBound(size);
  if (out.size() < at + bound + room_after) {
    // The last frame is not needed: a fresh buffer instead of resize(), which would copy it over
    // byte by byte (not zeroed: default-initialised); 1 MB more so that the next chunks, a message
    // longer or shorter, fit without growing again.
    ChunkBytes().swap(out);
    out.resize(at + bound + room_after + (1 << 20));
  }
  const std::size_t n = ZSTD_compress2(cctx_, out.data() + at, out.size() - at - room_after, data, size);
  if (ZSTD_isError(n)) throw McapError(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  return n;
}

}  // namespace naoloop::recording
