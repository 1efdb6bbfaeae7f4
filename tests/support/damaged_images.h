// Whole and damaged PNG and JPEG bytes for the tests of every path that decodes an image (image
// files, JPEG camera images, stored sample images): each damage as a disk, a link or a killed writer
// leaves it. Header-only; the test links OpenCV (imgcodecs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace naoloop::test {

using ImageBytes = std::vector<std::uint8_t>;

// A textured 160 x 120 BGR image (gradients and a checkerboard): its JPEG has many bytes of scan.
inline cv::Mat textured_image() {
  cv::Mat image(120, 160, CV_8UC3);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const bool dark = ((r / 10) + (c / 10)) % 2 == 0;
      image.at<cv::Vec3b>(r, c) =
          cv::Vec3b(static_cast<std::uint8_t>(dark ? r : 255 - r), static_cast<std::uint8_t>(c),
                    static_cast<std::uint8_t>((r * c) % 256));
    }
  }
  return image;
}

inline ImageBytes encode(const cv::Mat& image, const std::string& extension,
                         const std::vector<int>& params = {}) {
  ImageBytes bytes;
  if (!cv::imencode(extension, image, bytes, params)) throw std::runtime_error("cannot encode " + extension);
  return bytes;
}

// The PNG chunk CRC (ISO 3309 CRC-32, bit by bit).
inline std::uint32_t png_crc(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char ch : bytes) {
    crc ^= static_cast<std::uint8_t>(ch);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

inline ImageBytes whole_jpeg() { return encode(textured_image(), ".jpg", {cv::IMWRITE_JPEG_QUALITY, 90}); }
inline ImageBytes whole_png() { return encode(textured_image(), ".png"); }

inline ImageBytes first_bytes(const ImageBytes& bytes, std::size_t count) {
  return ImageBytes(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(count));
}

// Where the JPEG's (first) scan starts: the byte after its SOS segment.
inline std::size_t jpeg_scan_start(const ImageBytes& jpeg) {
  std::size_t at = 2;
  while (at + 4 <= jpeg.size() && jpeg[at] == 0xFF) {
    const std::size_t length = static_cast<std::size_t>(jpeg[at + 2] << 8 | jpeg[at + 3]);
    if (jpeg[at + 1] == 0xDA) return at + 2 + length;
    at += 2 + length;
  }
  throw std::runtime_error("no scan in the JPEG");
}

// Cut in the middle of the scan, as a transfer that stopped.
inline ImageBytes truncated_jpeg() {
  const ImageBytes whole = whole_jpeg();
  return first_bytes(whole, (jpeg_scan_start(whole) + whole.size()) / 2);
}

// All of the scan, without the end-of-image marker (FF D9).
inline ImageBytes jpeg_without_end_marker() {
  const ImageBytes whole = whole_jpeg();
  return first_bytes(whole, whole.size() - 2);
}

// A run of bytes in the middle of the scan overwritten (a bad sector; the file keeps its length).
inline ImageBytes jpeg_with_corrupt_scan() {
  ImageBytes bytes = whole_jpeg();
  const std::size_t middle = (jpeg_scan_start(bytes) + bytes.size()) / 2;
  for (std::size_t i = middle; i < middle + 16; ++i) bytes[i] = 0x00;
  return bytes;
}

inline ImageBytes truncated_png() {
  const ImageBytes whole = whole_png();
  return first_bytes(whole, whole.size() / 2);
}

// The byte offset of the first chunk of `type` ("IDAT"); throws if there is none.
inline std::size_t png_chunk(const ImageBytes& png, const std::string& type) {
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::size_t length =
        static_cast<std::size_t>(png[at] << 24 | png[at + 1] << 16 | png[at + 2] << 8 | png[at + 3]);
    if (std::string(png.begin() + static_cast<std::ptrdiff_t>(at + 4),
                    png.begin() + static_cast<std::ptrdiff_t>(at + 8)) == type) {
      return at;
    }
    at += 12 + length;
  }
  throw std::runtime_error("no " + type + " chunk in the PNG");
}

// One bit of the first IDAT chunk's CRC flipped.
inline ImageBytes png_with_bad_image_data_crc() {
  ImageBytes bytes = whole_png();
  const std::size_t at = png_chunk(bytes, "IDAT");
  const std::size_t length =
      static_cast<std::size_t>(bytes[at] << 24 | bytes[at + 1] << 16 | bytes[at + 2] << 8 | bytes[at + 3]);
  bytes[at + 8 + length] ^= 0x01;
  return bytes;
}

// A text chunk (ancillary, "tEXt") inserted after IHDR with a wrong CRC; the pixels are untouched,
// the file is not: libpng warns ("tEXt: CRC error") and OpenCV returns the image.
inline ImageBytes png_with_bad_text_chunk_crc() {
  const ImageBytes whole = whole_png();
  const std::size_t after_ihdr = 8 + 12 + 13;
  const std::string body = std::string("tEXt") + "Comment" + '\0' + "damaged";
  ImageBytes chunk = {0, 0, 0, static_cast<std::uint8_t>(body.size() - 4)};
  chunk.insert(chunk.end(), body.begin(), body.end());
  const std::uint32_t crc = png_crc(body) ^ 0x1u;
  for (int shift = 24; shift >= 0; shift -= 8) chunk.push_back(static_cast<std::uint8_t>(crc >> shift));
  ImageBytes bytes;
  bytes.reserve(whole.size() + chunk.size());
  bytes.insert(bytes.end(), whole.begin(), whole.begin() + after_ihdr);
  bytes.insert(bytes.end(), chunk.begin(), chunk.end());
  bytes.insert(bytes.end(), whole.begin() + after_ihdr, whole.end());
  return bytes;
}

}  // namespace naoloop::test
