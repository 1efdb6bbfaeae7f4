#include "localization/self_locator/self_locator.h"

#include <stdexcept>
#include <string>

namespace naoloop::self_locator {

namespace {

SelfLocatorConfig checked(const SelfLocatorConfig& config) {
  if (config.player < 1 || config.player > 5) {
    throw std::invalid_argument("SelfLocator: player must be 1..5, got " + std::to_string(config.player));
  }
  return config;
}

}  // namespace

SelfLocator::SelfLocator(const field::FieldModel& field, const SelfLocatorConfig& config, std::uint64_t seed)
    : field_(field), config_(checked(config)), filter_(field, config.amcl, seed), grid_(field) {}

std::optional<Reset> SelfLocator::on_game(const GameView& view) {
  const std::optional<Reset> reset = resets_.on_packet(view);
  if (!reset) return reset;
  if (*reset == Reset::kInitial) {
    filter_.reset_to(initial_touchline_poses(field_.dimensions(), config_.player), config_.initial_spread);
    ++counters_.initial_resets;
  } else {
    filter_.reset_to_penalty_reentry();
    ++counters_.reentry_resets;
  }
  return reset;
}

void SelfLocator::on_odometry(const field::FieldPose& since_start, bool restarted) {
  if (restarted) {
    ++counters_.odometry_restarts;
    odometry_at_frame_ = since_start;
  }
  odometry_now_ = since_start;
}

field::FieldPose SelfLocator::take_motion() {
  if (!odometry_now_) return {};
  const field::FieldPose from = odometry_at_frame_.value_or(*odometry_now_);
  odometry_at_frame_ = odometry_now_;
  return from.delta_to(*odometry_now_);
}

void SelfLocator::on_frame(const std::vector<percepts::Percept>& percepts) {
  on_frame(percepts, amcl::FrameAngleVariances{});  // no prior: nothing corrected, nothing learned
}

void SelfLocator::on_frame(const std::vector<percepts::Percept>& percepts,
                           const amcl::FrameAngleVariances& variances,
                           const std::optional<amcl::BallSighting>& ball) {
  angles_.set_prior(variances);
  filter_.predict(take_motion());
  filter_.update(angles_.corrected(percepts), ball);
  ++counters_.frames;
  counters_.percepts += percepts.size();
  if (!angles_.active()) return;
  const amcl::PoseEstimate e = filter_.estimate();
  if (angles_.learn(percepts, e.pose, e.covariance, grid_) > 0) ++counters_.frames_learned_from;
}

void SelfLocator::reset_to(const std::vector<field::FieldPose>& poses, const amcl::PoseSpread& spread) {
  filter_.reset_to(poses, spread);
}

LocatorEstimate SelfLocator::estimate() const {
  const amcl::PoseEstimate e = filter_.estimate();
  LocatorEstimate out;
  out.pose = e.pose;
  out.covariance = e.covariance;
  out.quality = filter_.quality();
  out.particle_count = static_cast<int>(filter_.particles().size());
  return out;
}

}  // namespace naoloop::self_locator
