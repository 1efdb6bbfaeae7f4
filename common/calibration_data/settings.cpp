#include "calibration_data/settings.h"
#include "util/config_dir.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace naoloop::calibration {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;


}  // namespace

DiffMode diff_mode_from_name(const std::string& name) {
  if (name == "auto") return DiffMode::kAutomatic;
  if (name == "numeric") return DiffMode::kNumericCentral;
  throw std::invalid_argument("unknown differentiation '" + name + "' (expected auto or numeric)");
}

CornerResidual corner_residual_from_name(const std::string& name) {
  if (name == "image") return CornerResidual::kImage;
  if (name == "ground") return CornerResidual::kGround;
  throw std::invalid_argument("unknown residual '" + name + "' (expected image or ground)");
}

const char* name_of(DiffMode mode) { return mode == DiffMode::kAutomatic ? "auto" : "numeric"; }
const char* name_of(CornerResidual kind) { return kind == CornerResidual::kImage ? "image" : "ground"; }

bool Stage::frees(int param) const {
  if (is_leg_param(param)) return legs;
  if (is_head_param(param)) return head;
  if (is_camera_param(param)) return cameras;
  return imu;
}

CalibrationSettings CalibrationSettings::defaults() {
  CalibrationSettings s;
  s.enabled.fill(true);
  s.enabled[kRHipYawPitchDelta] = false;
  s.stages = {Stage{"all", true, true, true, true}};
  return s;
}

CalibrationSettings load_settings(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("cannot read calibration settings '" + path + "': " + e.what());
  }
  CalibrationSettings s = CalibrationSettings::defaults();
  auto section = [&](const char* name) { return root[name]; };
  auto read = [&](const YAML::Node& node, const char* key, auto& target, double scale = 1.0) {
    if (!node || !node[key]) return;
    try {
      using Target = std::decay_t<decltype(target)>;
      if constexpr (std::is_same_v<Target, bool>) {
        target = node[key].as<bool>();
      } else if constexpr (std::is_same_v<Target, std::string>) {
        target = node[key].as<std::string>();
      } else if constexpr (std::is_integral_v<Target>) {
        target = node[key].as<Target>();
      } else {
        target = node[key].as<double>() * scale;
      }
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(path + ": field '" + key + "' has the wrong type");
    }
  };

  if (const YAML::Node params = section("parameters")) {
    if (!params.IsMap()) throw std::invalid_argument(path + ": 'parameters' must map names to true/false");
    for (const auto& kv : params) {
      const std::string name = kv.first.as<std::string>();
      const auto p = param_from_name(name);
      if (!p) throw std::invalid_argument(path + ": unknown parameter '" + name + "'");
      try {
        s.enabled[*p] = kv.second.as<bool>();
      } catch (const YAML::Exception&) {
        throw std::invalid_argument(path + ": parameter '" + name + "' must be true or false");
      }
    }
  }
  const YAML::Node residuals = section("residuals");
  std::string corner = name_of(s.corner_residual);
  read(residuals, "corners", corner);
  s.corner_residual = corner_residual_from_name(corner);
  read(residuals, "closed_loop", s.closed_loop_residual);
  read(residuals, "inertial", s.inertial_residual);

  const YAML::Node sigmas = section("sigmas");
  read(sigmas, "corner_px", s.corner_sigma_px);
  read(sigmas, "ground_mm", s.ground_sigma_m, 1e-3);
  read(sigmas, "loop_position_mm", s.loop_position_sigma_m, 1e-3);
  read(sigmas, "loop_rotation_deg", s.loop_rotation_sigma_rad, kRadPerDeg);
  read(sigmas, "inertial_deg", s.inertial_sigma_rad, kRadPerDeg);
  read(sigmas, "huber_threshold_sigmas", s.huber_threshold_sigmas);
  read(sigmas, "joint_deg", s.joint_sigma_rad, kRadPerDeg);
  read(sigmas, "outlier_sigmas", s.outlier_sigmas);
  if (!(s.joint_sigma_rad >= 0) || !std::isfinite(s.joint_sigma_rad))
    throw std::invalid_argument(path + ": sigmas.joint_deg must be >= 0 (0: exact joint readings)");
  if (!(s.outlier_sigmas > s.huber_threshold_sigmas))
    throw std::invalid_argument(path + ": sigmas.outlier_sigmas must be larger than huber_threshold_sigmas");
  for (double v : {s.corner_sigma_px, s.ground_sigma_m, s.loop_position_sigma_m, s.loop_rotation_sigma_rad,
                   s.inertial_sigma_rad, s.huber_threshold_sigmas}) {
    if (!(v > 0)) throw std::invalid_argument(path + ": every sigma must be positive");
  }

  if (const YAML::Node t = section("template")) {
    double left_y = 0.05, right_y = -0.05, x = 0.0;
    read(t, "left_sole_y_mm", left_y, 1e-3);
    read(t, "right_sole_y_mm", right_y, 1e-3);
    read(t, "soles_x_mm", x, 1e-3);
    s.feet.left_sole_in_feet = kinematics::Transformd::FromTranslation({x, left_y, 0.0});
    s.feet.right_sole_in_feet = kinematics::Transformd::FromTranslation({x, right_y, 0.0});
  }

  const YAML::Node solver = section("solver");
  std::string diff = name_of(s.diff);
  read(solver, "diff", diff);
  s.diff = diff_mode_from_name(diff);
  read(solver, "max_iterations", s.max_iterations);
  read(solver, "function_tolerance", s.function_tolerance);
  read(solver, "gradient_tolerance", s.gradient_tolerance);
  read(solver, "parameter_tolerance", s.parameter_tolerance);
  read(solver, "numeric_relative_step", s.numeric_relative_step);
  read(solver, "max_starts", s.max_starts);
  read(solver, "start_range_deg", s.start_range_rad, kRadPerDeg);
  read(solver, "start_seed", s.start_seed);
  read(solver, "min_corners_per_sample", s.min_corners_per_sample);
  if (s.max_iterations < 1 || s.max_starts < 1)
    throw std::invalid_argument(path + ": max_iterations and max_starts must be >= 1");
  if (solver && solver["stages"]) {
    s.stages.clear();
    for (const auto& node : solver["stages"]) {
      Stage st;
      st.name = node["name"] ? node["name"].as<std::string>() : "stage" + std::to_string(s.stages.size());
      read(node, "legs", st.legs);
      read(node, "head", st.head);
      read(node, "cameras", st.cameras);
      read(node, "imu", st.imu);
      s.stages.push_back(st);
    }
  }

  const YAML::Node verdict = section("verdict");
  read(verdict, "max_rms_px", s.max_rms_px);
  read(verdict, "max_loop_position_mm", s.max_loop_position_m, 1e-3);
  read(verdict, "max_condition_number", s.max_condition_number);
  read(verdict, "max_std_deg", s.max_std_rad, kRadPerDeg);
  read(verdict, "max_ground_std_1m_mm", s.max_ground_std_1m_m, 1e-3);
  read(verdict, "max_ground_std_3m_mm", s.max_ground_std_3m_m, 1e-3);
  read(verdict, "max_torso_std_deg", s.max_torso_std_rad, kRadPerDeg);
  return s;
}

CalibrationSettings load_default_settings() { return load_settings(util::config_path("calibration/default.yaml")); }

CalibrationSetup CalibrationSetup::load(const std::string& urdf_path, const std::string& cameras_path,
                                        const std::string& board_path) {
  return CalibrationSetup{kinematics::NaoModel::load(urdf_path), camera::load_camera_config(cameras_path),
                          camera::load_checkerboard(board_path)};
}

CalibrationSetup CalibrationSetup::load_default() {
  return load(util::config_path("robots/nao.urdf"), util::config_path("cameras/nao_v6.yaml"),
              util::config_path("markers/default_board.yaml"));
}

}  // namespace naoloop::calibration
