// Defaults in one place: the code's defaults are the values of the shipped config/ files, so a file
// that leaves a field out gets what the shipped file says.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/camera/checkerboard.h"
#include "calibration/core/settings.h"
#include "calibration/pose_planning/pose_planner.h"
#include "calibration/vision/detector.h"
#include "calibration/vision/renderer.h"
#include "platform/util/config_dir.h"

namespace naoloop {
namespace {

// Equal up to the rounding of a unit conversion (deg * (pi / 180) against (deg * pi) / 180).
#define EXPECT_SAME(code, file) EXPECT_NEAR(code, file, 1e-12 * (1.0 + std::abs(file))) << #code

void expect_same(const std::vector<double>& code, const std::vector<double>& file, const char* what) {
  ASSERT_EQ(code.size(), file.size()) << what;
  for (std::size_t i = 0; i < code.size(); ++i) EXPECT_SAME(code[i], file[i]) << what << "[" << i << "]";
}

void expect_same(const vision::Range& code, const vision::Range& file, const char* what) {
  EXPECT_SAME(code.min, file.min) << what;
  EXPECT_SAME(code.max, file.max) << what;
}

void expect_same(const camera::Rgb& code, const camera::Rgb& file, const char* what) {
  EXPECT_EQ(code.r, file.r) << what;
  EXPECT_EQ(code.g, file.g) << what;
  EXPECT_EQ(code.b, file.b) << what;
}

TEST(ShippedDefaults, CalibrationSettingsAreDefaultYaml) {
  const auto code = calibration::CalibrationSettings::defaults();
  const auto file = calibration::load_settings(util::config_path("calibration/default.yaml"));
  EXPECT_EQ(code.enabled, file.enabled);
  EXPECT_EQ(code.corner_residual, file.corner_residual);
  EXPECT_EQ(code.closed_loop_residual, file.closed_loop_residual);
  EXPECT_EQ(code.inertial_residual, file.inertial_residual);
  EXPECT_SAME(code.corner_sigma_px, file.corner_sigma_px);
  EXPECT_SAME(code.ground_sigma_m, file.ground_sigma_m);
  EXPECT_SAME(code.loop_position_sigma_m, file.loop_position_sigma_m);
  EXPECT_SAME(code.loop_rotation_sigma_rad, file.loop_rotation_sigma_rad);
  EXPECT_SAME(code.inertial_sigma_rad, file.inertial_sigma_rad);
  EXPECT_SAME(code.huber_threshold_sigmas, file.huber_threshold_sigmas);
  EXPECT_SAME(code.joint_sigma_rad, file.joint_sigma_rad);
  EXPECT_SAME(code.outlier_sigmas, file.outlier_sigmas);
  EXPECT_TRUE(code.feet.left_sole_in_feet.translation.isApprox(file.feet.left_sole_in_feet.translation));
  EXPECT_TRUE(code.feet.right_sole_in_feet.translation.isApprox(file.feet.right_sole_in_feet.translation));
  EXPECT_EQ(code.diff, file.diff);
  EXPECT_EQ(code.max_iterations, file.max_iterations);
  EXPECT_SAME(code.function_tolerance, file.function_tolerance);
  EXPECT_SAME(code.gradient_tolerance, file.gradient_tolerance);
  EXPECT_SAME(code.parameter_tolerance, file.parameter_tolerance);
  EXPECT_SAME(code.numeric_relative_step, file.numeric_relative_step);
  ASSERT_EQ(code.stages.size(), file.stages.size());
  for (std::size_t i = 0; i < code.stages.size(); ++i) {
    EXPECT_EQ(code.stages[i].name, file.stages[i].name);
    EXPECT_EQ(code.stages[i].legs, file.stages[i].legs);
    EXPECT_EQ(code.stages[i].head, file.stages[i].head);
    EXPECT_EQ(code.stages[i].cameras, file.stages[i].cameras);
    EXPECT_EQ(code.stages[i].imu, file.stages[i].imu);
  }
  EXPECT_EQ(code.max_starts, file.max_starts);
  EXPECT_SAME(code.start_range_rad, file.start_range_rad);
  EXPECT_EQ(code.start_seed, file.start_seed);
  EXPECT_EQ(code.min_corners_per_sample, file.min_corners_per_sample);
  EXPECT_SAME(code.max_rms_px, file.max_rms_px);
  EXPECT_SAME(code.max_loop_position_m, file.max_loop_position_m);
  EXPECT_SAME(code.max_condition_number, file.max_condition_number);
  EXPECT_SAME(code.max_std_rad, file.max_std_rad);
  EXPECT_SAME(code.max_ground_std_1m_m, file.max_ground_std_1m_m);
  EXPECT_SAME(code.max_ground_std_3m_m, file.max_ground_std_3m_m);
  EXPECT_SAME(code.max_torso_std_rad, file.max_torso_std_rad);
}

void expect_same(const pose_planning::StanceOffset& code, const pose_planning::StanceOffset& file,
                 const char* what) {
  EXPECT_SAME(code.torso_roll_rad, file.torso_roll_rad) << what;
  EXPECT_SAME(code.torso_pitch_rad, file.torso_pitch_rad) << what;
  EXPECT_SAME(code.hip_height_m, file.hip_height_m) << what;
  EXPECT_SAME(code.head_yaw_rad, file.head_yaw_rad) << what;
  EXPECT_SAME(code.head_pitch_rad, file.head_pitch_rad) << what;
}

TEST(ShippedDefaults, PlannerSettingsArePlannerYaml) {
  const auto code = pose_planning::PlannerSettings::defaults();
  const auto file = pose_planning::load_planner_settings(pose_planning::default_planner_settings_file());
  expect_same(code.torso_roll_rad, file.torso_roll_rad, "torso_roll");
  expect_same(code.torso_pitch_rad, file.torso_pitch_rad, "torso_pitch");
  expect_same(code.hip_height_m, file.hip_height_m, "hip_height");
  EXPECT_EQ(code.cameras, file.cameras);
  expect_same(code.head_yaw_offset_rad, file.head_yaw_offset_rad, "head_yaw_offsets");
  expect_same(code.head_pitch_offset_rad, file.head_pitch_offset_rad, "head_pitch_offsets");
  EXPECT_SAME(code.margin_px, file.margin_px);
  EXPECT_SAME(code.working.torso_roll_rad, file.working.torso_roll_rad);
  EXPECT_SAME(code.working.torso_pitch_rad, file.working.torso_pitch_rad);
  EXPECT_SAME(code.working.hip_height_m, file.working.hip_height_m);
  EXPECT_SAME(code.working.head_yaw_rad, file.working.head_yaw_rad);
  EXPECT_SAME(code.working.head_pitch_rad, file.working.head_pitch_rad);
  expect_same(code.distance_scale, file.distance_scale, "distance_scale");
  EXPECT_SAME(code.proximity_weight, file.proximity_weight);
  expect_same(code.approach_offset, file.approach_offset, "approach.offset");
  EXPECT_EQ(code.require_fixed_approach, file.require_fixed_approach);
  EXPECT_SAME(code.min_approach_move_rad, file.min_approach_move_rad);
  EXPECT_EQ(code.criterion, file.criterion);
  EXPECT_EQ(code.max_poses, file.max_poses);
  EXPECT_SAME(code.prior_std_rad, file.prior_std_rad);
  EXPECT_SAME(code.joint_noise_rad, file.joint_noise_rad);
  EXPECT_SAME(code.rank_tolerance, file.rank_tolerance);
  EXPECT_EQ(code.max_exchange_passes, file.max_exchange_passes);
  expect_same(code.task_distances_m, file.task_distances_m, "task_distances");
  EXPECT_SAME(code.max_condition_number, file.max_condition_number);
  expect_same(code.max_ground_bound_m, file.max_ground_bound_m, "max_ground_bound");
  EXPECT_SAME(code.max_torso_bound_rad, file.max_torso_bound_rad);
  EXPECT_SAME(code.verdict_std_margin, file.verdict_std_margin);
}

TEST(ShippedDefaults, RenderSettingsAreRenderYaml) {
  const vision::RenderSettings code;
  const auto file = vision::load_render_settings(vision::default_render_settings_path());
  expect_same(code.background, file.background, "background");
  EXPECT_SAME(code.carpet_radius_m, file.carpet_radius_m);
  expect_same(code.exposure, file.exposure, "exposure");
  EXPECT_SAME(code.white_balance_jitter, file.white_balance_jitter);
  expect_same(code.saturation, file.saturation, "saturation");
  expect_same(code.illumination_gradient, file.illumination_gradient, "illumination_gradient");
  expect_same(code.vignetting, file.vignetting, "vignetting");
  expect_same(code.blur_sigma_px, file.blur_sigma_px, "blur_sigma_px");
  expect_same(code.read_noise_dn, file.read_noise_dn, "read_noise_dn");
  EXPECT_SAME(code.shot_noise_dn2_per_dn, file.shot_noise_dn2_per_dn);
  EXPECT_SAME(code.gamma, file.gamma);
  EXPECT_EQ(code.yuv422, file.yuv422);
  EXPECT_SAME(code.random_occluder_probability, file.random_occluder_probability);
}

TEST(ShippedDefaults, DetectorSettingsAreDetectorYaml) {
  const vision::DetectorSettings code;
  const auto file = vision::load_detector_settings(vision::default_detector_settings_path());
  EXPECT_EQ(code.try_luminance, file.try_luminance);
  EXPECT_SAME(code.min_contrast, file.min_contrast);
  EXPECT_SAME(code.min_snr, file.min_snr);
  EXPECT_SAME(code.max_misfit, file.max_misfit);
  EXPECT_SAME(code.misfit_ratio, file.misfit_ratio);
  EXPECT_SAME(code.max_misfit_cap, file.max_misfit_cap);
  EXPECT_SAME(code.max_misfit_noise, file.max_misfit_noise);
  EXPECT_SAME(code.min_contrast_ratio, file.min_contrast_ratio);
  EXPECT_SAME(code.max_grid_error, file.max_grid_error);
  EXPECT_SAME(code.orientation_margin, file.orientation_margin);
  EXPECT_SAME(code.refine_blur_px, file.refine_blur_px);
  EXPECT_EQ(code.max_candidates, file.max_candidates);
  EXPECT_EQ(code.max_seeds, file.max_seeds);
}

TEST(ShippedDefaults, BoardIsDefaultBoardYaml) {
  const camera::Checkerboard code;
  const camera::Checkerboard file = camera::load_default_checkerboard();
  EXPECT_EQ(code.squares_x, file.squares_x);
  EXPECT_EQ(code.squares_y, file.squares_y);
  EXPECT_SAME(code.square_size_m, file.square_size_m);
  EXPECT_TRUE(code.center_in_feet_m.isApprox(file.center_in_feet_m));
  EXPECT_SAME(code.yaw_rad, file.yaw_rad);
  expect_same(code.colour_a, file.colour_a, "colour_a");
  expect_same(code.colour_b, file.colour_b, "colour_b");
  expect_same(code.carpet, file.carpet, "carpet");
}

}  // namespace
}  // namespace naoloop
