// `naoloop detect` and `naoloop render`: the marker detector on one image file, and one rendered
// marker image with its true corners. The work is in common/calibration/vision/marker_tool.h.
//
//   naoloop detect --image FILE [--pattern COLSxROWS] [--board FILE] [--json] [--overlay OUT.png]
//   naoloop render --rvec a,b,c --tvec x,y,z --out OUT.png [--board FILE] [--camera top|bottom]
//                  [--width W] [--height H] [--seed S] [--settings FILE] [--ideal]
// Exit codes: 0 found / written, 1 not found, 2 bad input.
#include <iostream>
#include <memory>
#include <string>

#include "calibration/vision/marker_tool.h"
#include "calibration_commands.h"
#include "command.h"

namespace naoloop::cli {

void add_detect_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<vision::DetectToolOptions>();
  auto board = std::make_shared<std::string>();
  auto settings = std::make_shared<std::string>();
  auto overlay = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("detect", "find the marker's corners in a PNG or JPEG image");
  cmd->add_option("--image", options->image_path, "image file (PNG or JPEG)")->required();
  cmd->add_option("--pattern", options->pattern, "inner corners COLSxROWS (default 3x3, the marker)");
  cmd->add_option("--board", *board,
                  "board file for the square colours (default config/markers/default_board.yaml)");
  cmd->add_option("--settings", *settings, "detector settings (default config/vision/detector.yaml)");
  cmd->add_flag("--json", options->json, "print {\"found\": ..., \"corners\": [[u, v], ...]}");
  cmd->add_option("--overlay", *overlay, "write a PNG with the corners drawn");
  cmd->callback([options, board, settings, overlay, &exit_code] {
    if (!board->empty()) options->board_path = *board;
    if (!settings->empty()) options->settings_path = *settings;
    if (!overlay->empty()) options->overlay_path = *overlay;
    exit_code = vision::run_detect_tool(*options, std::cout, std::cerr);
  });
}

void add_render_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<vision::RenderToolOptions>();
  auto board = std::make_shared<std::string>();
  auto camera_file = std::make_shared<std::string>();
  auto settings = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("render", "render a camera image of the marker and its true corners");
  cmd->add_option("--board", *board, "board file (default config/markers/default_board.yaml)");
  cmd->add_option("--camera", options->camera, "top or bottom (default bottom)");
  cmd->add_option("--camera-file", *camera_file, "camera file (default config/cameras/nao_v6.yaml)");
  cmd->add_option("--rvec", options->rvec,
                  "Rodrigues rotation a,b,c of marker-frame points into the camera frame")
      ->required();
  cmd->add_option("--tvec", options->tvec, "translation x,y,z in metres (camera optical frame)")->required();
  cmd->add_option("--width", options->width, "image width (default 640)");
  cmd->add_option("--height", options->height, "image height (default 480)");
  cmd->add_option("--seed", options->seed, "seed of the appearance and noise (default 0)");
  cmd->add_option("--settings", *settings, "render settings (default config/vision/render.yaml)");
  cmd->add_flag("--ideal", options->ideal, "no blur, noise or appearance variation");
  cmd->add_option("--out", options->out_path, "output PNG; the corners go beside it as .json")->required();
  cmd->callback([options, board, camera_file, settings, &exit_code] {
    if (!board->empty()) options->board_path = *board;
    if (!camera_file->empty()) options->camera_path = *camera_file;
    if (!settings->empty()) options->settings_path = *settings;
    exit_code = vision::run_render_tool(*options, std::cout, std::cerr);
  });
}

}  // namespace naoloop::cli
