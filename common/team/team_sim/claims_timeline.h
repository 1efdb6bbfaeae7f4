// A timeline of the roles the robots claim for themselves: one row per player, one column per
// cycle coloured by the role it claims (grey: none or off the field), with the GameController's
// state as a strip on top — where two robots claim the Leader, or the keeper changes, shows at a
// glance. From an in-process run (in_process_run.h).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "team/core/roles.h"
#include "team/team_sim/in_process_run.h"

namespace naoloop::team_sim {

struct ClaimsTimeline {
  double cycle_s = 0.1;
  std::vector<team::GameState> state;              // per cycle
  std::vector<std::array<team::Role, 6>> claimed;  // per cycle, [player] (kNone: off the field)
  std::vector<int> leaders;                        // per cycle: robots claiming Leader
};

// Runs `config` and records every cycle.
ClaimsTimeline record_claims_timeline(const InProcessConfig& config);

cv::Mat draw_claims_timeline(const ClaimsTimeline& timeline, const std::string& title);

}  // namespace naoloop::team_sim
