// Reading an image file (naoloop detect --image): a damaged PNG or JPEG is bad input naming the
// file and the damage, never half an image handed on to the detector.
#include "calibration/vision/image_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "platform/util/input_error.h"
#include "support/damaged_images.h"

namespace naoloop::vision {
namespace {

std::string write_file(const std::string& name, const test::ImageBytes& bytes) {
  const std::string path = ::testing::TempDir() + "image_file_" + name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// The message read_image_file refuses the file with; "" if it reads the file.
std::string refusal(const std::string& path) {
  try {
    read_image_file(path);
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), path);
    return e.what();
  }
  return "";
}

TEST(ImageFile, WholeFilesAreRead) {
  EXPECT_EQ(read_image_file(write_file("whole.jpg", test::whole_jpeg())).size(), cv::Size(160, 120));
  EXPECT_EQ(read_image_file(write_file("whole.png", test::whole_png())).size(), cv::Size(160, 120));
}

TEST(ImageFile, ATruncatedJpegIsRefusedNamingTheFileAndTheDamage) {
  const std::string path = write_file("cut.jpg", test::truncated_jpeg());
  const std::string message = refusal(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("damaged JPEG: Premature end of JPEG file"), std::string::npos) << message;
}

TEST(ImageFile, AJpegWithoutItsEndMarkerIsRefused) {
  const std::string message = refusal(write_file("no_eoi.jpg", test::jpeg_without_end_marker()));
  EXPECT_NE(message.find("damaged JPEG: Premature end of JPEG file"), std::string::npos) << message;
}

TEST(ImageFile, AJpegWithCorruptScanDataIsRefused) {
  const std::string message = refusal(write_file("corrupt.jpg", test::jpeg_with_corrupt_scan()));
  EXPECT_NE(message.find("damaged JPEG: Corrupt JPEG data"), std::string::npos) << message;
}

TEST(ImageFile, ATruncatedPngIsRefusedNamingTheDamage) {
  const std::string path = write_file("cut.png", test::truncated_png());
  const std::string message = refusal(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("damaged PNG: "), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(ImageFile, APngWithABadCrcIsRefusedNamingTheChunk) {
  std::string message = refusal(write_file("bad_idat_crc.png", test::png_with_bad_image_data_crc()));
  EXPECT_NE(message.find("damaged PNG: IDAT: CRC error"), std::string::npos) << message;
  // Even where only an ancillary chunk is hit and the pixels would come out whole.
  message = refusal(write_file("bad_text_crc.png", test::png_with_bad_text_chunk_crc()));
  EXPECT_NE(message.find("damaged PNG: tEXt: CRC error"), std::string::npos) << message;
}

TEST(ImageFile, EveryTruncationOfAJpegOrPngIsRefused) {
  for (const test::ImageBytes& whole : {test::whole_jpeg(), test::whole_png()}) {
    for (std::size_t keep = 1; keep < whole.size(); keep += 97) {
      const std::string path = write_file("cut_at", test::first_bytes(whole, keep));
      EXPECT_FALSE(refusal(path).empty()) << "kept " << keep << " of " << whole.size() << " bytes";
    }
  }
}

}  // namespace
}  // namespace naoloop::vision
