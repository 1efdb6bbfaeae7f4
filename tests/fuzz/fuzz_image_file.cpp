// An image file as `naoloop detect` reads it (common/vision/marker_tool.cpp: imread of a PNG or
// JPEG, then the marker detector), with the project's board and detector settings.
#include <sstream>

#include "fuzz/fuzz_support.h"
#include "vision/marker_tool.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("image");
  naoloop::vision::DetectToolOptions options;
  options.image_path = file.write(data, size);
  std::ostringstream out;
  std::ostringstream err;
  naoloop::fuzz::refuse_or_accept([&] { naoloop::vision::run_detect_tool(options, out, err); });
  return 0;
}
