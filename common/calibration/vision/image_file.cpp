#include "calibration/vision/image_file.h"

#include "calibration/vision/image_decode.h"
#include "platform/util/bounded_file.h"
#include "platform/util/input_error.h"

namespace naoloop::vision {

cv::Mat read_image_file(const std::string& path) {
  const std::string bytes = util::read_bounded_file(path, kMaxImageFileBytes, "image", "kMaxImageFileBytes");
  if (bytes.empty()) throw util::InputError(path, "", "the image file is empty");
  return decode_image_bytes(bytes, path);
}

}  // namespace naoloop::vision
