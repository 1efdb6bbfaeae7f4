#include "robot/sensing/sim_camera.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/yuv422.h"

namespace naoloop::sensing {

ImageEncoding image_encoding_from_name(const std::string& name) {
  if (name == "yuv422") return ImageEncoding::kYuv422;
  if (name == "bgr8") return ImageEncoding::kBgr8;
  if (name == "jpeg") return ImageEncoding::kJpeg;
  throw std::invalid_argument("unknown image encoding '" + name + "' (yuv422, bgr8 or jpeg)");
}

SimCamera::SimCamera(const std::string& camera, int width_px, int height_px, ImageEncoding encoding,
                     int jpeg_quality)
    : encoding_(encoding), jpeg_quality_(jpeg_quality) {
  const auto intrinsics =
      camera::load_camera(camera::default_camera_path(), camera).scaled_to(width_px, height_px);
  renderer_ = std::make_unique<vision::BoardRenderer>(camera::load_checkerboard(camera::default_board_path()),
                                                      intrinsics);
  // The project's render settings when present; the renderer's defaults otherwise.
  const std::string settings_path = vision::default_render_settings_path();
  if (std::filesystem::exists(settings_path)) settings_ = vision::load_render_settings(settings_path);
  // Chroma is shared by pixel pairs once: by the YUYV encoding below, or by the renderer otherwise.
  if (encoding_ == ImageEncoding::kYuv422) settings_.yuv422 = false;
}

EncodedImage SimCamera::render(const kinematics::Transformd& optical_in_feet, std::uint64_t seed) const {
  const auto pose =
      vision::BoardPose::from_optical_in_feet(optical_in_feet.rotation, optical_in_feet.translation);
  return encode_image(renderer_->render(pose, settings_, seed).bgr, encoding_, jpeg_quality_);
}

EncodedImage encode_image(const cv::Mat& bgr, ImageEncoding encoding, int jpeg_quality) {
  EncodedImage out;
  out.width_px = bgr.cols;
  out.height_px = bgr.rows;
  out.encoding = encoding;
  cv::Mat pixels;
  switch (encoding) {
    case ImageEncoding::kYuv422:
      pixels = vision::bgr_to_yuyv(bgr);
      break;
    case ImageEncoding::kBgr8:
      pixels = bgr;
      break;
    case ImageEncoding::kJpeg: {
      cv::imencode(".jpg", bgr, out.bytes, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality});
      return out;
    }
  }
  const cv::Mat continuous = pixels.isContinuous() ? pixels : pixels.clone();
  out.bytes.assign(continuous.data, continuous.data + continuous.total() * continuous.elemSize());
  return out;
}

}  // namespace naoloop::sensing
