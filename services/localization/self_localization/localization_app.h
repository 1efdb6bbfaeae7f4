// naoloop-localization: one robot's self-localization on DDS (common/localization/self_locator's
// SelfLocator between its samples).
//
// READS   naoloop/field_features (FieldFeatures, best effort; own key, both cameras): each frame's
//                                 landmarks on the ground with the covariance its detector gave
//                                 them (the calibration-aware model: the detector reads the robot's
//                                 offsets, joints and torso tilt); the balls go to the ball
//                                 filter (common/localization/ball_filter), not the self-locator;
//                                 and the variances of the frame's shared angles, from which the
//                                 calibration's residual is learned (shared_angle_estimator.h)
//         naoloop/odometry        (Odometry, best effort; own key): the walking engine's pose since
//                                 start; a frame is moved by the newest pose at or before its
//                                 exposure (odometry_track.h)
//         naoloop/game_control    (GameControl, durable latest; own key, relayed by naoloop-team):
//                                 INITIAL places the robot on its touchline poses, the end of its
//                                 penalty at the re-entry poses (game_resets.h)
//         naoloop/team_ball       (BallEstimate, best effort; own key, from naoloop-team): the ball the
//                                 teammates told; a frame with a ball of its own weighs its most
//                                 certain ball against it (amcl/team_ball.h) when it is known and
//                                 arrived within team_ball_fresh_s (use_team_ball)
// WRITES  naoloop/robot_pose      (RobotPose, best effort; own key): after each frame, the estimate
//                                 with its covariance, quality and particle count, stamped with the
//                                 frame's exposure time
//         naoloop/ball_estimate   (BallEstimate, best effort; own key): after each frame, the ball
//                                 filter's estimate at the frame's exposure, the frame's balls placed
//                                 through the frame's pose estimate and its covariance (a frame whose
//                                 balls are not ones has its balls refused and counted)
// Each frame waits until the odometry of its time has arrived, or at most odometry_wait_s (no
// odometry at all: a robot whose engine does not run is taken as standing still). A frame with a
// feature that is not one (NaN, a covariance that is not one) is refused whole and counted.
// PARAMETERS
//   robot_id, player (1..5), field_file (default config/field/spl_field.yaml), seed (the filter's),
//   odometry_wait_s, duration_s (0: until stopped)
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"

namespace naoloop::self_localization {

struct LocalizationConfig {
  std::string robot_id;
  int player = 1;
  std::string field_file;  // empty: config/field/spl_field.yaml
  std::uint64_t seed = 1;
  double odometry_wait_s = 0.1;
  double duration_s = 0.0;
  // Weigh each frame's ball against the teammates' ball (naoloop/team_ball) when one is known and
  // arrived within team_ball_fresh_s.
  bool use_team_ball = true;
  double team_ball_fresh_s = 1.0;
};

struct LocalizationSummary {
  std::uint64_t frames = 0, frames_refused = 0, percepts = 0, poses_published = 0;
  std::uint64_t frames_while_fallen = 0;  // taken while the odometry said the robot lay: not localized on
  std::uint64_t frames_learned_from = 0;  // frames that taught the calibration's residual
  std::uint64_t game_packets = 0, initial_resets = 0, reentry_resets = 0;
  std::uint64_t odometry_samples = 0, odometry_refused = 0, odometry_restarts = 0;
  std::uint64_t ball_sightings_fused = 0, ball_tracks_started = 0, ball_frames_refused = 0;
  std::uint64_t frames_with_team_ball = 0;  // frames whose ball was weighed against the teammates'
  std::uint64_t team_balls_refused = 0;
  std::uint64_t ball_mirrorings = 0;     // the teammates' ball sent part of the cloud to the other half
  std::uint64_t particles_injected = 0;  // random particles of the filter's resamplings
};

class LocalizationApp final : public util::Application {
 public:
  // Throws util::InputError for a bad configuration or field file.
  LocalizationApp(const dds::DdsOptions& dds_options, const LocalizationConfig& config);
  ~LocalizationApp() override;
  // Until stop() or duration_s: one JSON line on stdout when ready, one at the end with the counters.
  void run() override;
  void stop() override { stop_.request(); }

 private:
  LocalizationSummary run_until_stopped();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  util::StopSignal stop_;
};

}  // namespace naoloop::self_localization
