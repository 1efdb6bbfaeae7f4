// `naoloop detect` as a user runs it: a damaged image is bad input (exit 2, the file and the damage
// named), not an image the detector searches in vain (exit 1).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/damaged_images.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

const std::string kBin = NAOLOOP_BIN_DIR;

std::string write_file(const std::filesystem::path& path, const test::ImageBytes& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

TEST(DetectCli, ATruncatedJpegExitsWithTwoNamingTheFileAndTheDamage) {
  const std::filesystem::path dir = test::fresh_dir("detect-cli");
  const std::string image = write_file(dir / "cut.jpg", test::truncated_jpeg());
  std::string output;
  EXPECT_EQ(test::run({kBin + "/naoloop", "detect", "--image", image}, &output), 2) << output;
  EXPECT_NE(output.find(image), std::string::npos) << output;
  EXPECT_NE(output.find("damaged JPEG: Premature end of JPEG file"), std::string::npos) << output;
  // libjpeg's own warning is the refusal, not a line of its own on stderr.
  EXPECT_EQ(output.find("Corrupt JPEG data"), std::string::npos) << output;
}

TEST(DetectCli, ATruncatedPngExitsWithTwoNamingTheFile) {
  const std::filesystem::path dir = test::fresh_dir("detect-cli-png");
  const std::string image = write_file(dir / "cut.png", test::truncated_png());
  std::string output;
  EXPECT_EQ(test::run({kBin + "/naoloop", "detect", "--image", image}, &output), 2) << output;
  EXPECT_NE(output.find(image), std::string::npos) << output;
  EXPECT_NE(output.find("damaged PNG"), std::string::npos) << output;
}

}  // namespace
}  // namespace naoloop
