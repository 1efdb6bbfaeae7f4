// Camera images and marker detections as Foxglove messages:
// - a YUV422 (YUYV), BGR8 or MONO8 image becomes a foxglove.RawImage with encoding "yuyv", "bgr8"
//   or "mono8" (no pixel is converted: Foxglove decodes these itself), a JPEG image a
//   foxglove.CompressedImage with format "jpeg";
// - a detection becomes a foxglove.ImageAnnotations on the same timestamp as its image: the
//   corners as points (green when the board was found, orange otherwise), the first corner ringed
//   (the board's orientation), and a label with the count and the quality.
#pragma once

#include <string>

#include "camera.h"
#include "marker.h"

namespace naoloop::foxglove {

// "foxglove.RawImage" or "foxglove.CompressedImage".
const char* image_schema_name(const msg::CameraImage& image);

// The image's JSON text; empty if its data does not match its size and format (nothing is shown
// rather than a wrong picture).
std::string image_json(const msg::CameraImage& image);

// The detection's annotations as JSON text.
std::string corners_json(const msg::MarkerDetection& detection);

}  // namespace naoloop::foxglove
