#include "localization/feature_bench/feature_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "localization/field_features/field_feature_detector.h"
#include "localization/field_render/field_renderer.h"
#include "localization/percepts/covariance_model.h"
#include "localization/percepts/ground_camera.h"

namespace naoloop::feature_bench {
namespace {

using kinematics::CameraId;
using Clock = std::chrono::steady_clock;

constexpr std::array<double, 6> kWalkLegRad{0.0, 0.0, -0.45, 0.9, -0.45, 0.0};  // kLeftLegJointNames order
constexpr double kOneDegree_rad = 0.017453292519943295;
// What a calibrated robot's offsets say of themselves (a calibration's typical standard deviations).
constexpr double kCalibratedStddev_rad = 0.003;

struct Condition {
  std::string name;
  vision::SensorSettings sensor;
  double pitch_error_rad = 0.0;
  bool calibrated = true;
};

std::vector<Condition> conditions() {
  Condition nominal{"nominal", vision::SensorSettings{}, 0.0, true};
  Condition hard{"hard_image", vision::SensorSettings{}, 0.0, true};
  hard.sensor.blur_sigma_px = {0.8, 1.6};
  hard.sensor.read_noise_dn = {2.5, 5.0};
  hard.sensor.exposure = {0.55, 1.5};
  hard.sensor.white_balance_jitter = 0.15;
  hard.sensor.illumination_gradient = {0.0, 0.3};
  hard.sensor.vignetting = {0.0, 0.45};
  Condition pitch{"pitch_error_1deg", vision::SensorSettings{}, kOneDegree_rad, false};
  return {nominal, hard, pitch};
}

struct View {
  field::FieldPose pose;
  std::array<double, 2> head_rad{};
  field_render::FieldScene scene;
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

View draw_view(std::mt19937_64& rng, const field::FieldModel& field) {
  const field::FieldDimensions& d = field.dimensions();
  const double hx = d.half_length_m() + 0.5 * d.border_strip_m,
               hy = d.half_width_m() + 0.5 * d.border_strip_m;
  View v;
  v.pose = {uniform(rng, -hx, hx), uniform(rng, -hy, hy), uniform(rng, -field::kPi, field::kPi)};
  v.head_rad = {uniform(rng, -1.0, 1.0), uniform(rng, -0.05, 0.45)};
  const bool ball = uniform(rng, 0.0, 1.0) < 0.8;
  const double ball_range = uniform(rng, 0.3, 3.0), ball_bearing = v.head_rad[0] + uniform(rng, -0.5, 0.5);
  const Eigen::Vector2d ball_m =
      v.pose.to_field(ball_range * Eigen::Vector2d(std::cos(ball_bearing), std::sin(ball_bearing)));
  if (ball && field.on_carpet(ball_m)) v.scene.ball_m = ball_m;
  const int robots = static_cast<int>(uniform(rng, 0.0, 4.0));
  for (int k = 0; k < robots; ++k) {
    const double range = uniform(rng, 0.6, 4.0), bearing = uniform(rng, -field::kPi, field::kPi);
    v.scene.robots.push_back(
        {v.pose.to_field(range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing))), 0.12, 0.57});
  }
  return v;
}

percepts::CalibrationUncertainty calibrated_uncertainty() {
  const double s = kCalibratedStddev_rad;
  return {{s, s, s}, {s, s, s}, {s, s}};
}

struct Rig {
  const field::FieldModel& field;
  const kinematics::NaoModel& nao;
  std::map<CameraId, std::unique_ptr<field_render::FieldRenderer>> renderers;
  field_features::FieldFeatureDetector detector;
  FeatureJudge judge;
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void run_frame(const Rig& rig, const FeatureBenchConfig& config, const View& view, CameraId id,
               const Condition& c, std::uint64_t seed, ConditionFigures* figures) {
  const std::array<double, 3> error{0.0, c.pitch_error_rad, 0.0}, none{};
  const std::array<double, 2> no_tilt{};
  const field_render::FieldRenderer& renderer = *rig.renderers.at(id);
  percepts::GroundCamera believed;
  believed.intrinsics = renderer.camera();
  believed.robot_from_optical = percepts::robot_from_optical_in_stance(
      rig.nao, id, kWalkLegRad.data(), view.head_rad.data(), none.data(), no_tilt.data());
  const kinematics::Transformd robot_from_true = percepts::robot_from_optical_in_stance(
      rig.nao, id, kWalkLegRad.data(), view.head_rad.data(), error.data(), no_tilt.data());
  field_render::FieldRenderSettings settings;
  static_cast<vision::SensorSettings&>(settings) = c.sensor;
  settings.samples_per_axis = config.samples_per_axis;
  settings.truth.line_step_m = 0.1;
  const auto r0 = Clock::now();
  const field_render::FieldFrame frame = renderer.render(
      field_render::field_from_robot(view.pose) * robot_from_true, view.scene, settings, seed);
  figures->render_ms.push_back(ms_since(r0));
  const percepts::CalibrationAwareModel model(
      config.models.calibration_aware,
      c.calibrated ? calibrated_uncertainty() : config.models.calibration_aware.uncalibrated);
  const auto d0 = Clock::now();
  const field_features::FeatureDetection detection = rig.detector.detect(frame.bgr, believed, id, model);
  figures->detect_ms.push_back(ms_since(d0));
  rig.judge.add_frame(frame.truth, detection, view.pose, &figures->judge);
}

}  // namespace

FeatureBenchConfig quick_config() {
  FeatureBenchConfig c;
  c.seeds = 1;
  c.views_per_seed = 6;
  c.samples_per_axis = 1;
  return c;
}

FeatureBenchResult run_feature_benchmark(const FeatureBenchConfig& config, const field::FieldModel& field,
                                         const kinematics::NaoModel& nao,
                                         const std::map<std::string, camera::CameraIntrinsics>& cameras) {
  const auto t0 = Clock::now();
  field_features::DetectorSettings detector_settings = config.detector;
  detector_settings.orientation_stddev_rad = config.models.intersection_orientation_stddev_rad;
  Rig rig{field,
          nao,
          {},
          field_features::FieldFeatureDetector(field, detector_settings),
          FeatureJudge(field, config.judge)};
  for (const CameraId id : {CameraId::kTop, CameraId::kBottom}) {
    rig.renderers[id] = std::make_unique<field_render::FieldRenderer>(
        field, cameras.at(kinematics::camera_name(id)), config.samples_per_axis);
  }
  FeatureBenchResult result;
  result.config = config;
  const std::vector<Condition> all = conditions();
  for (const Condition& c : all) result.conditions.push_back(c.name);
  for (int seed = 1; seed <= config.seeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    for (int k = 0; k < config.views_per_seed; ++k) {
      const View view = draw_view(rng, field);
      for (const CameraId id : {CameraId::kTop, CameraId::kBottom}) {
        for (std::size_t ci = 0; ci < all.size(); ++ci) {
          const std::uint64_t frame_seed =
              (static_cast<std::uint64_t>(seed) * 100003u + k) * 8u + (id == CameraId::kTop ? 0u : 4u) + ci;
          run_frame(rig, config, view, id, all[ci], frame_seed, &result.figures[all[ci].name]);
        }
      }
    }
  }
  result.run_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

namespace {

nlohmann::json type_json(const TypeFigures& f, int frames) {
  nlohmann::json j;
  j["truths"] = f.truths;
  j["detected"] = f.detected;
  j["detection_rate"] = f.truths > 0 ? static_cast<double>(f.detected) / f.truths : 0.0;
  j["detections"] = f.detections;
  j["false_positives"] = f.false_positives;
  j["false_positives_per_frame"] = frames > 0 ? static_cast<double>(f.false_positives) / frames : 0.0;
  j["error_median_m"] = percentile(f.errors_m, 0.5);
  j["error_p95_m"] = percentile(f.errors_m, 0.95);
  double nees = 0.0;
  for (const double n : f.nees) nees += n;
  j["nees_mean"] = f.nees.empty() ? 0.0 : nees / static_cast<double>(f.nees.size());
  return j;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

nlohmann::json feature_bench_json(const FeatureBenchResult& r) {
  nlohmann::json j;
  for (const std::string& name : r.conditions) {
    const ConditionFigures& c = r.figures.at(name);
    nlohmann::json cj;
    for (int t = 0; t < kJudgedTypes; ++t) {
      cj["types"][judged_type_name(t)] =
          type_json(c.judge.types[static_cast<std::size_t>(t)], c.judge.frames);
    }
    cj["frames"] = c.judge.frames;
    cj["detect_ms_mean"] = mean(c.detect_ms);
    cj["detect_ms_p95"] = percentile(c.detect_ms, 0.95);
    cj["render_ms_mean"] = mean(c.render_ms);
    j["conditions"][name] = cj;
  }
  j["config"] = {{"seeds", r.config.seeds},
                 {"views_per_seed", r.config.views_per_seed},
                 {"samples_per_axis", r.config.samples_per_axis},
                 {"match_radius_m", r.config.judge.match_radius_m},
                 {"max_point_range_m", r.config.judge.max_point_range_m},
                 {"line_tolerance_m", r.config.judge.line_tolerance_m}};
  j["run_time_s"] = r.run_time_s;
  j["notes"] = "times are this machine's wall time of the detector on one 640x480 frame (one core)";
  return j;
}

void print_feature_bench(std::ostream& out, const FeatureBenchResult& r) {
  char line[256];
  for (const std::string& name : r.conditions) {
    const ConditionFigures& c = r.figures.at(name);
    std::snprintf(line, sizeof line,
                  "%s: %d frames, detector %.2f ms/frame (p95 %.2f), render %.0f ms/frame\n", name.c_str(),
                  c.judge.frames, mean(c.detect_ms), percentile(c.detect_ms, 0.95), mean(c.render_ms));
    out << line;
    out << "  type            truths  rate   FP/frame  err median  err p95   NEES\n";
    for (int t = 0; t < kJudgedTypes; ++t) {
      const TypeFigures& f = c.judge.types[static_cast<std::size_t>(t)];
      const nlohmann::json j = type_json(f, c.judge.frames);
      std::snprintf(line, sizeof line, "  %-14s %7d  %5.2f  %8.3f  %8.3f m  %7.3f m  %5.2f\n",
                    judged_type_name(t).c_str(), f.truths, j["detection_rate"].get<double>(),
                    j["false_positives_per_frame"].get<double>(), j["error_median_m"].get<double>(),
                    j["error_p95_m"].get<double>(), j["nees_mean"].get<double>());
      out << line;
    }
  }
}

}  // namespace naoloop::feature_bench
