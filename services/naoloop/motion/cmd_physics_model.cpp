// naoloop physics-model: writes the MJCF model of the physics-simulated NAO.
//
//   naoloop physics-model --out FILE [--floor-pitch-deg D] [--floor-roll-deg D] [--timestep-s S]
//                         [--urdf FILE] [--masses FILE] [--servo FILE] [--stand-seconds S]
// The model is generated from the project's URDF, link masses and servo files (common/motion/physics),
// exactly as the physics backend runs it; prints the file written and the model's total mass.
// --stand-seconds S also runs the robot holding robot::standing_pose_rad() for S simulated seconds
// (12 ms cycles) and prints its CoM height, whether it fell and how much faster than real time it ran.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "motion/physics/link_masses.h"
#include "motion/physics/mjcf_generator.h"
#include "motion/physics/physics_robot.h"
#include "motion_commands.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"

namespace naoloop::cli {
namespace {

struct PhysicsModelOptions {
  std::string out;
  physics::PhysicsConfig config;
  double stand_seconds = 0.0;
};

void stand(const physics::PhysicsConfig& model_config, double seconds) {
  physics::PhysicsConfig config = model_config;
  config.cycle_s = 0.012;
  if (std::abs(config.cycle_s / config.timestep_s - std::round(config.cycle_s / config.timestep_s)) > 1e-9) {
    config.timestep_s = 0.002;
  }
  physics::PhysicsRobot robot(config);
  physics::JointCommandFrame command;
  command.position_rad = robot::standing_pose_rad();
  command.stiffness.fill(1.0);
  robot.set_command(command);
  const double com_height_m = robot.ground_truth().com_in_world.z();
  const int cycles = static_cast<int>(std::lround(seconds / config.cycle_s));
  bool fell = false;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < cycles; ++k) {
    robot.step_cycle();
    fell = fell || robot.ground_truth().fallen;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double simulated_s = cycles * config.cycle_s;
  std::cout << "stood " << simulated_s << " s (" << cycles << " cycles of " << config.cycle_s * 1e3
            << " ms): CoM height " << com_height_m << " m at the start, " << (fell ? "FELL" : "did not fall")
            << "; " << wall_s << " s wall, " << simulated_s / wall_s << " x real time, "
            << wall_s / cycles * 1e6 << " us per cycle\n";
}

int run_physics_model(const PhysicsModelOptions& options) {
  const std::string xml = physics::generate_mjcf(options.config);
  std::ofstream out(options.out);
  if (!out) throw util::InputError("--out", "", "cannot write " + options.out);
  out << xml;
  out.close();
  if (!out) throw util::InputError("--out", "", "cannot write " + options.out);
  const double mass_kg = physics::load_link_masses(physics::masses_path_of(options.config)).total_kg();
  std::cout << "wrote " << options.out << " (" << xml.size() << " bytes); total mass " << mass_kg << " kg\n";
  if (options.stand_seconds > 0.0) stand(options.config, options.stand_seconds);
  return kOk;
}

}  // namespace

void add_physics_model_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PhysicsModelOptions>();
  CLI::App* cmd = app.add_subcommand("physics-model", "Write the MJCF model of the physics-simulated NAO");
  cmd->add_option("--out", options->out, "MJCF file to write")->required();
  cmd->add_option("--floor-pitch-deg", options->config.floor_pitch_deg,
                  "Floor pitch (positive: uphill along +x)");
  cmd->add_option("--floor-roll-deg", options->config.floor_roll_deg,
                  "Floor roll (positive: uphill along +y)");
  cmd->add_option("--timestep-s", options->config.timestep_s, "Physics timestep (default 0.002)");
  cmd->add_option("--urdf", options->config.urdf_path, "URDF (default: config/robots/nao.urdf)");
  cmd->add_option("--masses", options->config.masses_path,
                  "Link masses (default: config/robots/nao_masses.yaml)");
  cmd->add_option("--servo", options->config.servo_path,
                  "Servo model (default: config/robots/nao_servo.yaml)");
  cmd->add_option("--stand-seconds", options->stand_seconds,
                  "Also stand the robot this long (simulated) and print how it did and how fast it ran")
      ->check(CLI::Range(0.0, 3600.0));
  cmd->callback([options, &exit_code] {
    // The robot cycle does not enter the model; keep it a multiple of the timestep for validate().
    options->config.cycle_s = options->config.timestep_s;
    exit_code = run_physics_model(*options);
  });
}

}  // namespace naoloop::cli
