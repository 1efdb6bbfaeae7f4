// naoloop fk: forward kinematics of any URDF between two links.
//
//   naoloop fk [--urdf FILE] --from LINK --to LINK [--joints NAME=RAD,...] [--calibrated] [--json]
// prints T_from_to (maps coordinates in `to` to coordinates in `from`), metres and radians. Joints
// not given are 0; mimic joints (RHipYawPitch on a NAO) follow their master. --calibrated adds
// each joint's <calibration rising> (a calibrated URDF written by `naoloop solve`).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "command.h"
#include "platform/kinematics/robot_model.h"
#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"
#include "platform_commands.h"

namespace naoloop::cli {
namespace {

struct FkOptions {
  std::string urdf = util::config_path("robots/nao.urdf");
  std::string from;
  std::string to;
  std::string joints;
  bool calibrated = false;
  bool json = false;
};

std::map<std::string, double> parse_joints(const std::string& text) {
  std::map<std::string, double> out;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--joints: '" + item + "' is not NAME=RAD");
    }
    const std::string name = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    std::size_t used = 0;
    double rad = 0;
    try {
      rad = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size())
      throw std::invalid_argument("--joints: '" + value + "' is not a number");
    // stod takes "nan" and "inf" ("1e999" it throws for: not a number above); an angle is finite.
    if (!std::isfinite(rad))
      throw std::invalid_argument("--joints: " + name + " must be a finite number, got " + value);
    if (!out.emplace(name, rad).second)
      throw std::invalid_argument("--joints: joint '" + name + "' given twice");
  }
  return out;
}

int run_fk(const FkOptions& options) {
  const kinematics::RobotModel model = kinematics::RobotModel::from_urdf_file(options.urdf);
  const std::map<std::string, double> joints = parse_joints(options.joints);
  // The flags name what the model lacks (the model's own error would name neither flag nor file).
  for (const auto& [flag, link] : {std::pair{"--from", options.from}, std::pair{"--to", options.to}}) {
    if (!model.has_link(link)) throw util::InputError(flag, "", "no link '" + link + "' in " + options.urdf);
  }
  for (const auto& [name, rad] : joints) {
    if (!model.has_joint(name)) throw util::InputError("--joints", name, "no such joint in " + options.urdf);
  }
  const kinematics::Transformd t = model.transform(options.from, options.to, joints, options.calibrated);
  const Eigen::Vector3d rpy = kinematics::rpy_from_rotation(t.rotation);
  const Eigen::Matrix4d m = t.matrix();
  if (options.json) {
    nlohmann::ordered_json j;
    j["urdf"] = options.urdf;
    j["from"] = options.from;
    j["to"] = options.to;
    j["calibrated"] = options.calibrated;
    j["joints_rad"] = joints;
    j["matrix"] = nlohmann::ordered_json::array();
    for (int r = 0; r < 4; ++r) j["matrix"].push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    j["translation_m"] = {t.translation.x(), t.translation.y(), t.translation.z()};
    j["rpy_rad"] = {rpy.x(), rpy.y(), rpy.z()};
    std::cout << std::setprecision(17) << j.dump(2) << "\n";
    return kOk;
  }
  std::cout << "T_" << options.from << "_" << options.to << " (" << model.name() << "):\n";
  std::cout << std::fixed << std::setprecision(9);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) std::cout << std::setw(14) << m(r, c);
    std::cout << "\n";
  }
  std::cout << "xyz_m " << t.translation.x() << " " << t.translation.y() << " " << t.translation.z() << "\n";
  std::cout << "rpy_rad " << rpy.x() << " " << rpy.y() << " " << rpy.z() << "\n";
  return kOk;
}

}  // namespace

void add_fk_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<FkOptions>();
  CLI::App* cmd = app.add_subcommand("fk", "Forward kinematics between two links of a URDF");
  cmd->add_option("--urdf", options->urdf, "URDF file (default: the project's NAO model)");
  cmd->add_option("--from", options->from, "Link whose frame the result is expressed in")->required();
  cmd->add_option("--to", options->to, "Link whose pose is printed")->required();
  cmd->add_option("--joints", options->joints, "Joint angles NAME=RAD,NAME=RAD,... (others are 0)");
  cmd->add_flag("--calibrated", options->calibrated, "Add the URDF's <calibration rising> offsets");
  cmd->add_flag("--json", options->json, "Print JSON");
  cmd->callback([options, &exit_code] { exit_code = run_fk(*options); });
}

}  // namespace naoloop::cli
