// The referee's hands in a simulated match: what a human referee does with the robots on the carpet,
// seeing the world as it is (the world's truth, like the judge; never given to a robot's software).
//   - A robot of ours that lies for pickup_after_s (fallen and not up again: the world's robots have
//     no get-up motion) is called out: the GameController penalises it for the half's penalty time
//     (SPL's request for pick-up).
//   - A robot whose penalty starts (called here or scripted by the half) is carried off and set down
//     standing at the penalty re-entry point: on a touchline level with our penalty mark, facing into
//     the field, on the side farther from the ball (where the robots' localization expects it back,
//     common/localization/self_locator/game_resets.h); where a robot stands already, 0.4 m further
//     from the halfway line along the touchline. It waits there until the penalty ends.
// Field frame of match_world_config.h.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "motion/match_world/match_world.h"

namespace naoloop::match_sim {

class MatchTeam;

struct RefereeConfig {
  double pickup_after_s = 10.0;  // lying this long: taken off
  double cycle_s = 0.012;        // the world's cycle
};

struct RefereeCounts {
  int pickups = 0;  // robots called out for lying
  int carried = 0;  // robots carried to the re-entry point (every penalty's start)
};

// The re-entry point on the touchline farther from the ball, or, where one of `occupied` (robots'
// places, x and y) stands within 0.35 m, the first free one 0.4 m further from the halfway line.
match_world::FieldPose penalty_reentry_point(double ball_y_m, const std::vector<Eigen::Vector2d>& occupied);

class MatchReferee {
 public:
  MatchReferee(int robots, const RefereeConfig& config);
  // After each world cycle (after the team's), with that cycle's truth: calls, then carries, as above.
  void on_cycle(const match_world::WorldTruth& truth, match_world::MatchWorld& world, MatchTeam& team);
  const RefereeCounts& counts() const { return counts_; }

 private:
  RefereeConfig config_;
  std::vector<double> lying_s_;
  std::vector<bool> penalised_;
  RefereeCounts counts_;
};

}  // namespace naoloop::match_sim
