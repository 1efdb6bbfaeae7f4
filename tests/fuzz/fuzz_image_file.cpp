// An image file as `naoloop detect` reads it (common/calibration/vision/marker_tool.cpp: read_image_file, the
// strict PNG / JPEG decoder of image_decode.h, then the marker detector), with the project's board
// and detector settings. A damaged image is refused (util::InputError), never searched as half an image.
#include <sstream>

#include "calibration/vision/marker_tool.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static naoloop::fuzz::InputFile file("image");
  naoloop::vision::DetectToolOptions options;
  options.image_path = file.write(data, size);
  std::ostringstream out;
  std::ostringstream err;
  naoloop::fuzz::refuse_or_accept([&] { naoloop::vision::run_detect_tool(options, out, err); });
  return 0;
}
