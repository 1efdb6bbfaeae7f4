#include "localization/percept_sim/camera_sim.h"

#include <cmath>
#include <stdexcept>

namespace naoloop::percept_sim {
namespace {

using kinematics::CameraId;

void check(const CameraSimParameters& p) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("camera simulation: " + what);
  };
  if (!(p.pixel_noise_px >= 0.0)) fail("pixel_noise_px must be >= 0");
  if (!(p.tilt_estimate_noise_rad[0] >= 0.0 && p.tilt_estimate_noise_rad[1] >= 0.0)) {
    fail("tilt_estimate_noise_rad must be >= 0");
  }
  if (!(p.detection_probability >= 0.0 && p.detection_probability <= 1.0)) {
    fail("detection_probability must be in [0, 1]");
  }
  if (!(p.line_sample_step_m > 0.01)) fail("line_sample_step_m must be above 0.01 m");
  if (!(p.max_point_range_m > 0.0 && p.max_line_range_m > 0.0)) fail("ranges must be positive");
  if (p.max_line_points_per_camera < 0) fail("max_line_points_per_camera must be >= 0");
  if (!(p.head_cycle_s > 0.0) || !(p.ball_look_share >= 0.0 && p.ball_look_share <= 1.0)) {
    fail("head_cycle_s must be positive and ball_look_share in [0, 1]");
  }
}

std::vector<Eigen::Vector2d> sample_lines(const field::FieldModel& field, double step_m) {
  std::vector<Eigen::Vector2d> points;
  for (const field::LineSegment& s : field.segments()) {
    const int n = std::max(1, static_cast<int>(std::floor(s.length_m() / step_m)));
    for (int i = 0; i <= n; ++i) points.push_back(s.start_m + (s.end_m - s.start_m) * (double(i) / n));
  }
  const double r = field.centre_circle_radius_m();
  const int n = std::max(8, static_cast<int>(std::ceil(2 * field::kPi * r / step_m)));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * field::kPi * i / n;
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

}  // namespace

CameraSimulator::CameraSimulator(const field::FieldModel& field, const kinematics::NaoModel& model,
                                 const std::map<std::string, camera::CameraIntrinsics>& cameras,
                                 const CameraSimParameters& parameters, const HiddenCameraErrors& hidden,
                                 std::uint64_t seed)
    : field_(field),
      model_(model),
      parameters_(parameters),
      hidden_(hidden),
      rng_(seed),
      ball_rng_(seed * 6151 + 17) {
  check(parameters);
  for (const CameraId id : {CameraId::kTop, CameraId::kBottom}) {
    const auto it = cameras.find(kinematics::camera_name(id));
    if (it == cameras.end()) {
      throw std::invalid_argument(std::string("camera simulation: no ") + kinematics::camera_name(id) +
                                  " camera");
    }
    intrinsics_[id] = it->second;
  }
  line_points_m_ = sample_lines(field, parameters.line_sample_step_m);
}

std::vector<CameraView> CameraSimulator::views(const field::FieldPose& truth, double t_s,
                                               const std::optional<Eigen::Vector2d>& ball_m) {
  const std::array<double, 2> head = head_angles_rad(truth, t_s, ball_m);
  // The torso-tilt estimate's error of this frame: one body, both cameras.
  const std::array<double, 2> tilt{
      hidden_.torso_tilt_offset_rp_rad[0] + parameters_.tilt_estimate_noise_rad[0] * normal_(rng_),
      hidden_.torso_tilt_offset_rp_rad[1] + parameters_.tilt_estimate_noise_rad[1] * normal_(rng_)};
  return {view(CameraId::kTop, truth, head, tilt, ball_m),
          view(CameraId::kBottom, truth, head, tilt, ball_m)};
}

std::array<double, 2> CameraSimulator::head_angles_rad(const field::FieldPose& truth, double t_s,
                                                       const std::optional<Eigen::Vector2d>& ball_m) const {
  const CameraSimParameters& p = parameters_;
  const double phase = std::fmod(t_s, p.head_cycle_s) / p.head_cycle_s;
  if (ball_m && phase >= 1.0 - p.ball_look_share) {
    const Eigen::Vector2d b = truth.to_robot(*ball_m);
    const double bearing = std::atan2(b.y(), b.x());
    if (std::abs(bearing) <= p.ball_look_max_yaw_rad) return {bearing, p.head_pitch_rad};
  }
  return {p.head_yaw_amplitude_rad * std::sin(2 * field::kPi * t_s / p.head_yaw_period_s), p.head_pitch_rad};
}

bool CameraSimulator::noisy_pixel(const percepts::GroundCamera& truth_camera, const Eigen::Vector2d& ground_m,
                                  Eigen::Vector2d* uv_px, std::mt19937_64& rng,
                                  std::normal_distribution<double>& normal) {
  const std::optional<Eigen::Vector2d> uv = truth_camera.pixel_of_ground(ground_m);
  if (!uv || !truth_camera.intrinsics.inside_image(*uv, parameters_.image_margin_px)) return false;
  *uv_px = *uv + parameters_.pixel_noise_px * Eigen::Vector2d(normal(rng), normal(rng));
  return truth_camera.intrinsics.inside_image(*uv_px);
}

CameraView CameraSimulator::view(CameraId id, const field::FieldPose& truth,
                                 const std::array<double, 2>& head_rad, const std::array<double, 2>& tilt_rad,
                                 const std::optional<Eigen::Vector2d>& ball_m) {
  const std::array<double, 3>& error = id == CameraId::kTop ? hidden_.top_rpy_rad : hidden_.bottom_rpy_rad;
  const std::array<double, 3> no_correction{};
  const std::array<double, 2> no_tilt{};
  percepts::GroundCamera true_camera;
  true_camera.intrinsics = intrinsics_.at(id);
  true_camera.robot_from_optical = percepts::robot_from_optical_in_stance(
      model_, id, parameters_.walk_leg_rad.data(), head_rad.data(), error.data(), tilt_rad.data());
  CameraView v;
  v.id = id;
  v.believed.intrinsics = true_camera.intrinsics;
  v.believed.robot_from_optical = percepts::robot_from_optical_in_stance(
      model_, id, parameters_.walk_leg_rad.data(), head_rad.data(), no_correction.data(), no_tilt.data());

  for (const field::FieldPoint& p : field_.points()) {
    const Eigen::Vector2d robot_m = truth.to_robot(p.position_m);
    if (robot_m.norm() > parameters_.max_point_range_m) continue;
    percepts::PixelFeature f;
    f.type = p.type;
    if (!noisy_pixel(true_camera, robot_m, &f.uv_px, rng_, normal_)) continue;
    if (field::has_orientation(p.type)) {
      const Eigen::Vector2d arm =
          p.position_m + parameters_.orientation_arm_m *
                             Eigen::Vector2d(std::cos(p.orientation_rad), std::sin(p.orientation_rad));
      if (!noisy_pixel(true_camera, truth.to_robot(arm), &f.direction_uv_px, rng_, normal_)) continue;
    }
    if (uniform_(rng_) >= parameters_.detection_probability) continue;
    v.features.push_back(f);
  }

  std::vector<Eigen::Vector2d> seen;
  for (const Eigen::Vector2d& q : line_points_m_) {
    const Eigen::Vector2d robot_m = truth.to_robot(q);
    if (robot_m.norm() > parameters_.max_line_range_m) continue;
    Eigen::Vector2d uv;
    if (!noisy_pixel(true_camera, robot_m, &uv, rng_, normal_)) continue;
    if (uniform_(rng_) >= parameters_.detection_probability) continue;
    seen.push_back(uv);
  }
  const std::size_t keep = std::min<std::size_t>(seen.size(), parameters_.max_line_points_per_camera);
  for (std::size_t i = 0; i < keep; ++i) {
    percepts::PixelFeature f;
    f.type = field::FeatureType::kLine;
    f.uv_px = seen[i * seen.size() / keep];
    v.features.push_back(f);
  }
  if (ball_m) see_ball(true_camera, truth.to_robot(*ball_m), &v);
  return v;
}

void CameraSimulator::see_ball(const percepts::GroundCamera& truth_camera,
                               const Eigen::Vector2d& ball_robot_m, CameraView* v) {
  if (ball_robot_m.norm() > parameters_.max_point_range_m) return;
  Eigen::Vector2d uv;
  if (!noisy_pixel(truth_camera, ball_robot_m, &uv, ball_rng_, ball_normal_)) return;
  if (uniform_(ball_rng_) >= parameters_.detection_probability) return;
  v->ball_uv_px = uv;
}

}  // namespace naoloop::percept_sim
