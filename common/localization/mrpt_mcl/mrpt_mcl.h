// MRPT's Monte Carlo localization (Debian 12 libmrpt-slam-dev 2.5: mrpt::slam::CMonteCarloLocalization2D run
// by mrpt::bayes::CParticleFilter) on the SPL field, fed the project's odometry and percepts. Frames: the
// field frame (field/README.md) and the robot frame (percepts/README.md).
//   map          the field's white paint as an mrpt::maps::CSimplePointsMap: every line and the
//                centre circle sampled every point_spacing_m, the penalty marks and the centre mark;
//   predict      the odometry increment becomes an mrpt::obs::CActionRobotMovement2D with MRPT's
//                Gaussian odometry model (MrptMotionNoise); it is applied with the next update,
//                MRPT's prediction_and_update being one step;
//   update       the frame's percepts, as ground points of the robot frame (z = 0), become one
//                mrpt::obs::CObservationPointCloud; the points map's likelihood field scores it:
//                log L = -mean_i min(d_i^2, max_corr_distance^2) / sigma_dist (d_i: the distance of
//                point i, placed by the particle's pose, to the nearest map point);
//   estimate     the weighted mean and covariance of the whole cloud (CPosePDFParticles).
// With adaptive_sample_size, MRPT's KLD-sampling draws the new cloud at every prediction (it
// resamples then); otherwise a fixed count is resampled when the ESS falls below resample_ess_beta.
// Every percept is taken by its position only: a points map has neither the orientation of an L, T
// or X nor the type of a point (README.md says why MRPT's landmark maps cannot take them either).
// MRPT draws from its process-wide generator (mrpt::random::getRandomGenerator()): the constructor
// replaces it by one seeded with `seed`, so a run is deterministic for a seed, whatever ran before
// it, as long as one filter runs at a time in a process.
// The filter reads odometry and percepts only. MRPT's headers stay inside mrpt_mcl.cpp.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "localization/amcl/amcl.h"
#include "localization/field/field_model.h"
#include "localization/percepts/percept.h"

namespace naoloop::mrpt_mcl {

// mrpt::obs::CActionRobotMovement2D's Gaussian model (mmGaussian): per step, the standard
// deviations sigma_xy = min_std_xy_m + xy_per_m |d| + xy_per_rad |dtheta| (along x and y) and
// sigma_theta = min_std_theta_rad + theta_per_m |d| + theta_per_rad |dtheta|. The values are the
// project filter's (amcl_parameters.h MotionNoise), so the two differ in their filters, not in
// what they assume of the walk.
struct MrptMotionNoise {
  double xy_per_m = 0.10;
  double xy_per_rad = 0.0;
  double theta_per_m = 0.05;
  double theta_per_rad = 0.10;
  double min_std_xy_m = 0.002;
  double min_std_theta_rad = 0.002;
};

struct MrptMclParameters {
  double point_spacing_m = 0.02;  // between the map's points along a line or the circle
  // The points map's likelihood (CPointsMap::TLikelihoodOptions): sigma_dist is a variance (m^2)
  // dividing the mean squared distance; max_corr_distance caps an outlier's distance. MRPT's
  // defaults: of sigma_dist 0.0025, 0.01 and 0.04 with max_corr_distance 0.5 and 1 on
  // bench-localization (2 seeds), sigma_dist 0.0025 gave the lowest position RMSE of the calibrated
  // robot (0.025 and 0.026 m; 0.032 to 0.045 m for the others); none tracked the uncalibrated robot
  // better than 0.14 m.
  double sigma_dist_m2 = 0.0025;
  double max_corr_distance_m = 1.0;
  // CParticleFilter::TParticleFilterOptions and TKLDParams: pfStandardProposal; KLD-sampling with
  // the bins, delta and epsilon of the project's filter (amcl_parameters.h), its count in
  // [min_particles, max_particles].
  bool adaptive_sample_size = true;
  int min_particles = 100;
  int max_particles = 2000;
  int fixed_particles = 500;       // without adaptive_sample_size
  double resample_ess_beta = 0.5;  // without adaptive_sample_size: resample below this ESS share
  double kld_bin_xy_m = 0.2;
  double kld_bin_theta_rad = 0.1745;
  double kld_delta = 0.01;
  double kld_epsilon = 0.05;
  MrptMotionNoise motion;
};

// Throws std::invalid_argument naming the first parameter out of range.
void validate(const MrptMclParameters& parameters);

class MrptMcl {
 public:
  // Starts uniform over the carpet. Seeds MRPT's generator with `seed`. Throws std::invalid_argument
  // for bad parameters.
  MrptMcl(const field::FieldModel& field, const MrptMclParameters& parameters, std::uint64_t seed);
  ~MrptMcl();
  MrptMcl(const MrptMcl&) = delete;
  MrptMcl& operator=(const MrptMcl&) = delete;

  // The resets (the same hooks as amcl::Amcl's): uniform within the spread around each pose.
  void reset_to(const std::vector<field::FieldPose>& poses, const amcl::PoseSpread& spread);
  void reset_to_penalty_reentry();

  // The odometry increment (robot frame of the previous step), applied by the next update.
  void predict(const field::FieldPose& odometry_delta);
  // One MRPT step: the pending increment (if any) and the frame's percepts (none: prediction only).
  void update(const std::vector<percepts::Percept>& percepts);
  amcl::PoseEstimate estimate() const;
  int particle_count() const;

  // What MRPT holds, read back from its objects: the map's points (field frame) and the points of
  // the last update's observation (robot frame).
  std::vector<Eigen::Vector2d> map_points() const;
  std::vector<Eigen::Vector2d> last_observation_points() const;

 private:
  struct Mrpt;
  int particles_at_reset() const;

  const field::FieldModel& field_;
  MrptMclParameters parameters_;
  std::unique_ptr<Mrpt> mrpt_;
};

// The field's white paint, sampled: every segment and the centre circle every spacing_m (both ends
// of a segment included), the penalty marks and the centre mark. Field frame.
std::vector<Eigen::Vector2d> field_paint_points(const field::FieldModel& field, double spacing_m);

}  // namespace naoloop::mrpt_mcl
