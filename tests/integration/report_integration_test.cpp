// The session report through the main job with real processes: `naoloop demo --report DIR` keeps
// each sample's camera image on the station and writes the HTML page with one figure per sample.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kBin = NAOLOOP_BIN_DIR;

// PNG: the 8-byte signature, then the IHDR chunk with width and height (big endian).
bool png_size(const fs::path& path, std::uint32_t& width, std::uint32_t& height) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(kSignature, kSignature + 8, header)) return false;
  auto be32 = [&](int at) {
    return (std::uint32_t(header[at]) << 24) | (std::uint32_t(header[at + 1]) << 16) |
           (std::uint32_t(header[at + 2]) << 8) | std::uint32_t(header[at + 3]);
  };
  width = be32(16);
  height = be32(20);
  return true;
}

TEST(ReportIntegration, TheDemoWritesAReportWithEachSamplesImage) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-report-it-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path report = dir / "report";
  const std::string json_path = (dir / "demo.json").string();
  util::ChildProcess demo({kBin + "/naoloop", "demo", "--domain", "171", "--seed", "4", "--work-dir",
                           (dir / "work").string(), "--json", json_path, "--report", report.string()});
  std::string log;
  while (auto line = demo.read_line(300000ms)) log += *line + "\n";
  const auto status = demo.wait(10000ms);
  ASSERT_TRUE(status.has_value()) << log;
  ASSERT_EQ(*status, 0) << log;
  std::ifstream in(json_path);
  const auto doc = nlohmann::json::parse(in);
  const int samples = doc["samples"].get<int>();
  ASSERT_GT(samples, 0);

  ASSERT_TRUE(fs::exists(report / "index.html")) << log;
  std::stringstream html;
  html << std::ifstream(report / "index.html").rdbuf();
  const std::string page = html.str();

  // One figure per sample, referenced by the page, each a PNG of the 640x480 image above the legend.
  std::set<std::string> figures;
  for (const auto& entry : fs::directory_iterator(report)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("sample_", 0) == 0 && entry.path().extension() == ".png") figures.insert(name);
  }
  EXPECT_EQ(static_cast<int>(figures.size()), samples) << log;
  for (const auto& name : figures) {
    EXPECT_NE(page.find("src=\"" + name + "\""), std::string::npos) << name;
    std::uint32_t w = 0, h = 0;
    ASSERT_TRUE(png_size(report / name, w, h)) << name;
    EXPECT_EQ(w, 640u) << name;
    EXPECT_GT(h, 480u) << name;  // the legend strip below the image
  }
  for (const char* chart : {"rms_per_sample.png", "corner_residuals.png"}) {
    std::uint32_t w = 0, h = 0;
    EXPECT_TRUE(png_size(report / chart, w, h)) << chart;
  }
  // Every sample kept its camera image on the station, so none is drawn on a grey canvas.
  EXPECT_EQ(page.find("have no stored image"), std::string::npos) << log;
  int stored_images = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "work" / "station" / "sessions")) {
    if (entry.path().parent_path().filename() == "images" && entry.path().extension() == ".png")
      ++stored_images;
  }
  EXPECT_EQ(stored_images, samples);
  // The page names every estimated parameter and shows the truth and the ground projection.
  for (const auto& p : doc["params"]) {
    EXPECT_NE(page.find("<td>" + p["name"].get<std::string>() + "</td>"), std::string::npos) << p["name"];
  }
  EXPECT_NE(page.find("true deg"), std::string::npos);
  EXPECT_NE(page.find("error after mm"), std::string::npos);
  EXPECT_NE(page.find(doc["accepted"].get<bool>() ? "<b>accepted</b>" : "<b>rejected</b>"),
            std::string::npos);
  // The rms after calibration on the page is the solver's.
  const std::regex after_rms("reprojection rms, after</th><td class=\"num\">([0-9.]+) px");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(page, m, after_rms));
  EXPECT_NEAR(std::stod(m[1]), doc["rms_reprojection_px"].get<double>(), 2e-3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
