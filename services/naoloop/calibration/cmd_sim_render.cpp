// naoloop sim-render --poses FILE --out DIR: what the simulated robot's cameras see in each pose.
//
// For every pose of the file the simulated robot (hidden offsets from --seed) is commanded to the
// pose, settles, and the pose's camera renders its image. Written beside each other:
//   DIR/pose_NN.png   the image
//   DIR/pose_NN.json  {"camera": "bottom", "corners": [[u, v], ...], "visible": [true, ...]}
//                     the true corner pixels in corner-id order (NaN-free: hidden corners as null)
// so the detector can be measured against truth.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "calibration/pose_planning/pose_file.h"
#include "calibration/rig/template_robot.h"
#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"
#include "calibration/vision/renderer.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/plot/plot.h"
#include "platform/util/angles.h"

namespace naoloop::cli {
namespace {

struct SimRenderOptions {
  std::string pose_file;
  std::string out_dir;
  std::uint64_t seed = 1;
  int width_px = 640;
  int height_px = 480;
  double backlash_deg = 0.0;
  bool ideal = false;
};

int run_sim_render(const SimRenderOptions& o) {
  const auto setup = calibration::CalibrationSetup::load_default();
  const kinematics::FeetPlacement feet;
  const auto poses =
      pose_planning::read_pose_file(o.pose_file.empty() ? pose_planning::default_pose_file() : o.pose_file);
  rig::TemplateRobotOptions robot_options;
  robot_options.backlash_rad = util::deg_to_rad(o.backlash_deg);
  rig::TemplateRobot robot(setup.model, feet, o.seed, robot_options);
  const auto board = camera::load_checkerboard(camera::default_board_path());
  const vision::RenderSettings settings =
      o.ideal ? vision::RenderSettings::ideal()
              : vision::load_render_settings(vision::default_render_settings_path());
  std::filesystem::create_directories(o.out_dir);
  int written = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto plan = pose_planning::plan_pose(setup, feet, poses[i]);
    for (const auto& problem : plan.problems)
      std::cerr << "naoloop sim-render: pose " << i << ": " << problem << "\n";
    robot.command(plan.targets_rad);
    for (int cycle = 0; cycle < 6000 && (cycle < 2 || robot.moving()); ++cycle) robot.step(0.01);
    const auto camera = kinematics::camera_from_name(poses[i].camera);
    const vision::BoardRenderer renderer(board,
                                         camera::load_camera(camera::default_camera_path(), poses[i].camera)
                                             .scaled_to(o.width_px, o.height_px));
    const kinematics::Transformd optical_in_feet = robot.optical_in_feet(camera);
    const vision::RenderedFrame frame = renderer.render(
        vision::BoardPose::from_optical_in_feet(optical_in_feet.rotation, optical_in_feet.translation),
        settings, o.seed * 7919 + i);
    char stem[32];
    std::snprintf(stem, sizeof(stem), "pose_%02zu", i);
    const std::filesystem::path base = std::filesystem::path(o.out_dir) / stem;
    plot::write_png(base.string() + ".png", frame.bgr);
    nlohmann::json corners = nlohmann::json::array();
    for (const auto& c : frame.corners_px) {
      corners.push_back(std::isfinite(c.x) && std::isfinite(c.y) ? nlohmann::json::array({c.x, c.y})
                                                                 : nlohmann::json());
    }
    nlohmann::json doc = {
        {"camera", poses[i].camera}, {"corners", corners}, {"visible", frame.corner_visible}};
    std::ofstream(base.string() + ".json") << doc.dump(1) << "\n";
    std::cerr << "naoloop sim-render: [" << i + 1 << "/" << poses.size() << "] " << base.string() << ".png ("
              << poses[i].camera << " camera, " << frame.visible_count() << " corners visible)\n";
    ++written;
  }
  return written == static_cast<int>(poses.size()) ? kOk : kFailed;
}

}  // namespace

void add_sim_render_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimRenderOptions>();
  auto* cmd = app.add_subcommand("sim-render",
                                 "render the simulated robot's camera images in every pose of a pose file");
  cmd->add_option("--poses", o->pose_file, "pose file (default: config/calibration/poses.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out_dir, "output directory (PNG and true-corner JSON per pose)")->required();
  cmd->add_option("--seed", o->seed, "seed of the simulated robot (hidden offsets) and of the image noise");
  cmd->add_option("--width", o->width_px, "image width")->check(CLI::IsMember({320, 640, 1280}));
  cmd->add_option("--height", o->height_px, "image height")->check(CLI::IsMember({240, 480, 960}));
  cmd->add_option("--backlash-deg", o->backlash_deg, "simulated joint backlash")->check(CLI::Range(0.0, 2.0));
  cmd->add_flag("--ideal", o->ideal, "no blur, noise or exposure variation");
  cmd->callback([o, &exit_code] { exit_code = run_sim_render(*o); });
}

}  // namespace naoloop::cli
