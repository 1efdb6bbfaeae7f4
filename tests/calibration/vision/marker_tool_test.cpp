// `naoloop detect` / `naoloop render` behind the command line: outputs, exit codes, messages.
#include "calibration/vision/marker_tool.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "calibration/vision/camera_model.h"

namespace nv = naoloop::vision;

namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "vision_tool_" + name; }

// Renders a typical view to `png` (and its .json) through the render tool; returns its exit code.
int render(const std::string& png, int w = 640, int h = 480, const std::string& rvec = "",
           const std::string& tvec = "") {
  nv::RenderToolOptions o;
  // Camera 0.48 m up at the feet, looking at the board centre (feet frame -> camera optical frame).
  o.rvec = rvec.empty() ? "1.686444,-1.686444,0.810547" : rvec;
  o.tvec = tvec.empty() ? "0,0.374817,0.299854" : tvec;
  o.width = w;
  o.height = h;
  o.seed = 3;
  o.out_path = png;
  std::ostringstream out, err;
  const int code = nv::run_render_tool(o, out, err);
  if (code != 0) ADD_FAILURE() << err.str();
  return code;
}

}  // namespace

TEST(RenderTool, WritesThePngAndTheTrueCornersBesideIt) {
  const std::string png = temp_path("view.png");
  ASSERT_EQ(render(png), 0);
  const cv::Mat img = cv::imread(png, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(640, 480));
  std::ifstream f(temp_path("view.json"));
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  ASSERT_EQ(j["corners"].size(), 9u);
  for (const auto& c : j["corners"]) {
    EXPECT_GT(c[0].get<double>(), 0.0);
    EXPECT_LT(c[0].get<double>(), 640.0);
  }
  EXPECT_LT(j["corners"][0][1].get<double>(), j["corners"][8][1].get<double>());  // far row higher
}

TEST(RenderTool, BadInputsExitWithTwoAndSayWhy) {
  nv::RenderToolOptions o;
  o.rvec = "1,2";
  o.tvec = "0,0,0.5";
  o.out_path = temp_path("bad.png");
  std::ostringstream out, err;
  EXPECT_EQ(nv::run_render_tool(o, out, err), 2);
  EXPECT_NE(err.str().find("--rvec"), std::string::npos) << err.str();

  o.rvec = "0,0,0";
  o.camera = "left";
  err.str("");
  EXPECT_EQ(nv::run_render_tool(o, out, err), 2);
  EXPECT_NE(err.str().find("camera"), std::string::npos) << err.str();

  o.camera = "top";
  o.out_path = temp_path("bad.jpg");
  err.str("");
  EXPECT_EQ(nv::run_render_tool(o, out, err), 2);
  EXPECT_NE(err.str().find(".png"), std::string::npos) << err.str();

  o.out_path = temp_path("bad.png");
  o.tvec = "0,0,0.5";  // identity rotation: the camera looks along the marker's z, from below
  err.str("");
  EXPECT_EQ(nv::run_render_tool(o, out, err), 2);
  EXPECT_NE(err.str().find("ground"), std::string::npos) << err.str();

  EXPECT_THROW(nv::parse_vec3("1,2,x", "v"), std::invalid_argument);
  EXPECT_THROW(nv::parse_vec3("1,2,3,", "v"), std::invalid_argument);
  EXPECT_EQ(nv::parse_vec3("1, 2.5,-3e-1", "v"), cv::Vec3d(1, 2.5, -0.3));
}

TEST(DetectTool, FindsTheRenderedCornersAndPrintsJsonInIdOrder) {
  const std::string png = temp_path("detect.png");
  ASSERT_EQ(render(png), 0);
  std::ifstream f(temp_path("detect.json"));
  const nlohmann::json truth = nlohmann::json::parse(f);

  nv::DetectToolOptions o;
  o.image_path = png;
  o.json = true;
  o.overlay_path = temp_path("overlay.png");
  std::ostringstream out, err;
  ASSERT_EQ(nv::run_detect_tool(o, out, err), 0) << err.str() << out.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_TRUE(j["found"].get<bool>());
  ASSERT_EQ(j["corners"].size(), 9u);
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_NEAR(j["corners"][k][0].get<double>(), truth["corners"][k][0].get<double>(), 0.1) << k;
    EXPECT_NEAR(j["corners"][k][1].get<double>(), truth["corners"][k][1].get<double>(), 0.1) << k;
  }
  EXPECT_FALSE(cv::imread(*o.overlay_path).empty());

  // Plain text: one "id u v" line per corner after the summary.
  o.json = false;
  o.overlay_path.reset();
  std::ostringstream text;
  ASSERT_EQ(nv::run_detect_tool(o, text, err), 0);
  EXPECT_EQ(text.str().rfind("found 9 corners", 0), 0u) << text.str();
  EXPECT_NE(text.str().find("\n8 "), std::string::npos);
}

TEST(DetectTool, NotFoundExitsWithOne) {
  const std::string png = temp_path("empty.png");
  cv::imwrite(png, cv::Mat(240, 320, CV_8UC3, cv::Scalar(40, 140, 50)));
  nv::DetectToolOptions o;
  o.image_path = png;
  o.json = true;
  std::ostringstream out, err;
  EXPECT_EQ(nv::run_detect_tool(o, out, err), 1);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_FALSE(j["found"].get<bool>());
  EXPECT_TRUE(j["corners"].empty());
  EXPECT_FALSE(j["reason"].get<std::string>().empty());
}

TEST(DetectTool, BadInputsExitWithTwoAndNameTheProblem) {
  std::ostringstream out, err;
  nv::DetectToolOptions o;
  o.image_path = temp_path("does_not_exist.png");
  EXPECT_EQ(nv::run_detect_tool(o, out, err), 2);
  EXPECT_NE(err.str().find("does_not_exist.png"), std::string::npos) << err.str();

  const std::string junk = temp_path("junk.png");
  std::ofstream(junk) << "not an image";
  o.image_path = junk;
  err.str("");
  EXPECT_EQ(nv::run_detect_tool(o, out, err), 2);
  EXPECT_NE(err.str().find("cannot decode"), std::string::npos) << err.str();

  const std::string png = temp_path("pattern.png");
  cv::imwrite(png, cv::Mat(240, 320, CV_8UC3, cv::Scalar(0, 0, 0)));
  o.image_path = png;
  for (const char* bad : {"3", "0x3", "ax3", "3x3x3"}) {
    o.pattern = bad;
    err.str("");
    EXPECT_EQ(nv::run_detect_tool(o, out, err), 2) << bad;
    EXPECT_NE(err.str().find("bad pattern"), std::string::npos) << err.str();
  }
  o.pattern = "3x3";
  o.board_path = temp_path("no_board.yaml");
  err.str("");
  EXPECT_EQ(nv::run_detect_tool(o, out, err), 2);
  EXPECT_NE(err.str().find("no_board.yaml"), std::string::npos) << err.str();
}

// A PNG whose header states `width` x `height` pixels, with no image data after it.
std::string png_header(std::uint32_t width, std::uint32_t height) {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  bytes += std::string("\0\0\0\x0dIHDR", 8);
  for (std::uint32_t v : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8) bytes += static_cast<char>((v >> shift) & 0xFF);
  }
  bytes += std::string("\x08\x02\0\0\0", 5);
  return bytes;
}

TEST(DetectTool, OversizedImagesAreRefusedBeforeDecodingWithTheLimitNamed) {
  std::ostringstream out, err;
  nv::DetectToolOptions o;
  o.image_path = temp_path("huge.png");
  std::ofstream(o.image_path, std::ios::binary) << png_header(30000, 30000);
  EXPECT_EQ(nv::run_detect_tool(o, out, err), 2);
  EXPECT_NE(err.str().find("huge.png"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("8192"), std::string::npos) << err.str();
}

TEST(DetectTool, TruncatedImagesAreBadInputNamingTheFile) {
  const std::string whole = temp_path("whole.png");
  ASSERT_EQ(render(whole), 0);
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::size_t keep : {std::size_t{20}, std::size_t{40}, bytes.size() / 2}) {
    nv::DetectToolOptions o;
    o.image_path = temp_path("cut.png");
    std::ofstream(o.image_path, std::ios::binary) << bytes.substr(0, keep);
    std::ostringstream out, err;
    EXPECT_EQ(nv::run_detect_tool(o, out, err), 2) << keep;
    EXPECT_NE(err.str().find("cut.png"), std::string::npos) << err.str();
  }
}

TEST(BoardPose, FromTheOpticalFramesPlaceInTheFeetFrame) {
  // A camera 0.5 m above the feet origin looking straight down (optical z = -feet z, x = -feet y).
  Eigen::Matrix3d rotation;
  rotation << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  const nv::BoardPose pose = nv::BoardPose::from_optical_in_feet(rotation, Eigen::Vector3d(0.0, 0.0, 0.5));
  const cv::Point3d origin = pose.to_camera({0.0, 0.0, 0.0});
  EXPECT_NEAR(origin.z, 0.5, 1e-12);
  EXPECT_NEAR(origin.x, 0.0, 1e-12);
  const cv::Point3d ahead = pose.to_camera({0.1, 0.0, 0.0});
  EXPECT_NEAR(ahead.y, -0.1, 1e-12);
  EXPECT_NEAR(pose.camera_centre_feet().z, 0.5, 1e-12);
}
