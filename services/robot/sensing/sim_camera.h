// The simulated robot's cameras: renders what a camera at its true pose sees of the marker board,
// as the NAO delivers it (YUV422), or BGR, or JPEG for network links.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibration/vision/renderer.h"
#include "platform/kinematics/rigid_transform.h"

namespace naoloop::sensing {

enum class ImageEncoding { kYuv422, kBgr8, kJpeg };
ImageEncoding image_encoding_from_name(const std::string& name);  // "yuv422" | "bgr8" | "jpeg"

struct EncodedImage {
  int width_px = 0;
  int height_px = 0;
  ImageEncoding encoding = ImageEncoding::kYuv422;
  std::vector<std::uint8_t> bytes;
};

// An 8-bit BGR image as the encoding asks (JPEG at jpeg_quality).
EncodedImage encode_image(const cv::Mat& bgr, ImageEncoding encoding, int jpeg_quality);

// A simulated camera: the image it sees from a pose of its optical frame (in the renderer's world).
class CameraRenderer {
 public:
  virtual ~CameraRenderer() = default;
  virtual EncodedImage render(const kinematics::Transformd& optical_pose, std::uint64_t seed) const = 0;
};

class SimCamera final : public CameraRenderer {
 public:
  // `camera` is "top" or "bottom" of config/cameras; images at width x height.
  SimCamera(const std::string& camera, int width_px, int height_px, ImageEncoding encoding,
            int jpeg_quality = 90);

  // The image seen from `optical_in_feet` (the camera's true optical frame in the feet frame).
  EncodedImage render(const kinematics::Transformd& optical_in_feet, std::uint64_t seed) const override;

 private:
  std::unique_ptr<vision::BoardRenderer> renderer_;
  vision::RenderSettings settings_;
  ImageEncoding encoding_;
  int jpeg_quality_;
};

}  // namespace naoloop::sensing
