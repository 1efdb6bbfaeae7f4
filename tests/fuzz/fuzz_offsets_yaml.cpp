// Offsets files (common/calibration/offsets/robot_offsets.cpp): load_offsets on a file, as the archive and
// the robots read them.
#include "calibration/offsets/robot_offsets.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("offsets.yaml");
  const std::string& path = file.write(data, size);
  naoloop::fuzz::refuse_or_accept([&] { naoloop::offsets::load_offsets(path); });
  return 0;
}
