// Detector settings YAML (common/calibration/vision/detector.cpp): load_detector_settings on a file.
#include "calibration/vision/detector.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("detector.yaml");
  const std::string& path = file.write(data, size);
  naoloop::fuzz::refuse_or_accept([&] { naoloop::vision::load_detector_settings(path); });
  return 0;
}
