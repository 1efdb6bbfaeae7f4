#include "platform/foxglove/image_messages.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "platform/foxglove/base64.h"
#include "platform/foxglove/channel_names.h"
#include "platform/foxglove/json_text.h"
#include "platform/foxglove/json_time.h"

namespace naoloop::foxglove {
namespace {

using nlohmann::json;

struct RawLayout {
  const char* encoding;
  std::uint32_t bytes_per_pixel;
};

bool raw_layout(msg::PixelFormat format, RawLayout& layout) {
  switch (format) {
    case msg::PIXEL_YUV422:
      layout = {"yuyv", 2};
      return true;
    case msg::PIXEL_BGR8:
      layout = {"bgr8", 3};
      return true;
    case msg::PIXEL_MONO8:
      layout = {"mono8", 1};
      return true;
    case msg::PIXEL_JPEG:
      return false;
  }
  return false;
}

// The JSON text of `head` with a last member "data" holding the bytes in base64, written by hand:
// an image's base64 is hundreds of kilobytes that a JSON serialiser would scan for escapes.
std::string with_base64_data(const json& head, const std::vector<std::uint8_t>& data) {
  std::string out = json_text(head);
  out.pop_back();  // the closing brace
  out += ",\"data\":\"";
  out.reserve(out.size() + (data.size() + 2) / 3 * 4 + 2);
  append_base64(data.data(), data.size(), out);
  out += "\"}";
  return out;
}

json color(double r, double g, double b, double a = 1.0) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }

}  // namespace

const char* image_schema_name(const msg::CameraImage& image) {
  return image.format() == msg::PIXEL_JPEG ? "foxglove.CompressedImage" : "foxglove.RawImage";
}

std::string image_json(const msg::CameraImage& image) {
  const json timestamp = json_time(image.stamp_ns());
  const std::string frame_id = camera_frame_id(image.robot_id(), static_cast<int>(image.camera()));
  if (image.format() == msg::PIXEL_JPEG) {
    if (image.data().empty()) return {};
    return with_base64_data({{"timestamp", timestamp}, {"frame_id", frame_id}, {"format", "jpeg"}},
                            image.data());
  }
  RawLayout layout{};
  if (!raw_layout(image.format(), layout)) return {};
  const std::uint64_t step = std::uint64_t{image.width_px()} * layout.bytes_per_pixel;
  if (image.width_px() == 0 || image.height_px() == 0 || step * image.height_px() != image.data().size())
    return {};
  return with_base64_data({{"timestamp", timestamp},
                           {"frame_id", frame_id},
                           {"width", image.width_px()},
                           {"height", image.height_px()},
                           {"encoding", layout.encoding},
                           {"step", step}},
                          image.data());
}

std::string corners_json(const msg::MarkerDetection& detection) {
  const json timestamp = json_time(detection.image_stamp_ns());
  const json corner_color = detection.found() ? color(0.2, 0.9, 0.2) : color(1.0, 0.6, 0.1);
  json points = json::array();
  for (const auto& corner : detection.corners())
    points.push_back({{"x", corner.u_px()}, {"y", corner.v_px()}});
  json circles = json::array();
  if (!detection.corners().empty()) {
    const auto& first = detection.corners().front();
    circles.push_back({{"timestamp", timestamp},
                       {"position", {{"x", first.u_px()}, {"y", first.v_px()}}},
                       {"diameter", 14.0},
                       {"thickness", 2.0},
                       {"fill_color", color(0, 0, 0, 0)},
                       {"outline_color", color(1.0, 0.2, 0.2)}});
  }
  char label[96];
  std::snprintf(label, sizeof label, "%s: %zu corners, quality %.2f",
                detection.found() ? "found" : "not found", detection.corners().size(), detection.quality());
  const json annotations = {{"circles", circles},
                            {"points", json::array({{{"timestamp", timestamp},
                                                     {"type", 1},  // POINTS
                                                     {"points", points},
                                                     {"outline_color", corner_color},
                                                     {"outline_colors", json::array()},
                                                     {"fill_color", corner_color},
                                                     {"thickness", 6.0}}})},
                            {"texts", json::array({{{"timestamp", timestamp},
                                                    {"position", {{"x", 10.0}, {"y", 24.0}}},
                                                    {"text", label},
                                                    {"font_size", 18.0},
                                                    {"text_color", corner_color},
                                                    {"background_color", color(0, 0, 0, 0.6)}}})}};
  return json_text(annotations);
}

}  // namespace naoloop::foxglove
