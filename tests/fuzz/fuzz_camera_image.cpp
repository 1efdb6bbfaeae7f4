// The camera_image wire message as the marker detection service decodes it
// (common/calibration/wire decode_image: YUV422, BGR8, MONO8 and JPEG through common/calibration/vision).
// Input layout: u8 format, u16 width, u16 height (little endian), then the pixel data.
#include "calibration/wire/camera_codec.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 5) return 0;
  naoloop::msg::CameraImage image;
  image.format(static_cast<naoloop::msg::PixelFormat>(data[0] % 4));
  image.width_px(static_cast<std::uint32_t>(data[1] | data[2] << 8));
  image.height_px(static_cast<std::uint32_t>(data[3] | data[4] << 8));
  image.data().assign(data + 5, data + size);
  naoloop::fuzz::refuse_or_accept([&] { naoloop::wire::decode_image(image); });
  return 0;
}
