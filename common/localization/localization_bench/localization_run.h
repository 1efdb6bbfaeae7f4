// One benchmark run: a scenario's world simulated once (truth, odometry, camera views), then each
// method's filter fed the same measurements. Only the judge (FrameRecord::truth) sees the truth.
//
// Robot calibration conditions:
//   calibrated        the calibration left residual camera and inertial errors of its own standard
//                     deviations (drawn by the seed) and says so in its offsets (version 1);
//   pitch_error_1deg  both cameras are pitched 1 deg more than the robot believes, and the robot has
//                     no camera calibration (offsets version 0): the calibration-aware model uses its
//                     configured default for an uncalibrated robot.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calibration/offsets/robot_offsets.h"
#include "localization/amcl/amcl_parameters.h"
#include "localization/amcl/shared_angle_estimator.h"
#include "localization/amcl/team_ball.h"
#include "localization/field/field_model.h"
#include "localization/localization_bench/scenarios.h"
#include "localization/mrpt_mcl/mrpt_mcl.h"
#include "localization/percept_sim/ball_script.h"
#include "localization/percept_sim/camera_sim.h"
#include "localization/percept_sim/odometry_sim.h"
#include "localization/percepts/covariance_model.h"

namespace naoloop::localization_bench {

enum class Calibration { kCalibrated, kPitchError1Deg };
const char* calibration_name(Calibration c);  // "calibrated", "pitch_error_1deg"

// Which filter a method runs: the project's (amcl/amcl.h) or MRPT's (mrpt_mcl/mrpt_mcl.h).
enum class FilterKind { kAmcl, kMrpt };

struct MethodSpec {
  std::string name;
  amcl::AmclParameters amcl;
  bool calibration_aware = true;  // else the fixed covariance model
  // Learn the errors the calibration left (amcl/shared_angle_estimator.h) from its covariance.
  bool learns_calibration_residual = true;
  FilterKind filter = FilterKind::kAmcl;
  mrpt_mcl::MrptMclParameters mrpt;  // FilterKind::kMrpt only
};
// amcl (calibration-aware), fixed_covariance (the same filter, B-Human's fixed model), baseline
// (MRPT's Monte Carlo localization: KLD-sampling, a likelihood field of the field's paint; it
// takes the percepts' positions and not their covariance), plain_mcl (this project's filter as a
// plain MCL: a fixed count of 500 particles resampled every update, no KLD, no augmentation, the
// percepts taken as independent (no tempering), the fixed model).
std::vector<MethodSpec> benchmark_methods();

struct WorldSettings {
  percept_sim::CameraSimParameters camera;
  percept_sim::OdometryNoise odometry;
  percepts::CalibrationAwareParameters aware;
  percepts::FixedCovarianceParameters fixed;
  double orientation_stddev_rad = 0.1;  // what the robot's detector claims for an intersection
  // What a calibration leaves behind, and says it does (radians).
  std::array<double, 3> calibrated_camera_stddev_rad{0.001, 0.0015, 0.001};
  std::array<double, 2> calibrated_inertial_stddev_rad{0.001, 0.001};
  double pitch_error_rad = 1.0 * field::kPi / 180;
  percept_sim::BallScriptParameters ball;
  double ball_percept_floor_m = 0.05;  // a ball detector's own error on the ground, per axis
};

// The heights of the top and bottom cameras above the ground (m) in the simulation's walk stance,
// from the NAO's kinematic chain (head yaw 0).
std::array<double, 2> camera_heights_m(const kinematics::NaoModel& nao,
                                       const percept_sim::CameraSimParameters& camera);

struct World {
  std::vector<percept_sim::TruthSample> truth;
  std::vector<field::FieldPose> odometry;                       // [i]: from frame i-1 to i ([0] zero)
  std::vector<std::vector<percept_sim::CameraView>> views;      // [i]: what frame i's cameras saw
  std::vector<std::optional<percept_sim::TeamBall>> team_ball;  // [i]: what the teammates said
  offsets::RobotOffsets offsets;                                // what the robot knows of itself
};

World simulate_world(const Scenario& scenario, Calibration calibration, const field::FieldModel& field,
                     const kinematics::NaoModel& nao,
                     const std::map<std::string, camera::CameraIntrinsics>& cameras,
                     const WorldSettings& settings, std::uint64_t seed);

struct FrameRecord {
  double t_s = 0.0;
  field::FieldPose truth;  // for the judge only
  bool kidnapped = false;
  field::FieldPose estimate;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double update_ms = 0.0;
  int particles = 0;
  int percepts = 0;
  // The particles' positions (field frame) at the frames after a kidnap the pictures show the cloud
  // at (kCloudSecondsAfterKidnap); empty at every other frame and for a filter that does not say.
  std::vector<Eigen::Vector2d> cloud_m;
};
// When, after each kidnap, a run keeps its filter's particle cloud: at once, and 1 s and 3 s after.
inline constexpr double kCloudSecondsAfterKidnap[] = {0.0, 1.0, 3.0};

// A frame's ball sighting for the filter (amcl/team_ball.h): the first camera's ball percept, through
// the camera the robot believes it has and the covariance model (plus ball_percept_floor_m), with the
// teammates' ball; empty unless both exist and the team did not see the ball rolling.
std::optional<amcl::BallSighting> ball_sighting(const std::vector<percept_sim::CameraView>& views,
                                                const std::optional<percept_sim::TeamBall>& team,
                                                const percepts::GroundCovarianceModel& model,
                                                const WorldSettings& settings);

std::vector<FrameRecord> run_filter(const World& world, const Scenario& scenario, const MethodSpec& method,
                                    const field::FieldModel& field, const WorldSettings& settings,
                                    std::uint64_t seed);

}  // namespace naoloop::localization_bench
