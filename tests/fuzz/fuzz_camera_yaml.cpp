// Camera YAML through the calibration's loader (common/calibration/camera): one call to the path-based
// loader.
#include "calibration/camera/pinhole_camera.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("camera.yaml");
  const std::string& path = file.write(data, size);
  naoloop::fuzz::refuse_or_accept([&] { naoloop::camera::load_camera_config(path); });
  return 0;
}
