// The one decoder of PNG and JPEG bytes (image files, stored sample images, JPEG camera images).
//
// Strict: an image is returned whole or not at all. OpenCV's imdecode returns a full-size image for a
// truncated or corrupt JPEG (libjpeg only warns, "Premature end of JPEG file", and fills the rest);
// here libjpeg and libpng are called directly, and every warning of theirs refuses the image as an
// error does, with the library's own message: "damaged JPEG: Premature end of JPEG file".
//
// The result is what cv::imdecode(bytes, IMREAD_COLOR | IMREAD_IGNORE_ORIENTATION) gives for a whole
// image: 8-bit BGR, 3 channels; grey, palette and 16-bit PNGs and grey or CMYK JPEGs converted as
// OpenCV converts them; alpha dropped; EXIF orientation ignored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace naoloop::vision {

enum class ImageFormat { kUnknown, kPng, kJpeg };

// By the signature at the start of the bytes.
ImageFormat image_format(const std::uint8_t* data, std::size_t size);

// The width and height in a PNG or JPEG header; throws util::InputError (naming `source`) for another
// format or a header that does not say.
cv::Size image_header_size(const std::uint8_t* data, std::size_t size, const std::string& source);

// Decodes a whole PNG or JPEG as 8-bit BGR. Checks first that its header states 1..kMaxImageSidePx
// (common/calibration/camera) pixels a side, so no input makes the decoder allocate more, and afterwards that
// the decoded size is the header's. Throws util::InputError(source, "", problem) for another format, a size
// out of range, or damage ("damaged JPEG: <libjpeg's message>", "damaged PNG: <libpng's>").
cv::Mat decode_image_bytes(const std::uint8_t* data, std::size_t size, const std::string& source);

inline cv::Mat decode_image_bytes(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  return decode_image_bytes(bytes.data(), bytes.size(), source);
}

inline cv::Mat decode_image_bytes(const std::string& bytes, const std::string& source) {
  return decode_image_bytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), source);
}

}  // namespace naoloop::vision
