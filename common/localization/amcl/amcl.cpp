#include "localization/amcl/amcl.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "localization/amcl/kld_sampling.h"
#include "localization/amcl/side_choice.h"

namespace naoloop::amcl {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("amcl parameters: " + what);
}

void normalise(std::vector<Particle>& particles) {
  double sum = 0.0;
  for (const Particle& p : particles) sum += p.weight;
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    for (Particle& p : particles) p.weight = 1.0 / static_cast<double>(particles.size());
    return;
  }
  for (Particle& p : particles) p.weight /= sum;
}

}  // namespace

std::vector<field::FieldPose> penalty_reentry_poses(const field::FieldDimensions& f) {
  const double x = -(f.half_length_m() - f.penalty_mark_distance_m);
  return {{x, f.half_width_m(), -field::kPi / 2}, {x, -f.half_width_m(), field::kPi / 2}};
}

PoseSpread penalty_reentry_spread() { return {0.35, 0.1, 8.5 * field::kPi / 180}; }

void validate(const AmclParameters& p) {
  require(p.min_particles >= 1 && p.min_particles <= p.max_particles,
          "need 1 <= min_particles <= max_particles");
  require(p.max_particles <= 100000, "max_particles must be at most 100000");
  require(p.fixed_particles >= 1 && p.fixed_particles <= 100000, "fixed_particles must be in [1, 100000]");
  require(p.kld_epsilon > 0.0 && p.kld_epsilon < 1.0, "kld_epsilon must be in (0, 1)");
  require(p.kld_z > 0.0 && p.kld_z < 10.0, "kld_z must be in (0, 10)");
  require(p.bin_xy_m > 0.0 && p.bin_theta_rad > 0.0, "bins must be positive");
  require(p.alpha_slow > 0.0 && p.alpha_slow < p.alpha_fast && p.alpha_fast <= 1.0,
          "need 0 < alpha_slow < alpha_fast <= 1");
  require(p.injection_ratio > 0.0 && p.injection_ratio <= 1.0, "injection_ratio must be in (0, 1]");
  require(std::isfinite(p.inject_side_heading_m_per_rad) && p.inject_side_heading_m_per_rad >= 0.0,
          "inject_side_heading_m_per_rad must be finite and >= 0");
  require(p.injection_from_percepts >= 0.0 && p.injection_from_percepts <= 1.0,
          "injection_from_percepts must be in [0, 1]");
  require(p.mirror_ball_fit_sigma2 > 0.0 && std::isfinite(p.mirror_ball_fit_sigma2),
          "mirror_ball_fit_sigma2 must be positive");
  require(p.mirror_share >= 0.0 && p.mirror_share <= 1.0, "mirror_share must be in [0, 1]");
  require(p.mirror_after_sightings >= 1, "mirror_after_sightings must be >= 1");
  require(p.mirror_min_ball_separation_m >= 0.0, "mirror_min_ball_separation_m must be >= 0");
  require(p.resample_ess_fraction > 0.0 && p.resample_ess_fraction <= 1.0,
          "resample_ess_fraction must be in (0, 1]");
  const MotionNoise& m = p.motion;
  require(m.trans_per_m >= 0.0 && m.rot_per_rad >= 0.0 && m.rot_per_m >= 0.0 && m.trans_floor_m >= 0.0 &&
              m.rot_floor_rad >= 0.0,
          "motion noise must be >= 0");
  require(p.gate_sigma > 0.0 && std::isfinite(p.gate_sigma), "gate_sigma must be positive");
  require(p.likelihood_exponent > 0.0 && p.likelihood_exponent <= 1.0,
          "likelihood_exponent must be in (0, 1]");
  require(p.cluster_radius_m > 0.0 && p.cluster_radius_rad > 0.0, "cluster radii must be positive");
  require(p.cluster_switch_ratio >= 1.0 && std::isfinite(p.cluster_switch_ratio),
          "cluster_switch_ratio must be >= 1");
}

Amcl::Amcl(const field::FieldModel& field, const AmclParameters& parameters, std::uint64_t seed)
    : field_(field),
      parameters_((validate(parameters), parameters)),
      grid_(field),
      measurement_(grid_, parameters.gate_sigma, parameters.likelihood_exponent),
      rng_(seed) {
  reset_uniform();
}

void Amcl::reset_to(const std::vector<field::FieldPose>& poses, const PoseSpread& spread) {
  if (poses.empty()) throw std::invalid_argument("amcl: reset_to needs at least one pose");
  const int n = parameters_.kld_sampling ? parameters_.max_particles : parameters_.fixed_particles;
  particles_.assign(static_cast<std::size_t>(n), {});
  for (int i = 0; i < n; ++i) {
    const field::FieldPose& c = poses[static_cast<std::size_t>(i) % poses.size()];
    particles_[i].pose = {c.x_m + spread.x_m * (2 * uniform_(rng_) - 1),
                          c.y_m + spread.y_m * (2 * uniform_(rng_) - 1),
                          field::wrap_angle_rad(c.theta_rad + spread.theta_rad * (2 * uniform_(rng_) - 1))};
    particles_[i].weight = 1.0 / n;
  }
  w_slow_ = w_fast_ = 0.0;
  last_estimate_ = poses.front();
  tracked_.reset();
}

void Amcl::reset_to_penalty_reentry() {
  reset_to(penalty_reentry_poses(field_.dimensions()), penalty_reentry_spread());
}

void Amcl::reset_uniform() {
  const int n = parameters_.kld_sampling ? parameters_.max_particles : parameters_.fixed_particles;
  particles_.assign(static_cast<std::size_t>(n), {});
  for (Particle& p : particles_) {
    p.pose = random_pose();
    p.weight = 1.0 / n;
  }
  w_slow_ = w_fast_ = 0.0;
  tracked_.reset();
}

field::FieldPose Amcl::random_pose() {
  const field::FieldDimensions& d = field_.dimensions();
  const double hx = d.half_length_m() + d.border_strip_m, hy = d.half_width_m() + d.border_strip_m;
  return {hx * (2 * uniform_(rng_) - 1), hy * (2 * uniform_(rng_) - 1),
          field::kPi * (2 * uniform_(rng_) - 1)};
}

field::FieldPose Amcl::sample_motion(const field::FieldPose& pose, const field::FieldPose& d) {
  const MotionNoise& m = parameters_.motion;
  const double walked = std::hypot(d.x_m, d.y_m);
  const double trans_sd = m.trans_per_m * walked + m.trans_floor_m;
  const double rot_sd = m.rot_per_rad * std::abs(d.theta_rad) + m.rot_per_m * walked + m.rot_floor_rad;
  const field::FieldPose noisy{d.x_m + trans_sd * normal_(rng_), d.y_m + trans_sd * normal_(rng_),
                               d.theta_rad + rot_sd * normal_(rng_)};
  return pose.moved_by(noisy);
}

void Amcl::predict(const field::FieldPose& d) {
  if (!std::isfinite(d.x_m) || !std::isfinite(d.y_m) || !std::isfinite(d.theta_rad)) {
    throw std::invalid_argument("amcl: odometry with a value that is not finite");
  }
  for (Particle& p : particles_) p.pose = sample_motion(p.pose, d);
  if (tracked_) tracked_ = tracked_->moved_by(d);
}

double Amcl::injection_probability() const {
  if (!parameters_.augmented || !(w_slow_ > 0.0)) return 0.0;
  return std::max(0.0, 1.0 - w_fast_ / (parameters_.injection_ratio * w_slow_));
}

void Amcl::update(const std::vector<percepts::Percept>& percepts, const std::optional<BallSighting>& ball) {
  const std::vector<PreparedPercept> prepared = prepare(percepts);
  if (ball) check_ball_sighting(*ball);
  const std::optional<BallSighting> side_ball = parameters_.ball_decides_side ? ball : std::nullopt;
  last_injected_ = 0;
  if (prepared.empty()) return;
  if (side_ball) mirror_if_ball_disagrees(*side_ball);
  std::vector<double> gated(particles_.size());
  std::vector<double> log_likelihood(particles_.size());
  double best = -std::numeric_limits<double>::infinity();
  const double gate2 = parameters_.gate_sigma * parameters_.gate_sigma;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    gated[i] = measurement_.gated_sum(particles_[i].pose, prepared);
    log_likelihood[i] = measurement_.log_likelihood(gated[i]);
    if (side_ball) {
      log_likelihood[i] -= 0.5 * std::min(gate2, ball_squared_mahalanobis(particles_[i].pose, *side_ball));
    }
    best = std::max(best, log_likelihood[i]);
  }
  double average_fit = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    average_fit += particles_[i].weight * measurement_.fit(gated[i], prepared.size());
    particles_[i].weight *= std::exp(log_likelihood[i] - best);
  }
  normalise(particles_);
  if (parameters_.augmented) {
    w_slow_ = w_slow_ > 0.0 ? w_slow_ + parameters_.alpha_slow * (average_fit - w_slow_) : average_fit;
    w_fast_ = w_fast_ > 0.0 ? w_fast_ + parameters_.alpha_fast * (average_fit - w_fast_) : average_fit;
  }
  double sum_w2 = 0.0;
  for (const Particle& p : particles_) sum_w2 += p.weight * p.weight;
  const double ess = 1.0 / sum_w2;
  if (ess < parameters_.resample_ess_fraction * static_cast<double>(particles_.size()) ||
      parameters_.resample_ess_fraction >= 1.0 || injection_probability() > 0.0) {
    resample(prepared, side_ball);
  }
  last_estimate_ = estimate().pose;
  tracked_ = last_estimate_;
}

void Amcl::mirror_if_ball_disagrees(const BallSighting& ball) {
  const double gate2 = parameters_.gate_sigma * parameters_.gate_sigma;
  const field::FieldPose e = estimate().pose;
  // The estimate and its mirror image put the ball at f and -f: near the centre mark it tells nothing.
  const bool telling = 2.0 * e.to_field(ball.own_robot_m).norm() >= parameters_.mirror_min_ball_separation_m;
  const bool disagrees = telling && ball_squared_mahalanobis(e, ball) > gate2 &&
                         ball_squared_mahalanobis(e.mirrored(), ball) < parameters_.mirror_ball_fit_sigma2;
  ball_disagreements_ = disagrees ? ball_disagreements_ + 1 : 0;
  if (ball_disagreements_ < parameters_.mirror_after_sightings) return;
  ball_disagreements_ = 0;
  for (Particle& p : particles_) {
    if (uniform_(rng_) < parameters_.mirror_share) p.pose = p.pose.mirrored();
  }
  ++mirrorings_;
}

int Amcl::particle_count_target(std::vector<Particle>& pool) {
  if (!parameters_.kld_sampling) return parameters_.fixed_particles;
  // The pool is a low-variance sample of the posterior; taken in a random order its first n are a
  // sample of it too, so KLD-sampling adds them one by one until n reaches the bound of its bins.
  std::shuffle(pool.begin(), pool.end(), rng_);
  std::unordered_set<std::int64_t> bins;
  int n = 0;
  for (const Particle& p : pool) {
    bins.insert(kld_bin(p.pose, parameters_.bin_xy_m, parameters_.bin_theta_rad));
    ++n;
    if (n >= parameters_.min_particles &&
        n >= kld_particle_bound(static_cast<int>(bins.size()), parameters_.kld_epsilon, parameters_.kld_z)) {
      break;
    }
  }
  return std::clamp(n, parameters_.min_particles, parameters_.max_particles);
}

std::optional<field::FieldPose> Amcl::pose_from_percept(const std::vector<PreparedPercept>& percepts) {
  std::vector<const PreparedPercept*> oriented;
  for (const PreparedPercept& p : percepts) {
    if (p.orientation_information > 0.0) oriented.push_back(&p);
  }
  if (oriented.empty()) return std::nullopt;
  const PreparedPercept& p =
      *oriented[std::min(oriented.size() - 1, static_cast<std::size_t>(uniform_(rng_) * oriented.size()))];
  const std::vector<field::FieldPoint>& candidates = field_.points_of(p.type);
  const field::FieldPoint& f = candidates[std::min(
      candidates.size() - 1, static_cast<std::size_t>(uniform_(rng_) * candidates.size()))];
  // An X looks the same under quarter turns: any of its four.
  const double turns = p.type == field::FeatureType::kXCross ? std::floor(4 * uniform_(rng_)) : 0.0;
  const double theta = field::wrap_angle_rad(f.orientation_rad + turns * field::kPi / 2 - p.orientation_rad);
  const double c = std::cos(theta), s = std::sin(theta);
  const Eigen::Vector2d r(c * p.position_m.x() - s * p.position_m.y(),
                          s * p.position_m.x() + c * p.position_m.y());
  const Eigen::Vector2d at = f.position_m - r;
  return field::FieldPose{at.x(), at.y(), theta};
}

field::FieldPose Amcl::injected_pose(const std::vector<PreparedPercept>& percepts,
                                     const std::optional<BallSighting>& ball) {
  std::optional<field::FieldPose> pose;
  if (uniform_(rng_) < parameters_.injection_from_percepts) pose = pose_from_percept(percepts);
  field::FieldPose r = pose ? *pose : random_pose();
  if (ball) {
    const field::FieldPose m = r.mirrored();
    if (ball_squared_mahalanobis(m, *ball) < ball_squared_mahalanobis(r, *ball)) r = m;
  } else if (parameters_.inject_keeps_side) {
    r = nearer_of_pose_and_mirror(r, last_estimate_, parameters_.inject_side_heading_m_per_rad);
  }
  return r;
}

void Amcl::resample(const std::vector<PreparedPercept>& percepts, const std::optional<BallSighting>& ball) {
  const int pool_size = parameters_.kld_sampling ? parameters_.max_particles : parameters_.fixed_particles;
  // Low-variance (systematic) resampling: one random offset, pool_size equally spaced pointers.
  std::vector<Particle> pool(static_cast<std::size_t>(pool_size));
  const double step = 1.0 / pool_size;
  double u = uniform_(rng_) * step;
  double cumulative = particles_.front().weight;
  std::size_t i = 0;
  for (int m = 0; m < pool_size; ++m) {
    while (u > cumulative && i + 1 < particles_.size()) cumulative += particles_[++i].weight;
    pool[m].pose = particles_[i].pose;
    u += step;
  }
  const int n = particle_count_target(pool);
  pool.resize(static_cast<std::size_t>(n));
  const double inject = injection_probability();
  for (Particle& p : pool) {
    p.weight = 1.0 / n;
    if (inject > 0.0 && uniform_(rng_) < inject) {
      p.pose = injected_pose(percepts, ball);
      ++last_injected_;
    }
  }
  particles_ = std::move(pool);
}

PoseEstimate Amcl::estimate() const {
  if (!tracked_)
    return main_cluster_estimate(particles_, parameters_.cluster_radius_m, parameters_.cluster_radius_rad);
  return tracked_cluster_estimate(particles_, parameters_.cluster_radius_m, parameters_.cluster_radius_rad,
                                  *tracked_, parameters_.cluster_switch_ratio);
}

double Amcl::quality() const {
  const double fit_ratio = w_slow_ > 0.0 ? std::min(1.0, w_fast_ / w_slow_) : 1.0;
  return estimate().cluster_weight * fit_ratio;
}

}  // namespace naoloop::amcl
