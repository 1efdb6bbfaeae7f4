#include "calibration/core/settings.h"

#include <cmath>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"
#include "platform/util/config_dir.h"

namespace naoloop::calibration {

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

namespace {

// residuals: which residuals enter the problem.
void read_residuals(const config::Fields& r, CalibrationSettings& s) {
  r.allow_only({"corners", "closed_loop", "inertial"});
  s.corner_residual =
      corner_residual_from_name(r.choice_or("corners", name_of(s.corner_residual), {"image", "ground"}));
  s.closed_loop_residual = r.flag_or("closed_loop", s.closed_loop_residual);
  s.inertial_residual = r.flag_or("inertial", s.inertial_residual);
}

// sigmas: the measurement noise the residuals are scaled by (mm and deg in the file).
void read_sigmas(const config::Fields& sg, CalibrationSettings& s) {
  using config::Range;
  sg.allow_only({"corner_px", "ground_mm", "loop_position_mm", "loop_rotation_deg", "inertial_deg",
                 "huber_threshold_sigmas", "joint_deg", "outlier_sigmas"});
  const auto sigma = [&](const char* key, double current, double unit, double max) {
    return sg.has(key) ? sg.number(key, Range::positive(max)) * unit : current;
  };
  s.corner_sigma_px = sigma("corner_px", s.corner_sigma_px, 1.0, 100.0);
  s.ground_sigma_m = sigma("ground_mm", s.ground_sigma_m, 1e-3, 1000.0);
  s.loop_position_sigma_m = sigma("loop_position_mm", s.loop_position_sigma_m, 1e-3, 1000.0);
  s.loop_rotation_sigma_rad = sigma("loop_rotation_deg", s.loop_rotation_sigma_rad, util::kRadPerDeg, 90.0);
  s.inertial_sigma_rad = sigma("inertial_deg", s.inertial_sigma_rad, util::kRadPerDeg, 90.0);
  s.huber_threshold_sigmas = sigma("huber_threshold_sigmas", s.huber_threshold_sigmas, 1.0, 1000.0);
  if (sg.has("joint_deg"))
    s.joint_sigma_rad = sg.number("joint_deg", Range::closed(0.0, 90.0)) * util::kRadPerDeg;
  s.outlier_sigmas = sigma("outlier_sigmas", s.outlier_sigmas, 1.0, 1000.0);
  if (!(s.outlier_sigmas > s.huber_threshold_sigmas))
    throw sg.error("outlier_sigmas", "must be larger than huber_threshold_sigmas");
}

// template: where the template holds the soles in the feet frame (mm in the file).
void read_template(const config::Fields& t, CalibrationSettings& s) {
  using config::Range;
  t.allow_only({"left_sole_y_mm", "right_sole_y_mm", "soles_x_mm"});
  const Range place = Range::closed(-1000.0, 1000.0);
  const double left_y = t.number_or("left_sole_y_mm", 50.0, place) * 1e-3;
  const double right_y = t.number_or("right_sole_y_mm", -50.0, place) * 1e-3;
  const double x = t.number_or("soles_x_mm", 0.0, place) * 1e-3;
  s.feet.left_sole_in_feet = kinematics::Transformd::FromTranslation({x, left_y, 0.0});
  s.feet.right_sole_in_feet = kinematics::Transformd::FromTranslation({x, right_y, 0.0});
}

// solver: derivatives, tolerances, multi-start and the stages of the solve.
void read_solver(const config::Fields& sv, CalibrationSettings& s) {
  using config::Range;
  sv.allow_only({"diff", "numeric_relative_step", "max_iterations", "function_tolerance",
                 "gradient_tolerance", "parameter_tolerance", "stages", "max_starts", "start_range_deg",
                 "start_seed", "min_corners_per_sample"});
  s.diff = diff_mode_from_name(sv.choice_or("diff", name_of(s.diff), {"auto", "numeric"}));
  s.max_iterations = sv.integer_or("max_iterations", s.max_iterations, 1, 100000);
  s.function_tolerance = sv.number_or("function_tolerance", s.function_tolerance, Range::positive(1.0));
  s.gradient_tolerance = sv.number_or("gradient_tolerance", s.gradient_tolerance, Range::positive(1.0));
  s.parameter_tolerance = sv.number_or("parameter_tolerance", s.parameter_tolerance, Range::positive(1.0));
  s.numeric_relative_step =
      sv.number_or("numeric_relative_step", s.numeric_relative_step, Range::positive(0.1));
  s.max_starts = sv.integer_or("max_starts", s.max_starts, 1, 10000);
  if (sv.has("start_range_deg"))
    s.start_range_rad = sv.number("start_range_deg", Range::closed(0.0, 90.0)) * util::kRadPerDeg;
  s.start_seed =
      static_cast<unsigned>(sv.integer_or("start_seed", static_cast<int>(s.start_seed), 0, 2147483647));
  s.min_corners_per_sample = sv.integer_or("min_corners_per_sample", s.min_corners_per_sample, 1, 10000);
  if (sv.has("stages")) {
    s.stages.clear();
    for (const config::Fields& st : sv.maps("stages", 1, 100)) {
      st.allow_only({"name", "legs", "head", "cameras", "imu"});
      Stage stage;
      stage.name = st.text_or("name", "stage" + std::to_string(s.stages.size()));
      stage.legs = st.flag_or("legs", stage.legs);
      stage.head = st.flag_or("head", stage.head);
      stage.cameras = st.flag_or("cameras", stage.cameras);
      stage.imu = st.flag_or("imu", stage.imu);
      s.stages.push_back(stage);
    }
  }
}

// verdict: the limits a calibration must meet to be accepted.
void read_verdict(const config::Fields& v, CalibrationSettings& s) {
  using config::Range;
  v.allow_only({"max_rms_px", "max_loop_position_mm", "max_condition_number", "max_std_deg",
                "max_ground_std_1m_mm", "max_ground_std_3m_mm", "max_torso_std_deg"});
  const auto limit = [&](const char* key, double current, double unit) {
    return v.has(key) ? v.number(key, Range::positive()) * unit : current;
  };
  s.max_rms_px = limit("max_rms_px", s.max_rms_px, 1.0);
  s.max_loop_position_m = limit("max_loop_position_mm", s.max_loop_position_m, 1e-3);
  s.max_condition_number = limit("max_condition_number", s.max_condition_number, 1.0);
  s.max_std_rad = limit("max_std_deg", s.max_std_rad, util::kRadPerDeg);
  s.max_ground_std_1m_m = limit("max_ground_std_1m_mm", s.max_ground_std_1m_m, 1e-3);
  s.max_ground_std_3m_m = limit("max_ground_std_3m_mm", s.max_ground_std_3m_m, 1e-3);
  s.max_torso_std_rad = limit("max_torso_std_deg", s.max_torso_std_rad, util::kRadPerDeg);
}

}  // namespace

CalibrationSettings load_settings(const std::string& path) {
  const config::Fields root = config::YamlFile::load(path).root();
  root.allow_only({"parameters", "residuals", "sigmas", "template", "solver", "verdict"});
  CalibrationSettings s = CalibrationSettings::defaults();

  if (const auto params = root.optional_map("parameters")) {
    for (const std::string& name : params->keys()) {
      const auto p = param_from_name(name);
      if (!p) throw params->error(name, "unknown parameter (see calibration/parameters.h for the names)");
      s.enabled[*p] = params->flag(name);
    }
  }
  if (const auto r = root.optional_map("residuals")) read_residuals(*r, s);
  if (const auto sg = root.optional_map("sigmas")) read_sigmas(*sg, s);
  if (const auto t = root.optional_map("template")) read_template(*t, s);
  if (const auto sv = root.optional_map("solver")) read_solver(*sv, s);
  if (const auto v = root.optional_map("verdict")) read_verdict(*v, s);
  return s;
}

CalibrationSettings load_default_settings() {
  return load_settings(util::config_path("calibration/default.yaml"));
}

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
