// One robot's self-localization as its process runs it: the AMCL filter (common/localization/amcl)
// fed the walking engine's odometry, the frames' percepts and the GameController's resets
// (game_resets.h). No DDS: the naoloop-localization service and in-process simulations run this.
//
// Per camera frame: the odometry's motion since the previous frame (the delta between two poses of
// the odometry frame, in the robot frame of the first: field::FieldPose::delta_to) moves the
// particles, then the frame's percepts weigh them. Given the variances of the frame's shared angles
// (what the calibration left, and the frame's own), the percepts are first corrected by what has been
// learned of the calibration's residual, and the frame then teaches it (amcl/shared_angle_estimator.h).
// Odometry that starts again (the engine restarted: its pose since start goes back) gives no motion for that
// frame. Before the first GameController packet the filter is uniform over the field (lost), unless
// reset_to() placed it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "localization/amcl/amcl.h"
#include "localization/amcl/amcl_parameters.h"
#include "localization/amcl/association_grid.h"
#include "localization/amcl/shared_angle_estimator.h"
#include "localization/field/field_model.h"
#include "localization/percepts/percept.h"
#include "localization/self_locator/game_resets.h"

namespace naoloop::self_locator {

struct SelfLocatorConfig {
  int player = 1;  // 1..5: which initial poses and which penalty are this robot's
  amcl::AmclParameters amcl;
  // Around the initial touchline poses: where a robot is put down by hand (+-0.3 m along the line,
  // +-0.1 m across, +-0.1 rad).
  amcl::PoseSpread initial_spread{0.3, 0.1, 0.1};
};

struct LocatorEstimate {
  field::FieldPose pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // m^2, m rad, rad^2
  double quality = 0.0;                                      // 0 (lost) .. 1, amcl::Amcl::quality
  int particle_count = 0;
};

struct LocatorCounters {
  std::uint64_t frames = 0;               // percept frames taken
  std::uint64_t frames_learned_from = 0;  // frames that taught the calibration's residual
  std::uint64_t percepts = 0;             // percepts in them
  std::uint64_t odometry_restarts = 0;    // odometry that started again
  std::uint64_t initial_resets = 0, reentry_resets = 0;
};

class SelfLocator {
 public:
  // Throws std::invalid_argument for a player outside 1..5 or bad AMCL parameters.
  SelfLocator(const field::FieldModel& field, const SelfLocatorConfig& config, std::uint64_t seed);

  // One GameController packet; returns the reset it caused, if any.
  std::optional<Reset> on_game(const GameView& view);
  // The engine's pose since it started (odometry frame); `restarted`: the engine started again.
  void on_odometry(const field::FieldPose& since_start, bool restarted);
  // One camera frame's percepts (robot frame): the motion since the last frame, then the percepts.
  // Throws std::invalid_argument for a percept with non-finite values or a bad covariance.
  void on_frame(const std::vector<percepts::Percept>& percepts);
  // The same, with the variances of the frame's shared angles: corrected, then learned from; and,
  // when given, this frame's ball against the teammates' ball (amcl/team_ball.h: what tells the
  // field's halves apart).
  void on_frame(const std::vector<percepts::Percept>& percepts, const amcl::FrameAngleVariances& variances,
                const std::optional<amcl::BallSighting>& ball = std::nullopt);
  // Places the filter around `poses` (a known start).
  void reset_to(const std::vector<field::FieldPose>& poses, const amcl::PoseSpread& spread);

  LocatorEstimate estimate() const;
  const LocatorCounters& counters() const { return counters_; }
  const amcl::Amcl& filter() const { return filter_; }
  const amcl::SharedAngleEstimator& calibration_residual() const { return angles_; }

 private:
  field::FieldPose take_motion();

  const field::FieldModel& field_;
  SelfLocatorConfig config_;
  amcl::Amcl filter_;
  amcl::AssociationGrid grid_;
  amcl::SharedAngleEstimator angles_;
  GameResets resets_;
  std::optional<field::FieldPose> odometry_now_;       // the latest odometry pose
  std::optional<field::FieldPose> odometry_at_frame_;  // the odometry pose the filter last moved to
  LocatorCounters counters_;
};

}  // namespace naoloop::self_locator
