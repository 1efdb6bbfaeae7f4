#include "calibration/vision/image_decode.h"

// clang-format off
#include <cstdio>  // jpeglib.h needs FILE and size_t declared first
#include <jpeglib.h>
// clang-format on
#include <png.h>

#include <csetjmp>
#include <cstring>

#include "calibration/camera/pinhole_camera.h"
#include "platform/util/input_error.h"

namespace naoloop::vision {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::size_t kPngWidthOffset = 16;  // signature (8), IHDR length and type (8)

std::uint32_t big_endian(const std::uint8_t* bytes, std::size_t at, int count) {
  std::uint32_t v = 0;
  for (int i = 0; i < count; ++i) v = (v << 8) | bytes[at + static_cast<std::size_t>(i)];
  return v;
}

// A JPEG start-of-frame marker (SOF0..SOF15 without DHT, JPG and DAC).
bool is_start_of_frame(std::uint8_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// The decoders' verdict: why the image was refused, in the library's words.
struct Refusal {
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

// --- JPEG (libjpeg-turbo) ---

// libjpeg's error manager, with our way out: its errors and its warnings both refuse the image.
// A warning (emit_message at level -1) is how libjpeg reports a truncated file ("Premature end of
// JPEG file") or corrupt entropy-coded data ("Corrupt JPEG data: ...") while it goes on decoding
// with the rest filled in; trace messages (level 0 and up) are not about the data and are dropped.
struct JpegErrors {
  jpeg_error_mgr pub;
  Refusal* refusal;
};

[[noreturn]] void refuse_jpeg(j_common_ptr cinfo) {
  auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, errors->refusal->message);
  std::longjmp(errors->refusal->jump, 1);
}

void jpeg_message(j_common_ptr cinfo, int msg_level) {
  if (msg_level < 0) refuse_jpeg(cinfo);
}

// OpenCV's CMYK -> BGR (imgcodecs utils.cpp icvCvt_CMYK2BGR_8u_C4C3R), for Adobe's inverted CMYK.
void cmyk_to_bgr(const std::uint8_t* cmyk, std::uint8_t* bgr, int width) {
  for (int x = 0; x < width; ++x, cmyk += 4, bgr += 3) {
    const int k = cmyk[3];
    bgr[2] = static_cast<std::uint8_t>(k - ((255 - cmyk[0]) * k >> 8));
    bgr[1] = static_cast<std::uint8_t>(k - ((255 - cmyk[1]) * k >> 8));
    bgr[0] = static_cast<std::uint8_t>(k - ((255 - cmyk[2]) * k >> 8));
  }
}

// Decodes into `bgr` (allocated by the caller to the header's size); false with the refusal's
// message set if libjpeg refuses. No object with a destructor lives in this frame across setjmp.
bool decode_jpeg(const std::uint8_t* data, std::size_t size, cv::Mat& bgr, Refusal& refusal) {
  jpeg_decompress_struct cinfo;
  JpegErrors errors;
  cinfo.err = jpeg_std_error(&errors.pub);
  errors.pub.error_exit = refuse_jpeg;
  errors.pub.emit_message = jpeg_message;
  errors.refusal = &refusal;
  jpeg_create_decompress(&cinfo);
  if (setjmp(refusal.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  const bool cmyk = cinfo.num_components == 4;  // as OpenCV: four components are (Adobe) CMYK
  cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_BGR;
  jpeg_start_decompress(&cinfo);
  if (static_cast<int>(cinfo.output_width) != bgr.cols || static_cast<int>(cinfo.output_height) != bgr.rows) {
    std::snprintf(refusal.message, sizeof(refusal.message), "decodes to %u x %u px, not the header's %d x %d",
                  cinfo.output_width, cinfo.output_height, bgr.cols, bgr.rows);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  JSAMPARRAY cmyk_row = cmyk ? (*cinfo.mem->alloc_sarray)(reinterpret_cast<j_common_ptr>(&cinfo), JPOOL_IMAGE,
                                                          cinfo.output_width * 4, 1)
                             : nullptr;
  while (cinfo.output_scanline < cinfo.output_height) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(static_cast<int>(cinfo.output_scanline));
    if (cmyk) {
      jpeg_read_scanlines(&cinfo, cmyk_row, 1);
      cmyk_to_bgr(cmyk_row[0], row, bgr.cols);
    } else {
      JSAMPROW rows[1] = {row};
      jpeg_read_scanlines(&cinfo, rows, 1);
    }
  }
  jpeg_finish_decompress(&cinfo);  // reads on to the end marker: a warning there refuses too
  jpeg_destroy_decompress(&cinfo);
  return true;
}

// --- PNG (libpng) ---

struct PngInput {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at;
  Refusal* refusal;
};

[[noreturn]] void refuse_png(png_structp png, png_const_charp message) {
  Refusal* refusal = static_cast<PngInput*>(png_get_error_ptr(png))->refusal;
  std::snprintf(refusal->message, sizeof(refusal->message), "%s", message);
  std::longjmp(refusal->jump, 1);
}

// libpng warns, and goes on, where a chunk's CRC is wrong ("tEXt: CRC error"): damage, refused.
void png_warning_refuses(png_structp png, png_const_charp message) { refuse_png(png, message); }

void read_png_bytes(png_structp png, png_bytep out, std::size_t count) {
  auto* in = static_cast<PngInput*>(png_get_io_ptr(png));
  if (count > in->size - in->at) png_error(png, "the data ends before the image does (truncated)");
  std::memcpy(out, in->data + in->at, count);
  in->at += count;
}

// As decode_jpeg; `rows` points at the rows of `bgr`. The transformations are OpenCV's (imgcodecs
// grfmt_png.cpp) for an 8-bit three-channel result.
bool decode_png(PngInput& in, cv::Mat& bgr, png_bytep* rows, Refusal& refusal) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &in, refuse_png, png_warning_refuses);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    std::snprintf(refusal.message, sizeof(refusal.message), "libpng cannot start (out of memory)");
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(refusal.jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &in, read_png_bytes);
  png_set_benign_errors(png, 0);  // "Too much image data", "Extra compressed data": refused
  // The ancillary chunks (all but tRNS) are not read, so their contents (gamma, colour profiles, text)
  // cannot refuse a whole image; their CRCs are still checked as they are skipped.
  png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
  png_read_info(png, info);
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int depth = 0;
  int color_type = 0;
  png_get_IHDR(png, info, &width, &height, &depth, &color_type, nullptr, nullptr, nullptr);
  if (static_cast<int>(width) != bgr.cols || static_cast<int>(height) != bgr.rows) {
    png_error(png, "the image's size is not the header's");
  }
  if (depth == 16) png_set_strip_16(png);
  png_set_strip_alpha(png);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((color_type & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (color_type & PNG_COLOR_MASK_COLOR) {
    png_set_bgr(png);
  } else {
    png_set_gray_to_rgb(png);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(bgr.cols) * 3) {
    png_error(png, "the rows do not convert to 8-bit BGR");
  }
  png_read_image(png, rows);
  png_read_end(png, info);  // the chunks after the image data, up to IEND (missing IEND: refused)
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

ImageFormat image_format(const std::uint8_t* data, std::size_t size) {
  if (size >= sizeof(kPngSignature) && std::memcmp(data, kPngSignature, sizeof(kPngSignature)) == 0) {
    return ImageFormat::kPng;
  }
  if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) return ImageFormat::kJpeg;
  return ImageFormat::kUnknown;
}

cv::Size image_header_size(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  switch (image_format(bytes, size)) {
    case ImageFormat::kPng:
      if (size < kPngWidthOffset + 8) throw util::InputError(source, "", "truncated PNG header");
      return {
          static_cast<int>(std::min<std::uint32_t>(big_endian(bytes, kPngWidthOffset, 4), INT32_MAX)),
          static_cast<int>(std::min<std::uint32_t>(big_endian(bytes, kPngWidthOffset + 4, 4), INT32_MAX))};
    case ImageFormat::kJpeg: {
      std::size_t at = 2;
      while (at + 4 <= size) {
        if (bytes[at] != 0xFF) break;
        const std::uint8_t marker = bytes[at + 1];
        if (marker == 0xFF) {  // fill byte
          ++at;
          continue;
        }
        const std::uint32_t length = big_endian(bytes, at + 2, 2);
        if (is_start_of_frame(marker)) {
          if (at + 9 > size) break;
          return {static_cast<int>(big_endian(bytes, at + 7, 2)),
                  static_cast<int>(big_endian(bytes, at + 5, 2))};
        }
        if (length < 2) break;
        at += 2 + length;
      }
      throw util::InputError(source, "", "JPEG without a readable frame header (truncated or corrupt)");
    }
    case ImageFormat::kUnknown:
      break;
  }
  throw util::InputError(source, "", "cannot decode the image: not a PNG or JPEG");
}

cv::Mat decode_image_bytes(const std::uint8_t* data, std::size_t size, const std::string& source) {
  const cv::Size header = image_header_size(data, size, source);
  if (header.width < 1 || header.height < 1 || header.width > camera::kMaxImageSidePx ||
      header.height > camera::kMaxImageSidePx) {
    throw util::InputError(source, "",
                           "image of " + std::to_string(header.width) + " x " +
                               std::to_string(header.height) + " px: each side must be 1.." +
                               std::to_string(camera::kMaxImageSidePx) + " px (kMaxImageSidePx)");
  }
  cv::Mat bgr(header, CV_8UC3);
  Refusal refusal;
  if (image_format(data, size) == ImageFormat::kJpeg) {
    if (!decode_jpeg(data, size, bgr, refusal)) {
      throw util::InputError(source, "", std::string("damaged JPEG: ") + refusal.message);
    }
    return bgr;
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(bgr.rows));
  for (int y = 0; y < bgr.rows; ++y) rows[static_cast<std::size_t>(y)] = bgr.ptr<png_byte>(y);
  PngInput in{data, size, 0, &refusal};
  if (!decode_png(in, bgr, rows.data(), refusal)) {
    throw util::InputError(source, "", std::string("damaged PNG: ") + refusal.message);
  }
  return bgr;
}

}  // namespace naoloop::vision
