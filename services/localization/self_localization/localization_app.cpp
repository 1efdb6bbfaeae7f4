#include "self_localization/localization_app.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "localization/ball_filter/ball_filter.h"
#include "localization/field/field_dimensions.h"
#include "localization/field/field_model.h"
#include "localization/self_locator/self_locator.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"
#include "platform/util/input_error.h"
#include "self_localization/localization_wire.h"
#include "self_localization/odometry_track.h"

namespace naoloop::self_localization {

namespace {

using Clock = std::chrono::steady_clock;

void validate(const LocalizationConfig& c) {
  if (c.robot_id.empty()) throw util::InputError("--robot", "", "must not be empty");
  if (c.player < 1 || c.player > 5) throw util::InputError("--player", "", "must be 1..5");
  if (!(c.odometry_wait_s >= 0 && c.odometry_wait_s <= 10))
    throw util::InputError("--odometry-wait-s", "", "must be in [0, 10]");
  if (!(c.duration_s >= 0)) throw util::InputError("--duration-s", "", "must be >= 0");
}

self_locator::SelfLocatorConfig locator_config(const LocalizationConfig& c) {
  self_locator::SelfLocatorConfig out;
  out.player = c.player;
  return out;
}

struct WaitingFrame {
  msg::FieldFeatures features;
  Clock::time_point arrived;
};

}  // namespace

struct LocalizationApp::Impl {
  LocalizationConfig config;
  field::FieldModel field;
  self_locator::SelfLocator locator;
  dds::Participant participant;
  dds::RobotPoseWriter pose_writer;
  dds::BallEstimateWriter ball_writer;
  ball_filter::BallFilter ball;
  std::mutex mutex;
  std::condition_variable news;
  std::deque<WaitingFrame> frames;
  std::deque<msg::GameControl> game_packets;
  OdometryTrack odometry;
  LocalizationSummary summary;  // counters of the callbacks under `mutex`, the loop's on its thread
  dds::FieldFeaturesReader features_reader;
  dds::OdometryReader odometry_reader;
  dds::GameControlReader game_reader;
  dds::BallEstimateReader team_ball_reader;
  std::optional<msg::BallEstimate> team_ball;  // under `mutex`
  Clock::time_point team_ball_arrived;

  Impl(const dds::DdsOptions& options, const LocalizationConfig& c)
      : config(c),
        field(
            field::load_field_dimensions(c.field_file.empty() ? field::default_field_path() : c.field_file)),
        locator(field, locator_config(c), c.seed),
        participant(options, "localization/" + c.robot_id),
        pose_writer(participant, dds::topics::kRobotPose),
        ball_writer(participant, dds::topics::kBallEstimate),
        features_reader(participant, dds::topics::kFieldFeatures,
                        [this](const msg::FieldFeatures& m, const eprosima::fastdds::dds::SampleInfo&) {
                          if (m.robot_id() != config.robot_id) return;
                          push([&] { frames.push_back({m, Clock::now()}); });
                        }),
        odometry_reader(participant, dds::topics::kOdometry,
                        [this](const msg::Odometry& m, const eprosima::fastdds::dds::SampleInfo&) {
                          if (m.robot_id() != config.robot_id) return;
                          push([&] { add_odometry(m); });
                        }),
        game_reader(participant, dds::topics::kGameControl,
                    [this](const msg::GameControl& m, const eprosima::fastdds::dds::SampleInfo&) {
                      if (m.robot_id() != config.robot_id) return;
                      push([&] { game_packets.push_back(m); });
                    }),
        team_ball_reader(participant, dds::topics::kTeamBall,
                         [this](const msg::BallEstimate& m, const eprosima::fastdds::dds::SampleInfo&) {
                           if (m.robot_id() != config.robot_id) return;
                           std::lock_guard<std::mutex> lock(mutex);
                           team_ball = m;
                           team_ball_arrived = Clock::now();
                         }) {}

  template <typename Change>
  void push(Change change) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      change();
    }
    news.notify_one();
  }

  void add_odometry(const msg::Odometry& m) {  // under `mutex`
    const auto pose = odometry_from_wire(m);
    if (!pose) {
      ++summary.odometry_refused;
      return;
    }
    ++summary.odometry_samples;
    odometry.add(m.stamp_ns(), m.cycle(), m.engine(), *pose, m.fallen());
  }

  // A frame is due when its odometry is known, when it waited long enough, or when there is no
  // odometry at all (nothing moves the robot).
  bool frame_due(const WaitingFrame& f, Clock::time_point now) const {  // under `mutex`
    if (odometry.empty() || odometry.covers(f.features.stamp_ns())) return true;
    return now - f.arrived >= std::chrono::duration<double>(config.odometry_wait_s);
  }

  void apply_game_packets() {  // under `mutex`
    while (!game_packets.empty()) {
      const msg::GameControl m = game_packets.front();
      game_packets.pop_front();
      ++summary.game_packets;
      locator.on_game(game_view_from_wire(m, config.player));
    }
  }

  void localize(const msg::FieldFeatures& m, const std::optional<OdometryAtFrame>& odometry_at_frame) {
    std::string why;
    const auto percepts = percepts_from_wire(m, &why);
    const auto variances = percepts ? angle_variances_from_wire(m, &why) : std::nullopt;
    if (!percepts || !variances) {
      ++summary.frames_refused;
      std::cerr << "naoloop-localization: frame " << m.image_sequence_number() << " refused: " << why
                << std::endl;
      return;
    }
    if (odometry_at_frame) locator.on_odometry(odometry_at_frame->since_start, odometry_at_frame->restarted);
    if (odometry_at_frame && odometry_at_frame->fallen) {  // a camera on the floor: nothing to see
      ++summary.frames_while_fallen;
      const self_locator::LocatorEstimate estimate = locator.estimate();
      pose_writer.write(robot_pose_to_wire(config.robot_id, m.stamp_ns(), estimate));
      ++summary.poses_published;
      track_ball(m, std::vector<ball_filter::BallSighting>{}, "", estimate);
      return;
    }
    std::string ball_why;
    const auto balls = balls_from_wire(m, &ball_why);
    const auto ball_sighting = balls ? sighting_against_team(*balls) : std::nullopt;
    try {
      locator.on_frame(*percepts, *variances, ball_sighting);
    } catch (const std::invalid_argument& e) {  // what the filter refuses that the checks let through
      ++summary.frames_refused;
      std::cerr << "naoloop-localization: frame " << m.image_sequence_number() << " refused: " << e.what()
                << std::endl;
      return;
    }
    ++summary.frames;
    summary.percepts += percepts->size();
    summary.frames_with_team_ball += ball_sighting ? 1 : 0;
    summary.particles_injected += static_cast<std::uint64_t>(locator.filter().last_injected());
    const self_locator::LocatorEstimate estimate = locator.estimate();
    pose_writer.write(robot_pose_to_wire(config.robot_id, m.stamp_ns(), estimate));
    ++summary.poses_published;
    track_ball(m, balls, ball_why, estimate);
  }

  // The frame's most certain ball against the teammates' ball, when that is known and fresh (under
  // `mutex`).
  std::optional<amcl::BallSighting> sighting_against_team(
      const std::vector<ball_filter::BallSighting>& balls) {
    if (!config.use_team_ball || balls.empty() || !team_ball || !team_ball->known()) return std::nullopt;
    if (Clock::now() - team_ball_arrived > std::chrono::duration<double>(config.team_ball_fresh_s))
      return std::nullopt;
    const auto most_certain = std::min_element(balls.begin(), balls.end(), [](const auto& a, const auto& b) {
      return a.covariance_m2.trace() < b.covariance_m2.trace();
    });
    amcl::BallSighting s;
    s.own_robot_m = most_certain->robot_m;
    s.own_covariance_m2 = most_certain->covariance_m2;
    s.team_field_m = {team_ball->x_m(), team_ball->y_m()};
    const auto& c = team_ball->covariance_m2();
    s.team_covariance_m2 << c[0], c[1], c[2], c[3];
    try {
      amcl::check_ball_sighting(s);
    } catch (const std::invalid_argument&) {
      ++summary.team_balls_refused;
      return std::nullopt;
    }
    return s;
  }

  // The frame's balls into the ball filter through the frame's pose estimate; the estimate on DDS.
  void track_ball(const msg::FieldFeatures& m,
                  const std::optional<std::vector<ball_filter::BallSighting>>& balls, const std::string& why,
                  const self_locator::LocatorEstimate& estimate) {
    const double time_s = static_cast<double>(m.stamp_ns()) * 1e-9;
    if (!balls) {
      ++summary.ball_frames_refused;
      std::cerr << "naoloop-localization: frame " << m.image_sequence_number() << " balls refused: " << why
                << std::endl;
    } else {
      try {
        const auto outcome = ball.add_frame(time_s, *balls, {estimate.pose, estimate.covariance});
        summary.ball_sightings_fused += outcome == ball_filter::FrameOutcome::kFused ? 1 : 0;
        summary.ball_tracks_started +=
            outcome == ball_filter::FrameOutcome::kStarted || outcome == ball_filter::FrameOutcome::kRestarted
                ? 1
                : 0;
      } catch (const std::invalid_argument& e) {
        ++summary.ball_frames_refused;
        std::cerr << "naoloop-localization: frame " << m.image_sequence_number()
                  << " balls refused: " << e.what() << std::endl;
      }
    }
    ball_writer.write(ball_estimate_to_wire(config.robot_id, m.stamp_ns(), ball.estimate(time_s)));
  }

  // Everything that is due, in order: the game's packets first (a reset applies to the frames after
  // it), then each due frame with the odometry of its time.
  void work(Clock::time_point now) {
    std::unique_lock<std::mutex> lock(mutex);
    apply_game_packets();
    while (!frames.empty() && frame_due(frames.front(), now)) {
      const msg::FieldFeatures m = std::move(frames.front().features);
      frames.pop_front();
      const auto odometry_at_frame = odometry.take_for_frame(m.stamp_ns());
      localize(m, odometry_at_frame);
    }
  }
};

LocalizationApp::LocalizationApp(const dds::DdsOptions& dds_options, const LocalizationConfig& config) {
  validate(config);
  impl_ = std::make_unique<Impl>(dds_options, config);
}

LocalizationApp::~LocalizationApp() = default;

LocalizationSummary LocalizationApp::run_until_stopped() {
  const auto start = Clock::now();
  const auto limit = std::chrono::duration<double>(impl_->config.duration_s);
  while (!stop_.requested()) {
    const auto now = Clock::now();
    if (impl_->config.duration_s > 0 && now - start >= limit) break;
    impl_->work(now);
    std::unique_lock<std::mutex> lock(impl_->mutex);
    impl_->news.wait_for(lock, std::chrono::milliseconds(20));
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  LocalizationSummary s = impl_->summary;
  const auto& c = impl_->locator.counters();
  s.initial_resets = c.initial_resets;
  s.frames_learned_from = c.frames_learned_from;
  s.reentry_resets = c.reentry_resets;
  s.odometry_restarts = impl_->odometry.restarts();
  s.ball_mirrorings = static_cast<std::uint64_t>(impl_->locator.filter().mirrorings());
  return s;
}

void LocalizationApp::run() {
  const LocalizationConfig& config = impl_->config;
  std::cout
      << nlohmann::json{{"event", "ready"}, {"robot", config.robot_id}, {"player", config.player}}.dump()
      << std::endl;
  const LocalizationSummary s = run_until_stopped();
  std::cout << nlohmann::json{{"event", "stopped"},
                              {"frames", s.frames},
                              {"frames_refused", s.frames_refused},
                              {"frames_while_fallen", s.frames_while_fallen},
                              {"percepts", s.percepts},
                              {"frames_learned_from", s.frames_learned_from},
                              {"poses_published", s.poses_published},
                              {"game_packets", s.game_packets},
                              {"initial_resets", s.initial_resets},
                              {"reentry_resets", s.reentry_resets},
                              {"odometry_samples", s.odometry_samples},
                              {"odometry_refused", s.odometry_refused},
                              {"odometry_restarts", s.odometry_restarts},
                              {"ball_sightings_fused", s.ball_sightings_fused},
                              {"ball_tracks_started", s.ball_tracks_started},
                              {"ball_frames_refused", s.ball_frames_refused},
                              {"frames_with_team_ball", s.frames_with_team_ball},
                              {"team_balls_refused", s.team_balls_refused},
                              {"ball_mirrorings", s.ball_mirrorings},
                              {"particles_injected", s.particles_injected}}
                   .dump()
            << std::endl;
}

}  // namespace naoloop::self_localization
