// Reading an image file given by the user (naoloop detect --image): PNG or JPEG, bounded in size.
//
// The file's size and the image's width and height (read from the PNG or JPEG header) are checked
// before the image is decoded, so no file can make the decoder allocate more than
// kMaxImageSidePx^2 pixels; OpenCV's own errors become util::InputError naming the file.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>

namespace naoloop::vision {

constexpr std::size_t kMaxImageFileBytes = std::size_t{64} << 20;  // 64 MiB
constexpr int kMaxImageFileSidePx = 8192;                          // camera::kMaxImageSidePx

// The width and height in a PNG or JPEG header; throws util::InputError for another format or a
// header that does not say.
cv::Size image_header_size(const std::string& bytes, const std::string& source);

// Decodes the file as 8-bit BGR. Throws util::InputError (naming the file, and the limit when one is
// exceeded) for a missing, empty, oversized, truncated or undecodable file.
cv::Mat read_image_file(const std::string& path);

}  // namespace naoloop::vision
