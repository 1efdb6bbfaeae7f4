// A CameraImage as the marker detection service and the station decode it (common/calibration/wire): a
// damaged JPEG frame is refused (std::invalid_argument, the damage named), never handed on as half an image.
#include "calibration/wire/camera_codec.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "support/damaged_images.h"

namespace naoloop::wire {
namespace {

msg::CameraImage jpeg_image(const test::ImageBytes& bytes, std::uint32_t width = 160,
                            std::uint32_t height = 120) {
  msg::CameraImage image;
  image.format(msg::PIXEL_JPEG);
  image.width_px(width);
  image.height_px(height);
  image.data(bytes);
  return image;
}

// decode_image's refusal; "" if it decodes the image.
std::string refusal(const msg::CameraImage& image) {
  try {
    decode_image(image);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CameraImage, AWholeJpegFrameDecodesAsOpenCvDecodesIt) {
  const test::ImageBytes jpeg = test::whole_jpeg();
  const cv::Mat decoded = decode_image(jpeg_image(jpeg));
  const cv::Mat expected = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  ASSERT_EQ(decoded.size(), expected.size());
  ASSERT_EQ(decoded.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(decoded, expected, cv::NORM_INF), 0.0);
}

TEST(CameraImage, ATruncatedJpegFrameIsRefusedNamingTheDamage) {
  const std::string message = refusal(jpeg_image(test::truncated_jpeg()));
  EXPECT_NE(message.find("damaged JPEG: Premature end of JPEG file"), std::string::npos) << message;
}

TEST(CameraImage, AJpegFrameWithoutItsEndMarkerIsRefused) {
  const std::string message = refusal(jpeg_image(test::jpeg_without_end_marker()));
  EXPECT_NE(message.find("damaged JPEG: Premature end of JPEG file"), std::string::npos) << message;
}

TEST(CameraImage, AJpegFrameWithCorruptScanDataIsRefused) {
  const std::string message = refusal(jpeg_image(test::jpeg_with_corrupt_scan()));
  EXPECT_NE(message.find("damaged JPEG: Corrupt JPEG data"), std::string::npos) << message;
}

// PIXEL_JPEG carries JPEG only: PNG bytes, whole or damaged, are refused as not a JPEG.
TEST(CameraImage, PngBytesInAJpegFrameAreRefused) {
  for (const test::ImageBytes& png :
       {test::whole_png(), test::truncated_png(), test::png_with_bad_image_data_crc()}) {
    const std::string message = refusal(jpeg_image(png));
    EXPECT_NE(message.find("not a JPEG"), std::string::npos) << message;
  }
}

TEST(CameraImage, AJpegFrameOfAnotherSizeThanTheMessageStatesIsRefused) {
  const std::string message = refusal(jpeg_image(test::whole_jpeg(), 320, 240));
  EXPECT_NE(message.find("160 x 120"), std::string::npos) << message;
  EXPECT_NE(message.find("320 x 240"), std::string::npos) << message;
}

TEST(CameraImage, AJpegFrameStatingAHugeSizeIsRefusedBeforeDecoding) {
  test::ImageBytes jpeg = test::whole_jpeg();
  // The frame header's height and width (SOF0: FF C0, length, precision, height, width).
  for (std::size_t at = 2; at + 9 < jpeg.size(); ++at) {
    if (jpeg[at] == 0xFF && jpeg[at + 1] == 0xC0) {
      jpeg[at + 5] = jpeg[at + 7] = 0xFF;
      jpeg[at + 6] = jpeg[at + 8] = 0xF0;
      break;
    }
  }
  const std::string message = refusal(jpeg_image(jpeg, 65520, 65520));
  EXPECT_NE(message.find("8192"), std::string::npos) << message;
}

}  // namespace
}  // namespace naoloop::wire
