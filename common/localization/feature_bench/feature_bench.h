// The field feature benchmark (`naoloop bench-features`): the detector on rendered images of many
// camera poses over the field, judged against the renderer's truth (feature_judge.h).
//
// Each seed draws views_per_seed robot poses uniformly over the carpet (any heading), head angles
// (yaw in [-1, 1] rad, pitch in [-0.05, 0.45] rad), the ball (with probability 0.8, 0.3 to 3 m ahead
// of the gaze) and 0 to 3 other robots (0.6 to 4 m away); both cameras of each view are rendered
// and detected, through the NAO's kinematic chain in its walking stance, for every condition:
//   nominal           the camera sensor's default ranges (sensor_model.h), the camera as believed
//   hard_image        more blur (0.8..1.6 px), noise (2.5..5 DN), exposure (0.55..1.5), white
//                     balance (15 %), illumination gradient and vignetting, the camera as believed
//   pitch_error_1deg  nominal images of a camera whose pitch is 1 deg off what the robot believes
//                     (the covariance model then the uncalibrated robot's)
// Figures per condition and type: detection rate, false positives per frame, ground error median
// and p95, NEES mean; the detector's wall time per 640x480 frame (mean, p95; this machine's, never
// part of a verdict). Deterministic for the seeds except the times.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "calibration/camera/pinhole_camera.h"
#include "localization/feature_bench/feature_judge.h"
#include "localization/field_features/detector_settings.h"
#include "localization/percepts/percept_models_file.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::feature_bench {

struct FeatureBenchConfig {
  int seeds = 3;
  int views_per_seed = 30;
  int samples_per_axis = 2;  // the renderer's anti-aliasing
  JudgeSettings judge;
  field_features::DetectorSettings detector;
  percepts::PerceptModels models;
};

// --quick: one seed of 6 views, no anti-aliasing (the same keys).
FeatureBenchConfig quick_config();

struct ConditionFigures {
  JudgeFigures judge;
  std::vector<double> detect_ms;
  std::vector<double> render_ms;
};

struct FeatureBenchResult {
  FeatureBenchConfig config;
  std::vector<std::string> conditions;  // in order
  std::map<std::string, ConditionFigures> figures;
  double run_time_s = 0.0;
};

FeatureBenchResult run_feature_benchmark(const FeatureBenchConfig& config, const field::FieldModel& field,
                                         const kinematics::NaoModel& nao,
                                         const std::map<std::string, camera::CameraIntrinsics>& cameras);

// {"conditions": {name: {"types": {type: {"truths", "detected", "detection_rate", "detections",
// "false_positives", "false_positives_per_frame", "error_median_m", "error_p95_m", "nees_mean"}},
// "frames", "detect_ms_mean", "detect_ms_p95", "render_ms_mean"}}, "config": ..., "notes": ...}.
nlohmann::json feature_bench_json(const FeatureBenchResult& result);
void print_feature_bench(std::ostream& out, const FeatureBenchResult& result);

}  // namespace naoloop::feature_bench
