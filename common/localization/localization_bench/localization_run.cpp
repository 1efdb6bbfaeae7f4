#include "localization/localization_bench/localization_run.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include "localization/amcl/amcl.h"

namespace naoloop::localization_bench {
namespace {

percept_sim::HiddenCameraErrors hidden_errors(Calibration c, const WorldSettings& s, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 104729 + 3);
  std::normal_distribution<double> n(0.0, 1.0);
  percept_sim::HiddenCameraErrors h;
  for (std::size_t i = 0; i < 3; ++i) {
    h.top_rpy_rad[i] = s.calibrated_camera_stddev_rad[i] * n(rng);
    h.bottom_rpy_rad[i] = s.calibrated_camera_stddev_rad[i] * n(rng);
  }
  for (std::size_t i = 0; i < 2; ++i)
    h.torso_tilt_offset_rp_rad[i] = s.calibrated_inertial_stddev_rad[i] * n(rng);
  if (c == Calibration::kPitchError1Deg) {
    h.top_rpy_rad[1] = s.pitch_error_rad;
    h.bottom_rpy_rad[1] = s.pitch_error_rad;
  }
  return h;
}

offsets::RobotOffsets known_offsets(Calibration c, const WorldSettings& s) {
  offsets::RobotOffsets o;
  o.robot_id = "bench";
  if (c == Calibration::kPitchError1Deg) return o;  // version 0: never calibrated
  o.version = 1;
  o.camera_top_stddev_rad = s.calibrated_camera_stddev_rad;
  o.camera_bottom_stddev_rad = s.calibrated_camera_stddev_rad;
  o.inertial_stddev_rad = s.calibrated_inertial_stddev_rad;
  return o;
}

// A filter under test, either kind, through the hooks the harness drives.
class Filter {
 public:
  virtual ~Filter() = default;
  virtual void reset_to(const field::FieldPose& pose, const amcl::PoseSpread& spread) = 0;
  virtual void reset_to_penalty_reentry() = 0;
  virtual void predict(const field::FieldPose& odometry_delta) = 0;
  // `ball`: the frame's ball sighting with the teammates' ball, for a filter that can take it.
  virtual void update(const std::vector<percepts::Percept>& percepts,
                      const std::optional<amcl::BallSighting>& ball) = 0;
  virtual amcl::PoseEstimate estimate() const = 0;
  virtual int particle_count() const = 0;
  // The particles' positions, field frame (empty: the filter does not say).
  virtual std::vector<Eigen::Vector2d> particle_positions_m() const = 0;
};

class AmclFilter final : public Filter {
 public:
  AmclFilter(const field::FieldModel& field, const amcl::AmclParameters& p, std::uint64_t seed)
      : amcl_(field, p, seed) {}
  void reset_to(const field::FieldPose& pose, const amcl::PoseSpread& spread) override {
    amcl_.reset_to({pose}, spread);
  }
  void reset_to_penalty_reentry() override { amcl_.reset_to_penalty_reentry(); }
  void predict(const field::FieldPose& delta) override { amcl_.predict(delta); }
  void update(const std::vector<percepts::Percept>& percepts,
              const std::optional<amcl::BallSighting>& ball) override {
    amcl_.update(percepts, ball);
  }
  amcl::PoseEstimate estimate() const override { return amcl_.estimate(); }
  int particle_count() const override { return static_cast<int>(amcl_.particles().size()); }
  std::vector<Eigen::Vector2d> particle_positions_m() const override {
    std::vector<Eigen::Vector2d> out;
    out.reserve(amcl_.particles().size());
    for (const amcl::Particle& p : amcl_.particles()) out.push_back(p.pose.position_m());
    return out;
  }

 private:
  amcl::Amcl amcl_;
};

class MrptFilter final : public Filter {
 public:
  MrptFilter(const field::FieldModel& field, const mrpt_mcl::MrptMclParameters& p, std::uint64_t seed)
      : mcl_(field, p, seed) {}
  void reset_to(const field::FieldPose& pose, const amcl::PoseSpread& spread) override {
    mcl_.reset_to({pose}, spread);
  }
  void reset_to_penalty_reentry() override { mcl_.reset_to_penalty_reentry(); }
  void predict(const field::FieldPose& delta) override { mcl_.predict(delta); }
  // MRPT's localizer has no observation model for a ball against a teammates' ball (mrpt_mcl.h).
  void update(const std::vector<percepts::Percept>& percepts,
              const std::optional<amcl::BallSighting>& /*ball*/) override {
    mcl_.update(percepts);
  }
  amcl::PoseEstimate estimate() const override { return mcl_.estimate(); }
  int particle_count() const override { return mcl_.particle_count(); }
  std::vector<Eigen::Vector2d> particle_positions_m() const override { return {}; }

 private:
  mrpt_mcl::MrptMcl mcl_;
};

// True at the frame (of step dt_s) nearest each of kCloudSecondsAfterKidnap after the last kidnap.
bool shows_cloud(double t_s, double last_kidnap_s, double dt_s) {
  for (const double after_s : kCloudSecondsAfterKidnap) {
    if (std::abs(t_s - last_kidnap_s - after_s) < 0.5 * dt_s) return true;
  }
  return false;
}

std::unique_ptr<Filter> make_filter(const MethodSpec& method, const field::FieldModel& field,
                                    std::uint64_t seed) {
  if (method.filter == FilterKind::kMrpt) return std::make_unique<MrptFilter>(field, method.mrpt, seed);
  return std::make_unique<AmclFilter>(field, method.amcl, seed);
}

std::unique_ptr<percepts::GroundCovarianceModel> covariance_model(const MethodSpec& method,
                                                                  const World& world,
                                                                  const WorldSettings& settings) {
  if (method.calibration_aware) {
    return std::make_unique<percepts::CalibrationAwareModel>(
        settings.aware, percepts::uncertainty_of(world.offsets, settings.aware.uncalibrated));
  }
  return std::make_unique<percepts::FixedCovarianceModel>(settings.fixed);
}

MethodSpec method(const std::string& name, bool calibration_aware, FilterKind filter) {
  MethodSpec m;
  m.name = name;
  m.calibration_aware = calibration_aware;
  m.learns_calibration_residual = calibration_aware;
  m.filter = filter;
  return m;
}

}  // namespace

const char* calibration_name(Calibration c) {
  return c == Calibration::kCalibrated ? "calibrated" : "pitch_error_1deg";
}

std::vector<MethodSpec> benchmark_methods() {
  const MethodSpec aware = method("amcl", true, FilterKind::kAmcl);
  const MethodSpec fixed = method("fixed_covariance", false, FilterKind::kAmcl);
  const MethodSpec baseline = method("baseline", false, FilterKind::kMrpt);
  MethodSpec plain = method("plain_mcl", false, FilterKind::kAmcl);
  plain.amcl.kld_sampling = false;
  plain.amcl.fixed_particles = 500;
  plain.amcl.augmented = false;
  plain.amcl.resample_ess_fraction = 1.0;
  plain.amcl.likelihood_exponent = 1.0;  // plain: the percepts taken as independent
  plain.amcl.ball_decides_side = false;  // plain: the field's features only
  return {aware, fixed, baseline, plain};
}

std::array<double, 2> camera_heights_m(const kinematics::NaoModel& nao,
                                       const percept_sim::CameraSimParameters& camera) {
  const std::array<double, 2> head{0.0, camera.head_pitch_rad};
  const std::array<double, 3> no_correction{};
  const std::array<double, 2> no_tilt{};
  std::array<double, 2> out{};
  int i = 0;
  for (const kinematics::CameraId id : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
    out[i++] = percepts::robot_from_optical_in_stance(nao, id, camera.walk_leg_rad.data(), head.data(),
                                                      no_correction.data(), no_tilt.data())
                   .translation.z();
  }
  return out;
}

World simulate_world(const Scenario& scenario, Calibration calibration, const field::FieldModel& field,
                     const kinematics::NaoModel& nao,
                     const std::map<std::string, camera::CameraIntrinsics>& cameras,
                     const WorldSettings& settings, std::uint64_t seed) {
  World w;
  w.truth = percept_sim::simulate_walk(scenario.script);
  w.offsets = known_offsets(calibration, settings);
  percept_sim::OdometrySimulator odometry(settings.odometry, seed * 31 + 1);
  percept_sim::CameraSimulator cameras_sim(field, nao, cameras, settings.camera,
                                           hidden_errors(calibration, settings, seed), seed * 31 + 2);
  std::vector<double> times_s;
  for (const percept_sim::TruthSample& t : w.truth) times_s.push_back(t.t_s);
  const std::vector<percept_sim::BallSample> balls =
      percept_sim::simulate_ball(times_s, field.dimensions(), settings.ball, seed * 31 + 3);
  w.odometry.reserve(w.truth.size());
  w.views.reserve(w.truth.size());
  w.team_ball.reserve(w.truth.size());
  for (std::size_t i = 0; i < w.truth.size(); ++i) {
    if (i == 0) {
      w.odometry.push_back({});
    } else {
      // A kidnap is not walked: the odometry reports what the feet did (here: nothing more).
      const field::FieldPose walked =
          w.truth[i].kidnapped ? field::FieldPose{} : w.truth[i - 1].pose.delta_to(w.truth[i].pose);
      w.odometry.push_back(odometry.report(walked));
    }
    w.views.push_back(cameras_sim.views(w.truth[i].pose, w.truth[i].t_s, balls[i].true_position_m));
    w.team_ball.push_back(balls[i].team);
  }
  return w;
}

std::optional<amcl::BallSighting> ball_sighting(const std::vector<percept_sim::CameraView>& views,
                                                const std::optional<percept_sim::TeamBall>& team,
                                                const percepts::GroundCovarianceModel& model,
                                                const WorldSettings& settings) {
  if (!team || team->rolling) return std::nullopt;
  for (const percept_sim::CameraView& v : views) {
    if (!v.ball_uv_px) continue;
    percepts::PixelFeature ball;
    ball.type = field::FeatureType::kPenaltyMark;  // a point on the ground without orientation
    ball.uv_px = *v.ball_uv_px;
    const std::optional<percepts::Percept> p =
        percepts::percept_from_pixel(ball, v.believed, v.id, model, 0.0);
    if (!p) continue;
    amcl::BallSighting s;
    s.own_robot_m = p->position_m;
    s.own_covariance_m2 =
        p->covariance_m2 + std::pow(settings.ball_percept_floor_m, 2) * Eigen::Matrix2d::Identity();
    s.team_field_m = team->position_m;
    s.team_covariance_m2 = std::pow(team->stddev_m, 2) * Eigen::Matrix2d::Identity();
    return s;
  }
  return std::nullopt;
}

std::vector<FrameRecord> run_filter(const World& world, const Scenario& scenario, const MethodSpec& method,
                                    const field::FieldModel& field, const WorldSettings& settings,
                                    std::uint64_t seed) {
  const std::unique_ptr<percepts::GroundCovarianceModel> model = covariance_model(method, world, settings);
  const std::unique_ptr<Filter> filter = make_filter(method, field, seed * 31 + 5);
  const amcl::AssociationGrid grid(field);
  amcl::SharedAngleEstimator angles;
  angles.set_prior(
      {model->persistent_variance_rad2(), model->shared_variance_rad2() - model->persistent_variance_rad2()});
  if (scenario.start == Start::kKnownPose) {
    filter->reset_to(scenario.script.start, {0.1, 0.1, 0.05});
  } else {
    filter->reset_to_penalty_reentry();
  }
  std::vector<FrameRecord> out;
  out.reserve(world.truth.size());
  std::vector<percepts::Percept> frame_percepts;
  double last_kidnap_s = -1e9;
  for (std::size_t i = 0; i < world.truth.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    frame_percepts.clear();
    for (const percept_sim::CameraView& v : world.views[i]) {
      for (const percepts::PixelFeature& f : v.features) {
        if (auto p =
                percepts::percept_from_pixel(f, v.believed, v.id, *model, settings.orientation_stddev_rad)) {
          frame_percepts.push_back(*p);
        }
      }
    }
    const std::optional<amcl::BallSighting> ball =
        ball_sighting(world.views[i], world.team_ball[i], *model, settings);
    if (i > 0) filter->predict(world.odometry[i]);
    if (method.learns_calibration_residual) {
      filter->update(angles.corrected(frame_percepts), ball);
    } else {
      filter->update(frame_percepts, ball);
    }
    const amcl::PoseEstimate e = filter->estimate();
    if (method.learns_calibration_residual) angles.learn(frame_percepts, e.pose, e.covariance, grid);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    FrameRecord r;
    r.t_s = world.truth[i].t_s;
    r.truth = world.truth[i].pose;
    r.kidnapped = world.truth[i].kidnapped;
    r.estimate = e.pose;
    r.covariance = e.covariance;
    r.update_ms = ms;
    r.particles = filter->particle_count();
    r.percepts = static_cast<int>(frame_percepts.size());
    if (r.kidnapped) last_kidnap_s = r.t_s;
    if (shows_cloud(r.t_s, last_kidnap_s,
                    world.truth.size() > 1 ? world.truth[1].t_s - world.truth[0].t_s : 0.1)) {
      r.cloud_m = filter->particle_positions_m();
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace naoloop::localization_bench
