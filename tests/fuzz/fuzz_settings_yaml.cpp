// Calibration settings (common/calibration/core/settings.cpp): load_settings on a file.
#include "calibration/core/settings.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("settings.yaml");
  const std::string& path = file.write(data, size);
  naoloop::fuzz::refuse_or_accept([&] { naoloop::calibration::load_settings(path); });
  return 0;
}
