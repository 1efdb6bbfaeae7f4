#include "calibration/vision/marker_tool.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/image_file.h"
#include "calibration/vision/renderer.h"
#include "platform/plot/plot.h"

namespace naoloop::vision {

namespace {

// Bad input, reported with exit code 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool has_png_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

nlohmann::ordered_json corners_json(const std::vector<cv::Point2d>& corners) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& p : corners) {
    if (std::isfinite(p.x) && std::isfinite(p.y)) {
      a.push_back({p.x, p.y});
    } else {
      a.push_back(nullptr);
    }
  }
  return a;
}

}  // namespace

cv::Vec3d parse_vec3(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < part.size() && std::isspace(static_cast<unsigned char>(part[used]))) ++used;
    if (part.empty() || used != part.size() || !std::isfinite(x)) {
      throw std::invalid_argument("bad " + what + " '" + text + "': expected three numbers a,b,c");
    }
    v.push_back(x);
  }
  if (v.size() != 3 || (!text.empty() && text.back() == ',')) {
    throw std::invalid_argument("bad " + what + " '" + text + "': expected three numbers a,b,c");
  }
  return {v[0], v[1], v[2]};
}

cv::Mat draw_detection(const cv::Mat& image, const Detection& det, const PatternSize& pattern) {
  cv::Mat canvas;
  if (image.channels() == 1) {
    cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
  } else {
    canvas = image.clone();
  }
  const double scale = std::max(1.0, canvas.cols / 640.0);
  const int thick = std::max(1, static_cast<int>(std::lround(scale)));
  constexpr int kShift = 4;  // sub-pixel drawing
  const auto fix = [](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16)));
  };
  if (det.found) {
    for (int r = 0; r < pattern.rows; ++r) {
      for (int c = 0; c < pattern.cols; ++c) {
        const cv::Point2d p = det.corners[static_cast<std::size_t>(r * pattern.cols + c)];
        if (c + 1 < pattern.cols) {
          cv::line(canvas, fix(p), fix(det.corners[static_cast<std::size_t>(r * pattern.cols + c + 1)]),
                   {255, 255, 0}, thick, cv::LINE_AA, kShift);
        }
        if (r + 1 < pattern.rows) {
          cv::line(canvas, fix(p), fix(det.corners[static_cast<std::size_t>((r + 1) * pattern.cols + c)]),
                   {255, 0, 255}, thick, cv::LINE_AA, kShift);
        }
      }
    }
    for (std::size_t k = 0; k < det.corners.size(); ++k) {
      const cv::Point2d p = det.corners[k];
      cv::circle(canvas, fix(p), static_cast<int>(4 * scale * 16), {0, 0, 255}, thick, cv::LINE_AA, kShift);
      cv::putText(canvas, std::to_string(k),
                  cv::Point(static_cast<int>(p.x + 5 * scale), static_cast<int>(p.y - 5 * scale)),
                  cv::FONT_HERSHEY_SIMPLEX, 0.4 * scale, {0, 0, 0}, thick + 2, cv::LINE_AA);
      cv::putText(canvas, std::to_string(k),
                  cv::Point(static_cast<int>(p.x + 5 * scale), static_cast<int>(p.y - 5 * scale)),
                  cv::FONT_HERSHEY_SIMPLEX, 0.4 * scale, {255, 255, 255}, thick, cv::LINE_AA);
    }
  } else {
    cv::putText(canvas, "not found: " + det.reason,
                cv::Point(static_cast<int>(6 * scale), static_cast<int>(18 * scale)),
                cv::FONT_HERSHEY_SIMPLEX, 0.45 * scale, {0, 0, 255}, thick, cv::LINE_AA);
  }
  return canvas;
}

int run_detect_tool(const DetectToolOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const PatternSize pattern = [&] {
      try {
        return parse_pattern_size(o.pattern);
      } catch (const std::invalid_argument& e) {
        throw BadInput(e.what());
      }
    }();
    Checkerboard board;
    try {
      board = camera::load_checkerboard(o.board_path.value_or(camera::default_board_path()));
    } catch (const std::exception& e) {
      throw BadInput(e.what());
    }
    DetectorSettings settings;
    // The board's colours fix the corner order; they belong to the board's own pattern (or to the
    // pattern of a board file given on purpose).
    if (o.board_path || pattern == board.pattern()) settings = detector_settings_for(board);
    const std::string settings_path = o.settings_path.value_or(default_detector_settings_path());
    if (o.settings_path || std::filesystem::exists(settings_path)) {
      try {
        settings = load_detector_settings(settings_path, settings);
      } catch (const std::exception& e) {
        throw BadInput(e.what());
      }
    }
    if (o.image_path.empty()) throw BadInput("no image given (--image FILE)");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.image_path, ec))
      throw BadInput("no such image file '" + o.image_path + "'");
    const cv::Mat image = read_image_file(o.image_path);
    if (image.cols < 16 || image.rows < 16) throw BadInput("image '" + o.image_path + "' is too small");
    if (o.overlay_path && !has_png_extension(*o.overlay_path)) {
      throw BadInput("overlay file '" + *o.overlay_path + "' must end in .png");
    }

    const MarkerDetector detector(pattern, settings);
    const Detection det = detector.detect(image);

    if (o.overlay_path) {
      const cv::Mat overlay = draw_detection(image, det, pattern);
      try {
        plot::write_png(*o.overlay_path, overlay);
      } catch (const std::runtime_error&) {
        throw BadInput("cannot write overlay '" + *o.overlay_path + "'");
      }
    }
    if (o.json) {
      nlohmann::ordered_json j;
      j["found"] = det.found;
      j["corners"] = corners_json(det.corners);
      j["pattern"] = std::to_string(pattern.cols) + "x" + std::to_string(pattern.rows);
      j["width"] = image.cols;
      j["height"] = image.rows;
      j["quality"] = det.quality;
      if (!det.found) j["reason"] = det.reason;
      out << j.dump() << "\n";
    } else if (det.found) {
      out << "found " << det.corners.size() << " corners (pattern " << pattern.cols << "x" << pattern.rows
          << ", quality " << std::fixed << std::setprecision(2) << det.quality << ", " << det.projection
          << ")\n";
      out << std::setprecision(4);
      for (std::size_t k = 0; k < det.corners.size(); ++k) {
        out << k << " " << det.corners[k].x << " " << det.corners[k].y << "\n";
      }
      out.unsetf(std::ios::floatfield);
    } else {
      out << "not found: " << det.reason << "\n";
    }
    return det.found ? 0 : 1;
  } catch (const BadInput& e) {
    err << "naoloop detect: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "naoloop detect: " << e.what() << "\n";
    return 2;
  }
}

int run_render_tool(const RenderToolOptions& o, std::ostream& out, std::ostream& err) {
  try {
    Checkerboard board;
    CameraIntrinsics camera;
    RenderSettings settings;
    BoardPose pose;
    try {
      board = camera::load_checkerboard(o.board_path.value_or(camera::default_board_path()));
      if (o.camera != "top" && o.camera != "bottom")
        throw BadInput("camera must be 'top' or 'bottom', not '" + o.camera + "'");
      camera = camera::load_camera(o.camera_path.value_or(camera::default_camera_path()), o.camera);
      if (o.ideal) {
        settings = RenderSettings::ideal();
      } else {
        const std::string path = o.settings_path.value_or(default_render_settings_path());
        if (o.settings_path || std::filesystem::exists(path)) settings = load_render_settings(path);
      }
      pose.rvec = parse_vec3(o.rvec, "--rvec");
      pose.tvec = parse_vec3(o.tvec, "--tvec");
    } catch (const BadInput&) {
      throw;
    } catch (const std::exception& e) {
      throw BadInput(e.what());
    }
    if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192) {
      throw BadInput("image size must be 16..8192 pixels each way");
    }
    if (settings.yuv422 && o.width % 2 != 0) throw BadInput("width must be even (YUV422 pairs pixels)");
    if (o.out_path.empty() || !has_png_extension(o.out_path)) throw BadInput("--out must name a .png file");
    if (!(pose.camera_centre_feet().z > 0.0))
      throw BadInput("the pose puts the camera on or below the ground");

    const BoardRenderer renderer(board, camera.scaled_to(o.width, o.height));
    const RenderedFrame frame = renderer.render(pose, settings, o.seed);
    try {
      plot::write_png(o.out_path, frame.bgr);
    } catch (const std::runtime_error&) {
      throw BadInput("cannot write '" + o.out_path + "'");
    }
    const std::string json_path = std::filesystem::path(o.out_path).replace_extension(".json").string();
    nlohmann::ordered_json j;
    j["corners"] = corners_json(frame.corners_px);
    j["visible"] = frame.corner_visible;
    j["width"] = o.width;
    j["height"] = o.height;
    j["camera"] = o.camera;
    j["rvec"] = {pose.rvec[0], pose.rvec[1], pose.rvec[2]};
    j["tvec"] = {pose.tvec[0], pose.tvec[1], pose.tvec[2]};
    j["seed"] = o.seed;
    std::ofstream f(json_path);
    f << j.dump(2) << "\n";
    if (!f) throw BadInput("cannot write '" + json_path + "'");
    out << "wrote " << o.out_path << " and " << json_path << " (" << frame.visible_count() << " of "
        << frame.corners_px.size() << " corners visible)\n";
    return 0;
  } catch (const BadInput& e) {
    err << "naoloop render: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "naoloop render: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace naoloop::vision
