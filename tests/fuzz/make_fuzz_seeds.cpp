// Writes the seed inputs of the fuzz targets that are not copies of config/ files (MCAP files,
// images, offsets and samples): `make_fuzz_seeds tests/fuzz/corpus`. Its output is committed;
// run it again only when a format changes.
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "calibration/offsets/robot_offsets.h"
#include "calibration/vision/yuv422.h"
#include "platform/recording/mcap_writer.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Two channels, three chunks of three messages; `zstd_level` 0 stores them uncompressed.
void write_mcap(const std::string& path, int zstd_level) {
  naoloop::recording::McapWriterOptions options;
  options.zstd_level = zstd_level;
  naoloop::recording::McapWriter w(path, options);
  const auto schema =
      w.add_schema("test::Blob", "omgidl", "module test { struct Blob { sequence<octet> d; }; };");
  const auto a = w.add_channel(schema, "a", "cdr", {{"k", "a"}});
  const auto b = w.add_channel(0, "b", "", {});
  for (std::uint32_t i = 0; i < 9; ++i) {
    const Bytes data(4 + i, static_cast<std::uint8_t>(i));
    w.write(i % 2 == 0 ? a : b, i, 1000 + i, 999 + i, data.data(), data.size());
    if (i % 3 == 2) w.flush();
  }
  w.close();
}

// A small black and white checkerboard, 48 x 32 px.
cv::Mat checkerboard() {
  cv::Mat image(32, 48, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 6; ++c) {
      if ((r + c) % 2 == 0)
        cv::rectangle(image, cv::Rect(c * 8, r * 8, 8, 8), cv::Scalar(0, 0, 0), cv::FILLED);
    }
  }
  return image;
}

// camera_image target layout: u8 format, u16 width, u16 height, the data.
Bytes camera_image(std::uint8_t format, int width, int height, const Bytes& data) {
  Bytes out = {format, static_cast<std::uint8_t>(width), static_cast<std::uint8_t>(width >> 8),
               static_cast<std::uint8_t>(height), static_cast<std::uint8_t>(height >> 8)};
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];

  for (const auto& [name, level] : {std::pair{"zstd", 1}, std::pair{"plain", 0}}) {
    const std::string path = dir + "/fuzz_mcap_reader/" + name + ".mcap";
    write_mcap(path, level);
    const Bytes whole = read_bytes(path);
    write_bytes(dir + "/fuzz_mcap_recover/" + name + ".mcap", whole);
    // Cut inside the last chunk, as a killed recorder leaves it.
    write_bytes(dir + "/fuzz_mcap_recover/" + name + "_cut.mcap.part",
                Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(whole.size() * 2 / 3)));
  }

  const cv::Mat board = checkerboard();
  std::vector<std::uint8_t> png;
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".png", board, png);
  cv::imencode(".jpg", board, jpeg);
  write_bytes(dir + "/fuzz_image_file/board.png", png);
  write_bytes(dir + "/fuzz_image_file/board.jpg", jpeg);
  // The end of the scan and the end marker cut off: libjpeg decodes it with the rest filled in and
  // only warns (OpenCV returns it as whole); the strict decoder refuses it.
  write_bytes(dir + "/fuzz_image_file/board_truncated.jpg", Bytes(jpeg.begin(), jpeg.end() - 24));
  const cv::Mat yuyv = naoloop::vision::bgr_to_yuyv(board);
  write_bytes(dir + "/fuzz_camera_image/yuv422",
              camera_image(0, board.cols, board.rows, Bytes(yuyv.datastart, yuyv.dataend)));
  write_bytes(dir + "/fuzz_camera_image/bgr8",
              camera_image(1, board.cols, board.rows, Bytes(board.datastart, board.dataend)));
  cv::Mat gray;
  cv::cvtColor(board, gray, cv::COLOR_BGR2GRAY);
  write_bytes(dir + "/fuzz_camera_image/mono8",
              camera_image(2, board.cols, board.rows, Bytes(gray.datastart, gray.dataend)));
  write_bytes(dir + "/fuzz_camera_image/jpeg", camera_image(3, board.cols, board.rows, jpeg));
  write_bytes(dir + "/fuzz_camera_image/jpeg_truncated",
              camera_image(3, board.cols, board.rows, Bytes(jpeg.begin(), jpeg.end() - 24)));

  naoloop::offsets::RobotOffsets offsets;
  offsets.robot_id = "nao-1";
  offsets.version = 3;
  offsets.session_id = "s-1";
  offsets.station_id = "station";
  offsets.joint_offset_rad[0] = 0.01;
  offsets.joint_stddev_rad[0] = 0.001;
  offsets.camera_top_rpy_rad = {0.001, -0.002, 0.003};
  offsets.parameters.push_back({"LHipRoll", 0.01, 0.001});
  offsets.samples = 12;
  offsets.accepted = true;
  offsets.verdict = "accepted";
  const std::string yaml = naoloop::offsets::to_yaml(offsets);
  write_bytes(dir + "/fuzz_offsets_yaml/offsets.yaml", Bytes(yaml.begin(), yaml.end()));
  return 0;
}
