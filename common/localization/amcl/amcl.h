// Adaptive Monte Carlo localization on the SPL field: a particle filter over (x_m, y_m, theta_rad)
// in the field frame (field/README.md), Eigen only. Per frame:
//   predict(odometry)  each particle moves by the odometry's motion (robot frame of the previous
//                      step) with noise drawn from the odometry motion model (MotionNoise,
//                      amcl_parameters.h);
//   update(percepts[, ball])
//                      each weight is multiplied by the percepts' likelihood (measurement_model.h)
//                      and, when the robot sees the ball and its teammates say where it is, by the
//                      ball's (team_ball.h: what tells the field's two halves apart);
//                      Augmented MCL's averages of the fit are updated; when the effective sample
//                      size falls below resample_ess_fraction of the count (or random particles are
//                      due), a low-variance resampling draws the new cloud, its size chosen by
//                      KLD-sampling (kld_sampling.h) within [min_particles, max_particles], each new
//                      particle random with the injection probability (amcl_parameters.h);
//   estimate()         the main cluster's mean and covariance (pose_estimate.h).
// Resets, the hooks a game controller drives: reset_to() (a known pose, e.g. the initial one),
// reset_to_penalty_reentry() (both re-entry poses of our half), reset_uniform() (lost).
// Deterministic for a seed. The filter reads odometry and percepts only.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "localization/amcl/amcl_parameters.h"
#include "localization/amcl/association_grid.h"
#include "localization/amcl/measurement_model.h"
#include "localization/amcl/pose_estimate.h"
#include "localization/amcl/team_ball.h"
#include "localization/field/field_model.h"
#include "localization/percepts/percept.h"

namespace naoloop::amcl {

// A uniform spread around a pose in the field frame: +-x_m, +-y_m, +-theta_rad.
struct PoseSpread {
  double x_m = 0.1;
  double y_m = 0.1;
  double theta_rad = 0.05;
};

// The poses a penalised robot re-enters at: on both side lines of our half, level with our penalty
// mark, facing into the field (x = -(length/2 - penalty_mark_distance), y = +-width/2).
std::vector<field::FieldPose> penalty_reentry_poses(const field::FieldDimensions& field);
// B-Human's spread around them: 700 x 200 mm, 17 deg (+-0.35 m along the side line, +-0.1 m across,
// +-8.5 deg).
PoseSpread penalty_reentry_spread();

// Throws std::invalid_argument naming the first parameter out of range.
void validate(const AmclParameters& parameters);

class Amcl {
 public:
  // Starts uniform over the field. Throws std::invalid_argument for bad parameters.
  Amcl(const field::FieldModel& field, const AmclParameters& parameters, std::uint64_t seed);

  void reset_to(const std::vector<field::FieldPose>& poses, const PoseSpread& spread);
  void reset_to_penalty_reentry();
  void reset_uniform();

  void predict(const field::FieldPose& odometry_delta);
  // Throws std::invalid_argument for a percept or ball sighting with non-finite values or a bad
  // covariance (the filter is left as it was).
  void update(const std::vector<percepts::Percept>& percepts,
              const std::optional<BallSighting>& ball = std::nullopt);
  PoseEstimate estimate() const;

  const std::vector<Particle>& particles() const { return particles_; }
  double w_slow() const { return w_slow_; }
  double w_fast() const { return w_fast_; }
  double injection_probability() const;
  // Random particles injected by the last resampling.
  int last_injected() const { return last_injected_; }
  // How often a ball sighting put part of the cloud on the other half (mirror_if_ball_disagrees).
  int mirrorings() const { return mirrorings_; }
  // 0 (lost) .. 1: the main cluster's weight times min(1, w_fast / w_slow).
  double quality() const;

 private:
  void resample(const std::vector<PreparedPercept>& percepts, const std::optional<BallSighting>& ball);
  // When the ball is beyond the gate where the estimate puts it and fits where the estimate's mirror
  // image puts it, in mirror_after_sightings sightings in a row, a share of the particles goes to
  // their mirror images; the ball's likelihood then
  // weighs both halves (a filter that found itself on the wrong half has no particle on the right
  // one, and its field features fit there just as well).
  void mirror_if_ball_disagrees(const BallSighting& ball);
  field::FieldPose random_pose();
  // A pose that puts a random intersection percept of the frame on a random field intersection of its
  // type (orientation included), or empty when the frame has none.
  std::optional<field::FieldPose> pose_from_percept(const std::vector<PreparedPercept>& percepts);
  field::FieldPose injected_pose(const std::vector<PreparedPercept>& percepts,
                                 const std::optional<BallSighting>& ball);
  field::FieldPose sample_motion(const field::FieldPose& pose, const field::FieldPose& delta);
  int particle_count_target(std::vector<Particle>& pool);

  const field::FieldModel& field_;
  AmclParameters parameters_;
  AssociationGrid grid_;
  MeasurementModel measurement_;
  std::vector<Particle> particles_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
  int last_injected_ = 0;
  int mirrorings_ = 0;
  int ball_disagreements_ = 0;  // consecutive sightings
  field::FieldPose last_estimate_;
  // The estimate the next estimate() keeps to (tracked_cluster_estimate), carried by the odometry;
  // none after a reset (the main cluster then).
  std::optional<field::FieldPose> tracked_;
};

}  // namespace naoloop::amcl
