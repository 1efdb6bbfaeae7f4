// The parameters of the AMCL filter (amcl.h), with their units and why each has its value.
#pragma once

namespace naoloop::amcl {

// Odometry motion model (Amcl::predict): standard deviations of the noise added to each
// particle's motion, proportional to what the odometry reports, plus a floor per step that keeps a
// standing robot's cloud from collapsing onto duplicates.
struct MotionNoise {
  double trans_per_m = 0.10;     // m per m walked (the walk slips; the odometry's scale is not calibrated)
  double rot_per_rad = 0.10;     // rad per rad turned
  double rot_per_m = 0.05;       // rad per m walked (drift)
  double trans_floor_m = 0.002;  // per step
  double rot_floor_rad = 0.002;  // per step
};

struct AmclParameters {
  // Particle count. KLD-sampling (Fox 2003) draws particles until their number bounds, with
  // probability 1 - delta (z = its normal quantile), the KL divergence between the sample and the
  // posterior by epsilon, over bins of bin_xy_m x bin_xy_m x bin_theta_rad. min 100: a converged
  // cloud spans only a few bins and still needs enough particles to carry its covariance (NEES);
  // max 2000: what keeps an update under 1 ms with 20 percepts on this machine's kind of CPU, and a
  // lost robot's cloud needs the injection (below), not more particles, to find itself again.
  bool kld_sampling = true;
  int min_particles = 100;
  int max_particles = 2000;
  int fixed_particles = 500;  // the particle count when kld_sampling is off
  double kld_epsilon = 0.05;
  double kld_z = 2.33;  // delta = 0.01
  double bin_xy_m = 0.2;
  double bin_theta_rad = 0.1745;  // 10 deg

  // Augmented MCL (Thrun, Burgard, Fox: Probabilistic Robotics, 8.3.5): short- and long-term
  // averages of the measurement fit; random particles are injected with probability
  // max(0, 1 - w_fast / (injection_ratio w_slow)). At 10 updates a second alpha_fast 0.1 averages over
  // about 1 s, alpha_slow 0.005 over about 20 s; injection_ratio 0.5 keeps the ordinary scatter of the
  // fit from injecting.
  bool augmented = true;
  double alpha_slow = 0.005;
  double alpha_fast = 0.1;
  double injection_ratio = 0.5;
  // Sensor resetting (Lenser and Veloso 2000): this share of the injected particles is put where one
  // of the frame's intersection percepts (L, T, X) matches a field intersection of its type, position
  // and orientation; the rest are uniform over the carpet. A kidnapped robot is found in seconds,
  // where uniform particles alone (77 m^2 x 360 deg) rarely land near it.
  double injection_from_percepts = 0.8;
  // The field is point symmetric: of a random pose and its mirror, inject the one nearer the last
  // estimate (a robot carried off is carried a few metres, not across the centre and turned round).
  // (The last estimate that fitted, carried on by odometry, was tried and found 3 of 6 kidnaps
  // where this finds 6 of 6: a kidnapped filter's estimate drifts towards where the robot is.)
  bool inject_keeps_side = true;
  // Nearer in heading too (side_choice.h): a radian of heading weighs as much as this many metres.
  // At 1 m/rad the heading decides within about 1.6 m of the centre mark (where the mirror image of
  // a pose lies within pi metres of it) and the position beyond; by position alone an injection
  // near the centre mark takes the heading turned by pi as often as the right one.
  double inject_side_heading_m_per_rad = 1.0;
  // When the frame has a ball sighting (team_ball.h), the side is the one that puts the robot's ball
  // where its teammates say it is, not the one nearer the last estimate (a robot carried across the
  // centre line is otherwise found on the wrong half). The ball's likelihood weighs every update.
  bool ball_decides_side = true;
  // Ball sightings that put the ball beyond the gate where the estimate says it is, and within
  // mirror_ball_fit_sigma2 (squared Mahalanobis distance; 2 sigma) of the teammates' ball from the
  // estimate's mirror image, mirror_after_sightings frames in a row (a teammate's one wrong ball, a
  // kick since its message, does not flip the robot), send mirror_share of the particles to their
  // mirror images (amcl.h). A ball within mirror_min_ball_separation_m / 2 of the centre mark looks
  // the same from both halves and decides nothing.
  double mirror_ball_fit_sigma2 = 4.0;
  int mirror_after_sightings = 3;
  double mirror_min_ball_separation_m = 1.0;
  double mirror_share = 0.5;

  // Low-variance resampling only when the effective sample size 1 / sum(w^2) falls below this
  // fraction of the particle count (1: every update), or while injecting.
  double resample_ess_fraction = 0.5;

  MotionNoise motion;

  // Measurement model (measurement_model.h): a percept whose Mahalanobis distance to its associated
  // feature exceeds gate_sigma counts as an outlier (its likelihood stops falling there).
  double gate_sigma = 3.0;
  // The percepts of one frame share their torso-tilt error (and every frame the calibration's
  // residual), so they are not independent: each percept's log-likelihood is scaled by this exponent
  // (1: independent). Chosen on bench-localization's worlds (calibrated robot): 1 gave a NEES of 5.7
  // (overconfident, 2 seeds), 0.5 gave 2.2 and 0.7 gave 3.2 (3 seeds). Weighing a frame's percepts
  // jointly instead, their shared angles marginalised by the matrix inversion lemma, was tried: with
  // the small independent part left the cloud collapsed (NEES 1e6) and, with 3 deg of pitch prior, a
  // pose sliding along what a common tilt explains lost the uncalibrated robot (RMSE 1.7 m).

  double likelihood_exponent = 0.7;

  // The estimate is the mean of the main cluster: the particles within these radii of the heaviest
  // cell's weighted mean (the cloud as a whole may hold the field's mirror image too).
  double cluster_radius_m = 0.5;
  double cluster_radius_rad = 0.5;
  // Once the filter has an estimate it keeps to the cluster around it (carried by the odometry) until
  // the main cluster weighs more than this times it (pose_estimate.h: tracked_cluster_estimate). On
  // a walking physics robot's rendered images a frame whose percepts a wrong pose fits better came
  // every few seconds; the heaviest cell alone then jumped metres for a frame or two after each
  // injection (sim-match, README.md).
  double cluster_switch_ratio = 2.0;
};

}  // namespace naoloop::amcl
