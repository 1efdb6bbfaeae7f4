// The work behind `naoloop detect` and `naoloop render`, kept apart from the command line so that
// tests can run it without the executable.
//
// Both return the process exit code of services/naoloop/command.h: 0 done (detect: found), 1 not
// found, 2 bad input (unreadable file, bad pattern, bad pose, ...). Results go to `out`, problems to
// `err` as one line "naoloop <command>: <message>".
#pragma once

#include <cstdint>
#include <iosfwd>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/vision/detector.h"

namespace naoloop::vision {

struct DetectToolOptions {
  std::string image_path;                    // PNG or JPEG (anything OpenCV's imread decodes)
  std::string pattern = "3x3";               // inner corners COLSxROWS
  std::optional<std::string> board_path;     // board file (colours); default: the project's board
  std::optional<std::string> settings_path;  // detector settings; default: config/vision/detector.yaml
  bool json = false;
  std::optional<std::string> overlay_path;  // PNG with the corners drawn
};

// Prints the corners, one "id u v" line each (or {"found": ..., "corners": [[u, v], ...], ...}).
// The board file's colours are used when the pattern is the board's own or --board was given.
int run_detect_tool(const DetectToolOptions& options, std::ostream& out, std::ostream& err);

struct RenderToolOptions {
  std::optional<std::string> board_path;   // default: the project's board
  std::optional<std::string> camera_path;  // default: config/cameras/nao_v6.yaml
  std::string camera = "bottom";           // top | bottom
  std::string rvec;                        // "a,b,c": Rodrigues vector, feet frame -> camera optical frame
  std::string tvec;                        // "x,y,z": metres
  int width = 640;
  int height = 480;
  std::uint64_t seed = 0;
  std::optional<std::string> settings_path;  // render settings; default: config/vision/render.yaml
  bool ideal = false;                        // no variation, blur or noise
  std::string out_path;                      // .png; the corners go beside it as .json
};

// Writes OUT.png and OUT.json {"corners": [[u, v], ...], "visible": [...], ...} (true pixels in
// corner-id order).
int run_render_tool(const RenderToolOptions& options, std::ostream& out, std::ostream& err);

// Parses "a,b,c" into three finite numbers; throws std::invalid_argument naming `what`.
cv::Vec3d parse_vec3(const std::string& text, const std::string& what);

// Draws detected corners (ids, grid lines) or the reason for not finding them.
cv::Mat draw_detection(const cv::Mat& image, const Detection& detection, const PatternSize& pattern);

}  // namespace naoloop::vision
