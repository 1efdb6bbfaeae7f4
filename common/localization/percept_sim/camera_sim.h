// What the NAO's two cameras see from the true pose: pixels of the field's features as the TRUE
// camera forms them, with the camera the robot BELIEVES it has (README.md).
//
// Each frame, for each camera:
//   true camera     = stance + head angles + hidden calibration error of that camera (roll, pitch,
//                     yaw) + torso tilt (the inertial unit's hidden residual offset + this frame's
//                     tilt-estimate error, N(0, tilt_estimate_noise_rad));
//   believed camera = stance + head angles (the robot applies no correction it does not know);
//   a feature (a point feature, or a point sampled every line_sample_step_m along a line or the
//   centre circle) within range and inside the image (margin image_margin_px) of the true camera is
//   detected with detection_probability; its pixel gets N(0, pixel_noise_px) per axis. An
//   intersection also gets the pixel of the point orientation_arm_m along its orientation (noisy too).
//   Of the line points, at most max_line_points_per_camera, spread evenly over those seen.
// The head scans: yaw = head_yaw_amplitude_rad sin(2 pi t / head_yaw_period_s), pitch fixed; with a
// ball in the world it looks at the ball for the last ball_look_share of every head_cycle_s (as a
// head control that keeps the ball in sight between scans does) when the ball lies within
// ball_look_max_yaw_rad of straight ahead. The robot knows its head angles (joint encoders), so both
// cameras share them.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "calibration/camera/pinhole_camera.h"
#include "localization/field/field_model.h"
#include "localization/field/field_pose.h"
#include "localization/percepts/ground_camera.h"
#include "localization/percepts/percept.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::percept_sim {

// What the robot does not know about itself.
struct HiddenCameraErrors {
  std::array<double, 3> top_rpy_rad{};
  std::array<double, 3> bottom_rpy_rad{};
  std::array<double, 2> torso_tilt_offset_rp_rad{};
};

struct CameraSimParameters {
  double pixel_noise_px = 1.0;
  std::array<double, 2> tilt_estimate_noise_rad{0.004, 0.006};  // roll, pitch; per frame
  double max_point_range_m = 5.0;
  double max_line_range_m = 3.5;
  double line_sample_step_m = 0.2;
  int max_line_points_per_camera = 6;
  double detection_probability = 0.9;
  double image_margin_px = 4.0;
  double orientation_arm_m = 0.25;
  std::array<double, 6> walk_leg_rad{0.0, 0.0, -0.45, 0.9, -0.45, 0.0};  // kLeftLegJointNames order
  double head_pitch_rad = 0.15;
  double head_yaw_amplitude_rad = 0.6;
  double head_yaw_period_s = 3.0;
  double head_cycle_s = 4.0;
  double ball_look_share = 0.5;
  double ball_look_max_yaw_rad = 1.8;
};

struct CameraView {
  kinematics::CameraId id = kinematics::CameraId::kTop;
  percepts::GroundCamera believed;
  std::vector<percepts::PixelFeature> features;
  // The pixel of the ground point under the ball's centre (what a ball detector gives, the ball's
  // radius taken off along the ray), when this camera saw the ball.
  std::optional<Eigen::Vector2d> ball_uv_px;
};

class CameraSimulator {
 public:
  // `cameras` needs "top" and "bottom" (camera::load_default_cameras()). Throws std::invalid_argument
  // for a missing camera or a parameter out of range (probability outside [0, 1], negative noise).
  CameraSimulator(const field::FieldModel& field, const kinematics::NaoModel& model,
                  const std::map<std::string, camera::CameraIntrinsics>& cameras,
                  const CameraSimParameters& parameters, const HiddenCameraErrors& hidden,
                  std::uint64_t seed);

  // The views of both cameras from the true pose at time t_s; with a ball at ball_m (field frame),
  // within max_point_range_m and inside an image, detected with detection_probability. The ball's
  // draws come from a stream of their own: a world with a ball sees the same field features.
  std::vector<CameraView> views(const field::FieldPose& truth, double t_s,
                                const std::optional<Eigen::Vector2d>& ball_m = std::nullopt);

  const CameraSimParameters& parameters() const { return parameters_; }

 private:
  std::array<double, 2> head_angles_rad(const field::FieldPose& truth, double t_s,
                                        const std::optional<Eigen::Vector2d>& ball_m) const;
  CameraView view(kinematics::CameraId id, const field::FieldPose& truth,
                  const std::array<double, 2>& head_rad, const std::array<double, 2>& tilt_rad,
                  const std::optional<Eigen::Vector2d>& ball_m);
  bool noisy_pixel(const percepts::GroundCamera& truth_camera, const Eigen::Vector2d& ground_m,
                   Eigen::Vector2d* uv_px, std::mt19937_64& rng, std::normal_distribution<double>& normal);
  void see_ball(const percepts::GroundCamera& truth_camera, const Eigen::Vector2d& ball_robot_m,
                CameraView* v);

  const field::FieldModel& field_;
  const kinematics::NaoModel& model_;
  std::map<kinematics::CameraId, camera::CameraIntrinsics> intrinsics_;
  CameraSimParameters parameters_;
  HiddenCameraErrors hidden_;
  std::vector<Eigen::Vector2d> line_points_m_;  // field frame
  std::mt19937_64 rng_;
  std::mt19937_64 ball_rng_;
  std::normal_distribution<double> ball_normal_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace naoloop::percept_sim
