// Calibration settings (format: config/calibration/default.yaml) and the fixed set-up
// (robot model, cameras, marker) they are used with.
//
// Units: SI in these structs; the YAML file writes millimetres, degrees and pixels with the unit in
// each field's name.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "calibration/camera/checkerboard.h"
#include "calibration/camera/pinhole_camera.h"
#include "calibration/core/parameters.h"
#include "platform/kinematics/nao_model.h"
#include "platform/util/angles.h"

namespace naoloop::calibration {

enum class DiffMode { kAutomatic, kNumericCentral };
enum class CornerResidual { kImage, kGround };

DiffMode diff_mode_from_name(const std::string& name);              // "auto" | "numeric"
CornerResidual corner_residual_from_name(const std::string& name);  // "image" | "ground"
const char* name_of(DiffMode mode);
const char* name_of(CornerResidual kind);

// One step of staged parameter release: which parameter groups are free in it.
struct Stage {
  std::string name;
  bool legs = true;
  bool head = true;
  bool cameras = true;
  bool imu = true;
  bool frees(int param) const;
};

struct CalibrationSettings {
  ParamMask enabled{};  // parameters estimated; the others stay at 0

  CornerResidual corner_residual = CornerResidual::kImage;
  bool closed_loop_residual = true;
  bool inertial_residual = true;

  // Measurement standard deviations: each residual is divided by its sigma.
  double corner_sigma_px = 0.5;
  double ground_sigma_m = 0.005;
  double loop_position_sigma_m = 0.001;
  double loop_rotation_sigma_rad = util::deg_to_rad(0.5);
  double inertial_sigma_rad = util::deg_to_rad(0.2);
  double huber_threshold_sigmas = 3.0;  // Huber loss on corner residuals, in sigmas
  // Joint angle error of a reading that is the same for every residual of its sample: encoder noise
  // and quantisation, plus what backlash leaves after a fixed approach direction. With it > 0 the
  // robust solve is followed by generalised least squares (calibrator.h); 0 treats readings as exact.
  double joint_sigma_rad = util::deg_to_rad(0.03);
  double outlier_sigmas = 6.0;  // corners beyond this (after the robust solve) leave the GLS step

  kinematics::FeetPlacement feet;

  // Solver.
  DiffMode diff = DiffMode::kAutomatic;
  int max_iterations = 200;
  double function_tolerance = 1e-14;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  double numeric_relative_step = 1e-6;             // central differences
  std::vector<Stage> stages;                       // empty: one stage with everything free
  int max_starts = 8;                              // multi-start: tries until one is accepted
  double start_range_rad = util::deg_to_rad(6.5);  // restarts draw from +-range (uniform)
  unsigned start_seed = 1;
  int min_corners_per_sample = 4;

  // Verdict.
  double max_rms_px = 1.5;  // corner reprojection RMS (of the 2-D error)
  double max_loop_position_m = 0.005;
  double max_condition_number = 1e4;
  double max_std_rad = util::deg_to_rad(1.5);  // any single parameter (catches weak directions)
  // Task-oriented acceptance (calibration/task_accuracy.h): the top camera's ground projection and
  // the torso orientation in the working stance, one sigma from the covariance.
  double max_ground_std_1m_m = 0.005;
  double max_ground_std_3m_m = 0.040;
  double max_torso_std_rad = util::deg_to_rad(0.3);

  static CalibrationSettings defaults();  // the built-in defaults, same as config/calibration/default.yaml
};

// Throws util::InputError naming the file and the bad field (unknown keys, wrong types, values out
// of range, non-finite numbers).
CalibrationSettings load_settings(const std::string& path);
// config/calibration/default.yaml.
CalibrationSettings load_default_settings();

// The fixed physical set-up.
struct CalibrationSetup {
  kinematics::NaoModel model;
  std::map<std::string, camera::CameraIntrinsics> cameras;  // "top", "bottom"
  camera::Checkerboard board;

  static CalibrationSetup load(const std::string& urdf_path, const std::string& cameras_path,
                               const std::string& board_path);
  // config/robots/nao.urdf, config/cameras/nao_v6.yaml, config/markers/default_board.yaml.
  static CalibrationSetup load_default();
};

}  // namespace naoloop::calibration
