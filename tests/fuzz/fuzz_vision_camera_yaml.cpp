// Camera YAML through the vision loader (common/vision): one call to the path-based loader.
#include "fuzz/fuzz_support.h"
#include "vision/camera_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("camera.yaml");
  const std::string& path = file.write(data, size);
  naoloop::fuzz::refuse_or_accept([&] { naoloop::vision::load_camera_yaml(path, "top"); });
  return 0;
}
