// Wire <-> domain for the camera family (idl/camera.idl): a CameraImage as an OpenCV image.
#pragma once

#include <opencv2/core.hpp>

#include "camera.h"

namespace naoloop::wire {

// Decodes a CameraImage into BGR (or grey for MONO8); throws std::invalid_argument for a malformed
// one (sizes that do not match the bytes, an unknown pixel format) and for a JPEG that is not whole
// (vision::decode_image_bytes: util::InputError, "damaged JPEG: <libjpeg's message>"), is not a JPEG,
// or is not of the image's width and height.
cv::Mat decode_image(const msg::CameraImage& image);

}  // namespace naoloop::wire
