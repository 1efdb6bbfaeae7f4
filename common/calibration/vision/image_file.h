// Reading an image file (naoloop detect --image, the stored images of calibration samples): PNG or
// JPEG, bounded in size.
//
// The file's size is checked before it is read, the image's width and height (from its header)
// before it is decoded, so no file can make the decoder allocate more than kMaxImageSidePx^2 pixels;
// the decoding is image_decode.h's: a damaged file is refused, never returned as half an image.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>

namespace naoloop::vision {

constexpr std::size_t kMaxImageFileBytes = std::size_t{64} << 20;  // 64 MiB

// Decodes the file as 8-bit BGR (decode_image_bytes). Throws util::InputError naming the file (and
// the limit when one is exceeded, the damage when it is damaged) for a missing, empty, oversized,
// truncated, corrupt or undecodable file.
cv::Mat read_image_file(const std::string& path);

}  // namespace naoloop::vision
