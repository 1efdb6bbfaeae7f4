#include "robot_io/v4l2/camera_settings.h"

#include "platform/config/yaml_fields.h"
#include "platform/util/config_dir.h"

namespace naoloop::v4l2 {
namespace {

void read_controls(const config::Fields& fields, CameraSettings& camera) {
  std::vector<std::string> allowed;
  for (const auto& control : known_controls()) allowed.emplace_back(control.key);
  fields.allow_only(allowed);
  for (const auto& control : known_controls()) {
    if (!fields.has(control.key)) continue;
    const int value = control.is_flag ? (fields.flag(control.key) ? 1 : 0)
                                      : fields.integer(control.key, control.min, control.max);
    const std::string automatic = control.automatic_key;
    if (!automatic.empty() && fields.flag_or(automatic, true)) {
      throw fields.error(control.key, std::string("a manual value needs ") + automatic +
                                          ": false in the same map (the automatic mode would override it)");
    }
    camera.controls.push_back({control.key, control.id, device_value(control, value)});
  }
}

CameraSettings read_camera(const config::Fields& fields, const std::string& name, const std::string& source) {
  CameraSettings camera = default_camera_settings(name);
  camera.source = source;
  fields.allow_only({"device", "width_px", "height_px", "rate_hz", "buffers", "timeout_ms", "controls"});
  camera.device = fields.text_or("device", camera.device);
  if (camera.device.empty()) throw fields.error("device", "must name a device file");
  camera.width_px = fields.integer_or("width_px", camera.width_px, 1, 8192);
  camera.height_px = fields.integer_or("height_px", camera.height_px, 1, 8192);
  const bool vga = camera.width_px == 640 && camera.height_px == 480;
  const bool quad_vga = camera.width_px == 1280 && camera.height_px == 960;
  if (!vga && !quad_vga) {
    throw fields.error("width_px", "the resolution must be 640 x 480 or 1280 x 960, got " +
                                       std::to_string(camera.width_px) + " x " +
                                       std::to_string(camera.height_px));
  }
  camera.rate_hz = fields.number_or("rate_hz", camera.rate_hz, config::Range::closed(1.0, 60.0));
  camera.buffer_count = fields.integer_or("buffers", camera.buffer_count, 2, 32);
  camera.timeout_ms = fields.integer_or("timeout_ms", camera.timeout_ms, 50, 10000);
  if (auto controls = fields.optional_map("controls")) read_controls(*controls, camera);
  return camera;
}

}  // namespace

CameraSettings default_camera_settings(const std::string& name) {
  CameraSettings camera;
  camera.name = name;
  camera.device = "/dev/video-" + name;
  return camera;
}

CamerasSettings load_cameras_settings(const std::string& path) {
  const auto file = config::YamlFile::load(path);
  CamerasSettings settings{default_camera_settings("top"), default_camera_settings("bottom")};
  if (file.empty()) return settings;
  const auto root = file.root();
  root.allow_only({"top", "bottom"});
  if (auto top = root.optional_map("top")) settings.top = read_camera(*top, "top", path);
  if (auto bottom = root.optional_map("bottom")) settings.bottom = read_camera(*bottom, "bottom", path);
  settings.top.source = settings.bottom.source = path;
  if (settings.top.device == settings.bottom.device) {
    throw util::InputError(path, "bottom.device", "both cameras name " + settings.top.device);
  }
  return settings;
}

std::string default_cameras_settings_path() { return util::config_path("robots/cameras.yaml"); }

}  // namespace naoloop::v4l2
