#include "motion/match_world/match_world_config.h"

#include <cmath>
#include <string>

#include "platform/util/input_error.h"

namespace naoloop::match_world {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinPlayerDistanceM = 0.4;
constexpr double kMinBallDistanceM = 0.2;  // centre of a player to the ball's centre

void check_pose(const FieldPose& pose, const std::string& field) {
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.heading_rad)) {
    throw util::InputError("match world", field, "must be finite");
  }
  if (std::abs(pose.x_m) > 0.5 * kCarpetLengthM || std::abs(pose.y_m) > 0.5 * kCarpetWidthM) {
    throw util::InputError("match world", field, "is off the carpet (10.4 x 7.4 m around the centre spot)");
  }
}

double distance(const FieldPose& a, double x_m, double y_m) { return std::hypot(a.x_m - x_m, a.y_m - y_m); }

void check_walkers(const WalkerParameters& w) {
  if (!(w.speed_m_s > 0.0 && w.speed_m_s <= 0.5))
    throw util::InputError("match world", "walkers.speed_m_s", "must be in (0, 0.5] m/s");
  if (!(w.turn_rad_s > 0.0 && w.turn_rad_s <= 3.0))
    throw util::InputError("match world", "walkers.turn_rad_s", "must be in (0, 3] rad/s");
  if (!(w.stop_short_m >= 0.0 && w.stop_short_m <= 2.0))
    throw util::InputError("match world", "walkers.stop_short_m", "must be in [0, 2] m");
}

constexpr const char* kOpponentNames[] = {"none", "static", "walking"};

}  // namespace

const char* opponents_name(Opponents opponents) { return kOpponentNames[static_cast<int>(opponents)]; }

Opponents opponents_from_name(const std::string& name, const std::string& field) {
  for (const Opponents o : {Opponents::kNone, Opponents::kStatic, Opponents::kWalking}) {
    if (name == opponents_name(o)) return o;
  }
  throw util::InputError(field, "", "'" + name + "': must be none, static or walking");
}

std::vector<FieldPose> kickoff_poses(int robots) {
  if (robots < 1 || robots > kMaxRobots) {
    throw util::InputError("match world", "robots", "must be 1.." + std::to_string(kMaxRobots));
  }
  const std::vector<FieldPose> all = {
      {-4.2, 0.0, 0.0}, {-3.0, 1.0, 0.0}, {-3.0, -1.0, 0.0}, {-1.5, 0.6, 0.0}, {-0.9, -0.5, 0.0}};
  return std::vector<FieldPose>(all.begin(), all.begin() + robots);
}

std::vector<FieldPose> opponent_poses_of(const MatchWorldConfig& config) {
  if (config.opponents == Opponents::kNone) return {};
  if (!config.opponent_poses.empty()) return config.opponent_poses;
  std::vector<FieldPose> mirrored;
  for (const FieldPose& p : config.robots) mirrored.push_back({-p.x_m, -p.y_m, p.heading_rad + kPi});
  return mirrored;
}

void validate(const MatchWorldConfig& config) {
  physics::validate(config.physics);
  if (config.physics.floor_pitch_deg != 0.0 || config.physics.floor_roll_deg != 0.0) {
    throw util::InputError("match world", "physics.floor_pitch_deg/floor_roll_deg", "the field is flat: 0");
  }
  const int n = static_cast<int>(config.robots.size());
  if (n < 1 || n > kMaxRobots) {
    throw util::InputError("match world", "robots", "must be 1.." + std::to_string(kMaxRobots) + " poses");
  }
  std::vector<FieldPose> players = config.robots;
  const std::vector<FieldPose> opponents = opponent_poses_of(config);
  if (static_cast<int>(opponents.size()) > kMaxRobots) {
    throw util::InputError("match world", "opponent_poses", "at most " + std::to_string(kMaxRobots));
  }
  players.insert(players.end(), opponents.begin(), opponents.end());
  for (std::size_t i = 0; i < players.size(); ++i) {
    const std::string field = i < config.robots.size() ? "robots[" + std::to_string(i) + "]"
                                                       : "opponent_poses[" + std::to_string(i - n) + "]";
    check_pose(players[i], field);
    for (std::size_t j = 0; j < i; ++j) {
      if (distance(players[i], players[j].x_m, players[j].y_m) < kMinPlayerDistanceM) {
        throw util::InputError("match world", field, "is closer than 0.4 m to another player");
      }
    }
    if (distance(players[i], config.ball_x_m, config.ball_y_m) < kMinBallDistanceM) {
      throw util::InputError("match world", "ball_x_m/ball_y_m", "the ball is inside " + field);
    }
  }
  check_pose({config.ball_x_m, config.ball_y_m, 0.0}, "ball_x_m/ball_y_m");
  if (config.opponents == Opponents::kWalking) check_walkers(config.walkers);
  const BallParameters& b = config.ball;
  if (!(b.diameter_m > 0.0 && b.diameter_m < 0.5) || !(b.mass_kg > 0.0 && b.mass_kg < 1.0) ||
      !(b.rolling_friction_m >= 0.0 && b.rolling_friction_m < 0.1) ||
      !(b.sliding_friction > 0.0 && b.sliding_friction < 5.0)) {
    throw util::InputError("match world", "ball", "diameter 0..0.5 m, mass 0..1 kg, friction out of range");
  }
}

}  // namespace naoloop::match_world
