#include "vision/image_file.h"

#include <cstdint>
#include <fstream>

#include "util/input_error.h"
#include "vision/image_decode.h"

namespace naoloop::vision {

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
  return decode_image_bytes(bytes, path);
}

}  // namespace naoloop::vision
