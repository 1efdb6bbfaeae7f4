#include "calibration/wire/camera_codec.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "calibration/vision/image_decode.h"
#include "calibration/vision/yuv422.h"

namespace naoloop::wire {

cv::Mat decode_image(const msg::CameraImage& image) {
  const int w = static_cast<int>(image.width_px());
  const int h = static_cast<int>(image.height_px());
  const auto& data = image.data();
  auto expect_bytes = [&](std::size_t bytes_per_pixel) {
    if (w <= 0 || h <= 0 || data.size() != static_cast<std::size_t>(w) * h * bytes_per_pixel) {
      throw std::invalid_argument(
          "image of " + std::to_string(w) + "x" + std::to_string(h) + " has " + std::to_string(data.size()) +
          " bytes, expected " +
          std::to_string(static_cast<std::size_t>(std::max(w, 0)) * std::max(h, 0) * bytes_per_pixel));
    }
  };
  switch (image.format()) {
    case msg::PIXEL_YUV422: {
      expect_bytes(2);
      const cv::Mat yuyv(h, w, CV_8UC2, const_cast<std::uint8_t*>(data.data()));
      return vision::yuyv_to_bgr(yuyv);
    }
    case msg::PIXEL_BGR8:
      expect_bytes(3);
      return cv::Mat(h, w, CV_8UC3, const_cast<std::uint8_t*>(data.data())).clone();
    case msg::PIXEL_MONO8:
      expect_bytes(1);
      return cv::Mat(h, w, CV_8UC1, const_cast<std::uint8_t*>(data.data())).clone();
    case msg::PIXEL_JPEG: {
      // The strict decoder: a damaged frame (cut short on the link, corrupt scan data) is refused
      // with libjpeg's message, never decoded with its missing part filled in.
      if (vision::image_format(data.data(), data.size()) != vision::ImageFormat::kJpeg) {
        throw std::invalid_argument("PIXEL_JPEG image data is not a JPEG");
      }
      cv::Mat decoded = vision::decode_image_bytes(data, "JPEG image");
      if (decoded.cols != w || decoded.rows != h) {
        throw std::invalid_argument("JPEG of " + std::to_string(decoded.cols) + " x " +
                                    std::to_string(decoded.rows) + " px in an image of " + std::to_string(w) +
                                    " x " + std::to_string(h) + " px");
      }
      return decoded;
    }
  }
  throw std::invalid_argument("unknown pixel format");
}

}  // namespace naoloop::wire
