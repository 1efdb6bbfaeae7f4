// The ball on the field from one robot's own sightings: a Kalman filter of the ball's position and
// velocity in the field frame (field/field_pose.h: origin at the centre spot, x towards the opponent
// goal, y left). No DDS; naoloop-localization feeds it each frame's ball percepts with its pose.
//
// State s = (p, v): position (m) and velocity (m/s), field frame; covariance Sigma (4 x 4).
// Predict over dt: p += v dt; then the carpet's rolling friction takes speed off at a constant
//   deceleration a: |v| -= a dt, down to 0 (BallFilterParameters::rolling_deceleration_mps2); the
//   process noise is white acceleration of spectral density q = accel_noise^2:
//   Q = q [dt^3/3 I, dt^2/2 I; dt^2/2 I, dt I].
// A sighting: the percept r (robot frame, covariance S) through the robot's pose estimate
//   (x, y, theta; covariance P): z = (x, y) + R(theta) r, Z = R S R^T + J P J^T with
//   J = dz/d(x, y, theta) = [I, dR/dtheta r]. Fused with H = [I 0] (the standard update, Joseph form).
// Gating: a sighting whose squared Mahalanobis distance to the prediction, d^2 = y^T (H Sigma H^T +
//   Z)^-1 y, exceeds gate^2 is not fused. `restart_after` ungated sightings in a row (a kick the
//   model did not predict, or a filter that was wrong) restart it at the latest of them. Of several
//   balls in one frame the filter takes the one nearest the prediction (before any: the most certain).
// A filter with no sighting fused for `lost_after_s` is unknown until it is restarted by one.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "localization/field/field_pose.h"

namespace naoloop::ball_filter {

struct BallFilterParameters {
  double rolling_deceleration_mps2 = 0.71;  // the match world's carpet: rolls at 1, 2 and 3 m/s stop
                                            // after 0.7, 2.8 and 6.3 m, i.e. v^2 / 2d = 0.71
  double accel_noise_mps2 = 0.2;            // white acceleration (m/s^2 per sqrt(Hz)): what friction
                                            // leaves (the carpet, a robot's nudge); kicks restart
  double initial_speed_stddev_mps = 0.5;    // a new track's velocity is unknown: zero, this uncertain
  double gate = 3.0;                        // Mahalanobis distance (2 dof: 3.0 keeps 98.9 %)
  int restart_after = 3;                    // ungated sightings in a row that restart the track
  double lost_after_s = 4.0;                // no sighting fused this long: the ball is unknown
};

// Throws std::invalid_argument naming a parameter that is not finite or out of range.
void check(const BallFilterParameters& p);

// One ball percept of a frame: robot frame (on the ground under the torso), with its covariance.
struct BallSighting {
  Eigen::Vector2d robot_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity();
};

// The robot's pose estimate of the same frame.
struct PoseWithCovariance {
  field::FieldPose pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // (x_m, y_m, theta_rad)
};

struct BallEstimate {
  bool known = false;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // field frame
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  Eigen::Matrix2d position_covariance_m2 = Eigen::Matrix2d::Identity();
  double age_s = 1e9;  // since the last sighting fused (1e9: never)
  int sightings = 0;   // fused since the track started
};

// What one frame did to the filter.
enum class FrameOutcome { kNoBall, kStarted, kFused, kGated, kRestarted };

class BallFilter {
 public:
  explicit BallFilter(BallFilterParameters parameters = {});

  // The ball percepts of a frame taken at time_s (seconds, not before the previous frame's: a frame
  // out of order is predicted from the later time, i.e. not at all). Throws std::invalid_argument
  // for a value that is not finite or a covariance that is not positive definite (nothing changes).
  FrameOutcome add_frame(double time_s, const std::vector<BallSighting>& balls,
                         const PoseWithCovariance& pose);

  // The estimate predicted to time_s (>= the last frame's time; earlier: the last frame's state).
  BallEstimate estimate(double time_s) const;

  const BallFilterParameters& parameters() const { return parameters_; }

 private:
  struct Track {
    Eigen::Vector4d state = Eigen::Vector4d::Zero();
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
  };
  Track predicted(double time_s) const;
  void start(const Eigen::Vector2d& z, const Eigen::Matrix2d& Z, double time_s);

  BallFilterParameters parameters_;
  bool tracking_ = false;
  Track track_;
  double time_s_ = 0.0;          // of track_
  double last_fused_s_ = -1e18;  // last sighting fused (or the start)
  int sightings_ = 0;
  int ungated_in_a_row_ = 0;
};

}  // namespace naoloop::ball_filter
