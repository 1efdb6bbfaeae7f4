#include "localization/mrpt_mcl/mrpt_mcl.h"

#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace naoloop::mrpt_mcl {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("mrpt_mcl: " + what);
}

mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motion_options(const MrptMotionNoise& n) {
  mrpt::obs::CActionRobotMovement2D::TMotionModelOptions o;
  o.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
  o.gaussianModel = {n.xy_per_m,      n.xy_per_rad,   n.theta_per_m,
                     n.theta_per_rad, n.min_std_xy_m, n.min_std_theta_rad};
  return o;
}

mrpt::bayes::CParticleFilter::TParticleFilterOptions filter_options(const MrptMclParameters& p) {
  mrpt::bayes::CParticleFilter::TParticleFilterOptions o;
  o.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
  // MRPT's KLD-sampling draws multinomially (it refuses any other method for a varying count).
  o.resamplingMethod = p.adaptive_sample_size ? mrpt::bayes::CParticleFilter::prMultinomial
                                              : mrpt::bayes::CParticleFilter::prSystematic;
  o.adaptiveSampleSize = p.adaptive_sample_size;
  o.BETA = p.resample_ess_beta;
  return o;
}

mrpt::slam::TKLDParams kld_options(const MrptMclParameters& p) {
  mrpt::slam::TKLDParams k;
  k.KLD_binSize_XY = p.kld_bin_xy_m;
  k.KLD_binSize_PHI = p.kld_bin_theta_rad;
  k.KLD_delta = p.kld_delta;
  k.KLD_epsilon = p.kld_epsilon;
  k.KLD_minSampleSize = static_cast<unsigned>(p.min_particles);
  k.KLD_maxSampleSize = static_cast<unsigned>(p.max_particles);
  return k;
}

}  // namespace

struct MrptMcl::Mrpt {
  mrpt::maps::CSimplePointsMap::Ptr map = mrpt::maps::CSimplePointsMap::Create();
  mrpt::slam::CMonteCarloLocalization2D pdf;
  mrpt::bayes::CParticleFilter filter;
  std::optional<mrpt::obs::CActionCollection> pending;
  mrpt::obs::CObservationPointCloud::Ptr last_observation;
};

void validate(const MrptMclParameters& p) {
  require(p.point_spacing_m > 0.0 && p.point_spacing_m <= 0.1, "point_spacing_m must be in (0, 0.1]");
  require(p.sigma_dist_m2 > 0.0, "sigma_dist_m2 must be positive");
  require(p.max_corr_distance_m > 0.0, "max_corr_distance_m must be positive");
  require(p.min_particles >= 1, "min_particles must be at least 1");
  require(p.max_particles >= p.min_particles, "max_particles must be at least min_particles");
  require(p.fixed_particles >= 1, "fixed_particles must be at least 1");
  require(p.resample_ess_beta > 0.0 && p.resample_ess_beta <= 1.0, "resample_ess_beta must be in (0, 1]");
  require(p.kld_bin_xy_m > 0.0 && p.kld_bin_theta_rad > 0.0, "the KLD bins must be positive");
  require(p.kld_delta > 0.0 && p.kld_delta < 1.0, "kld_delta must be in (0, 1)");
  require(p.kld_epsilon > 0.0, "kld_epsilon must be positive");
  const MrptMotionNoise& m = p.motion;
  require(m.xy_per_m >= 0.0 && m.xy_per_rad >= 0.0 && m.theta_per_m >= 0.0 && m.theta_per_rad >= 0.0 &&
              m.min_std_xy_m >= 0.0 && m.min_std_theta_rad >= 0.0,
          "the motion noise must not be negative");
}

std::vector<Eigen::Vector2d> field_paint_points(const field::FieldModel& field, double spacing_m) {
  std::vector<Eigen::Vector2d> out;
  for (const field::LineSegment& s : field.segments()) {
    const int n = std::max(1, static_cast<int>(std::ceil(s.length_m() / spacing_m)));
    for (int i = 0; i <= n; ++i) out.push_back(s.start_m + (s.end_m - s.start_m) * (double(i) / n));
  }
  const double r = field.centre_circle_radius_m();
  const int n = std::max(8, static_cast<int>(std::ceil(2 * field::kPi * r / spacing_m)));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * field::kPi * i / n;
    out.push_back(field.centre_circle_centre_m() + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  for (const field::FieldPoint& p : field.points_of(field::FeatureType::kPenaltyMark))
    out.push_back(p.position_m);
  out.push_back(field.centre_circle_centre_m());  // the centre mark
  return out;
}

MrptMcl::MrptMcl(const field::FieldModel& field, const MrptMclParameters& parameters, std::uint64_t seed)
    : field_(field), parameters_(parameters), mrpt_(std::make_unique<Mrpt>()) {
  validate(parameters_);
  // A fresh generator, not randomize(seed): that seeds the engine but keeps the normal
  // distribution's spare draw, so a run would depend on what ran before it in the process.
  mrpt::random::getRandomGenerator() =
      mrpt::random::CRandomGenerator(static_cast<std::uint32_t>(seed ^ (seed >> 32)));
  for (const Eigen::Vector2d& p : field_paint_points(field_, parameters_.point_spacing_m)) {
    mrpt_->map->insertPoint(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
  }
  mrpt_->map->likelihoodOptions.sigma_dist = parameters_.sigma_dist_m2;
  mrpt_->map->likelihoodOptions.max_corr_distance = parameters_.max_corr_distance_m;
  mrpt_->map->likelihoodOptions.decimation = 1;  // every percept
  mrpt_->pdf.options.metricMap = mrpt_->map;
  mrpt_->pdf.options.KLD_params = kld_options(parameters_);
  mrpt_->filter.m_options = filter_options(parameters_);
  const field::FieldDimensions& d = field_.dimensions();
  const double hx = d.half_length_m() + d.border_strip_m, hy = d.half_width_m() + d.border_strip_m;
  mrpt_->pdf.resetUniform(-hx, hx, -hy, hy, -field::kPi, field::kPi, particles_at_reset());
}

MrptMcl::~MrptMcl() = default;

int MrptMcl::particles_at_reset() const {
  return parameters_.adaptive_sample_size ? parameters_.max_particles : parameters_.fixed_particles;
}

void MrptMcl::reset_to(const std::vector<field::FieldPose>& poses, const amcl::PoseSpread& spread) {
  require(!poses.empty(), "reset_to needs at least one pose");
  std::vector<mrpt::math::TPose2D> spots;
  for (const field::FieldPose& p : poses) spots.emplace_back(p.x_m, p.y_m, p.theta_rad);
  const auto per_pose = static_cast<std::size_t>(std::max(1, particles_at_reset() / int(poses.size())));
  // MRPT's spread is the width of the box: twice the half-widths of PoseSpread.
  mrpt_->pdf.resetAroundSetOfPoses(spots, per_pose, 2 * spread.x_m, 2 * spread.y_m, 2 * spread.theta_rad);
  mrpt_->pending.reset();
}

void MrptMcl::reset_to_penalty_reentry() {
  reset_to(amcl::penalty_reentry_poses(field_.dimensions()), amcl::penalty_reentry_spread());
}

void MrptMcl::predict(const field::FieldPose& odometry_delta) {
  mrpt::obs::CActionRobotMovement2D action;
  action.computeFromOdometry(
      mrpt::poses::CPose2D(odometry_delta.x_m, odometry_delta.y_m, odometry_delta.theta_rad),
      motion_options(parameters_.motion));
  mrpt_->pending.emplace();
  mrpt_->pending->insert(action);
}

void MrptMcl::update(const std::vector<percepts::Percept>& percepts) {
  auto cloud = mrpt::maps::CSimplePointsMap::Create();
  for (const percepts::Percept& p : percepts) {
    require(p.position_m.allFinite(), "a percept's position is not finite");
    cloud->insertPoint(static_cast<float>(p.position_m.x()), static_cast<float>(p.position_m.y()), 0.0f);
  }
  auto observation = mrpt::obs::CObservationPointCloud::Create();
  observation->sensorLabel = "ground_percepts";
  observation->pointcloud = cloud;  // the robot frame: the sensor pose is the identity
  mrpt_->last_observation = observation;
  mrpt::obs::CSensoryFrame frame;
  if (!percepts.empty()) frame.insert(observation);
  const mrpt::obs::CActionCollection* action = mrpt_->pending ? &*mrpt_->pending : nullptr;
  if (action != nullptr || !percepts.empty()) {
    mrpt_->filter.executeOn(mrpt_->pdf, action, percepts.empty() ? nullptr : &frame);
  }
  mrpt_->pending.reset();
}

amcl::PoseEstimate MrptMcl::estimate() const {
  const auto [cov, mean] = mrpt_->pdf.getCovarianceAndMean();
  amcl::PoseEstimate e;
  e.pose = {mean.x(), mean.y(), field::wrap_angle_rad(mean.phi())};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e.covariance(r, c) = cov(r, c);
  }
  e.cluster_weight = 1.0;  // the whole cloud
  return e;
}

int MrptMcl::particle_count() const { return static_cast<int>(mrpt_->pdf.particlesCount()); }

std::vector<Eigen::Vector2d> MrptMcl::map_points() const {
  std::vector<Eigen::Vector2d> out(mrpt_->map->size());
  for (std::size_t i = 0; i < out.size(); ++i) mrpt_->map->getPoint(i, out[i].x(), out[i].y());
  return out;
}

std::vector<Eigen::Vector2d> MrptMcl::last_observation_points() const {
  if (!mrpt_->last_observation) return {};
  const mrpt::maps::CPointsMap& cloud = *mrpt_->last_observation->pointcloud;
  std::vector<Eigen::Vector2d> out(cloud.size());
  for (std::size_t i = 0; i < out.size(); ++i) cloud.getPoint(i, out[i].x(), out[i].y());
  return out;
}

}  // namespace naoloop::mrpt_mcl
