#include "platform/foxglove/channel_names.h"

namespace naoloop::foxglove {

std::string topic_segment(std::string_view robot_id) {
  constexpr std::size_t kMaxLength = 64;
  std::string out;
  for (const char c : robot_id.substr(0, kMaxLength)) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    out += safe ? c : '_';
  }
  return out.empty() ? "_" : out;
}

std::string camera_name(int camera) {
  if (camera == 0) return "top";
  if (camera == 1) return "bottom";
  return "camera" + std::to_string(camera);
}

std::string camera_image_topic(std::string_view robot_id, int camera) {
  return "foxglove/camera/" + topic_segment(robot_id) + "/" + camera_name(camera) + "/image";
}

std::string camera_corners_topic(std::string_view robot_id, int camera) {
  return "foxglove/camera/" + topic_segment(robot_id) + "/" + camera_name(camera) + "/corners";
}

std::string camera_frame_id(std::string_view robot_id, int camera) {
  return topic_segment(robot_id) + "/" + camera_name(camera) + "_camera";
}

}  // namespace naoloop::foxglove
