// naoloop physics-model: writes the MJCF model of the physics-simulated NAO.
//
//   naoloop physics-model --out FILE [--floor-pitch-deg D] [--floor-roll-deg D] [--timestep-s S]
//                         [--urdf FILE] [--masses FILE] [--servo FILE]
// The model is generated from the project's URDF, link masses and servo files (common/physics),
// exactly as the physics backend runs it; prints the file written and the model's total mass.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "physics/link_masses.h"
#include "physics/mjcf_generator.h"
#include "util/input_error.h"

namespace naoloop::cli {
namespace {

struct PhysicsModelOptions {
  std::string out;
  physics::PhysicsConfig config;
};

int run_physics_model(const PhysicsModelOptions& options) {
  const std::string xml = physics::generate_mjcf(options.config);
  std::ofstream out(options.out);
  if (!out) throw util::InputError("--out", "", "cannot write " + options.out);
  out << xml;
  out.close();
  if (!out) throw util::InputError("--out", "", "cannot write " + options.out);
  const double mass_kg = physics::load_link_masses(physics::masses_path_of(options.config)).total_kg();
  std::cout << "wrote " << options.out << " (" << xml.size() << " bytes); total mass " << mass_kg << " kg\n";
  return kOk;
}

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
  cmd->callback([options, &exit_code] {
    // The robot cycle does not enter the model; keep it a multiple of the timestep for validate().
    options->config.cycle_s = options->config.timestep_s;
    exit_code = run_physics_model(*options);
  });
}

}  // namespace

NAOLOOP_REGISTER_COMMAND(physics_model, add_physics_model_command);

}  // namespace naoloop::cli
