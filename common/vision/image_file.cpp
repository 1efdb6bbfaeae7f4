#include "vision/image_file.h"

#include <cstdint>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "util/input_error.h"

namespace naoloop::vision {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::size_t kPngWidthOffset = 16;  // signature (8), IHDR length and type (8)

std::uint32_t big_endian(const std::string& bytes, std::size_t at, int count) {
  std::uint32_t v = 0;
  for (int i = 0; i < count; ++i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return v;
}

bool is_png(const std::string& bytes) {
  if (bytes.size() < sizeof(kPngSignature)) return false;
  for (std::size_t i = 0; i < sizeof(kPngSignature); ++i) {
    if (static_cast<unsigned char>(bytes[i]) != kPngSignature[i]) return false;
  }
  return true;
}

bool is_jpeg(const std::string& bytes) {
  return bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
         static_cast<unsigned char>(bytes[1]) == 0xD8 && static_cast<unsigned char>(bytes[2]) == 0xFF;
}

// A JPEG start-of-frame marker (SOF0..SOF15 without DHT, JPG and DAC).
bool is_start_of_frame(unsigned char marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

}  // namespace

cv::Size image_header_size(const std::string& bytes, const std::string& source) {
  if (is_png(bytes)) {
    if (bytes.size() < kPngWidthOffset + 8) throw util::InputError(source, "", "truncated PNG header");
    return {static_cast<int>(std::min<std::uint32_t>(big_endian(bytes, kPngWidthOffset, 4), INT32_MAX)),
            static_cast<int>(std::min<std::uint32_t>(big_endian(bytes, kPngWidthOffset + 4, 4), INT32_MAX))};
  }
  if (is_jpeg(bytes)) {
    std::size_t at = 2;
    while (at + 4 <= bytes.size()) {
      if (static_cast<unsigned char>(bytes[at]) != 0xFF) break;
      const unsigned char marker = static_cast<unsigned char>(bytes[at + 1]);
      if (marker == 0xFF) {  // fill byte
        ++at;
        continue;
      }
      const std::uint32_t length = big_endian(bytes, at + 2, 2);
      if (is_start_of_frame(marker)) {
        if (at + 9 > bytes.size()) break;
        return {static_cast<int>(big_endian(bytes, at + 7, 2)),
                static_cast<int>(big_endian(bytes, at + 5, 2))};
      }
      if (length < 2) break;
      at += 2 + length;
    }
    throw util::InputError(source, "", "JPEG without a readable frame header (truncated or corrupt)");
  }
  throw util::InputError(source, "", "cannot decode the image: not a PNG or JPEG");
}

cv::Mat read_image_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw util::InputError(path, "", "cannot read the image file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size <= 0) throw util::InputError(path, "", "the image file is empty");
  if (static_cast<std::uint64_t>(size) > kMaxImageFileBytes) {
    throw util::InputError(path, "",
                           "the image file has " + std::to_string(size) + " bytes, more than the " +
                               std::to_string(kMaxImageFileBytes) + " allowed (kMaxImageFileBytes)");
  }
  in.seekg(0);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), size)) throw util::InputError(path, "", "cannot read the image file");
  const cv::Size header = image_header_size(bytes, path);
  if (header.width < 1 || header.height < 1 || header.width > kMaxImageFileSidePx ||
      header.height > kMaxImageFileSidePx) {
    throw util::InputError(path, "",
                           "image of " + std::to_string(header.width) + " x " +
                               std::to_string(header.height) + " px: each side must be 1.." +
                               std::to_string(kMaxImageFileSidePx) + " px (kMaxImageFileSidePx)");
  }
  cv::Mat image;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1, bytes.data());
    image = cv::imdecode(buffer, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {
    throw util::InputError(path, "", "cannot decode the image: " + e.msg);
  }
  if (image.empty()) throw util::InputError(path, "", "cannot decode the image (corrupt PNG or JPEG?)");
  if (image.cols != header.width || image.rows != header.height) {
    throw util::InputError(path, "", "the decoded image does not have the size its header states");
  }
  return image;
}

}  // namespace naoloop::vision
