// A timeline of the roles the robots claim for themselves: one row per player, one column per
// cycle coloured by the role it claims (grey: none or off the field), with the GameController's
// state as a strip on top — where two robots claim the Leader, or the keeper changes, shows at a
// glance. From an in-process run (in_process_run.h) or one over DDS (append_cycle per cycle).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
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

// One cycle: the game state and every robot's decision (empty: off the field).
void append_cycle(ClaimsTimeline& timeline, team::GameState state,
                  const std::array<std::optional<team::Assignment>, 6>& decisions);

// Runs `config` and records every cycle.
ClaimsTimeline record_claims_timeline(const InProcessConfig& config);

cv::Mat draw_claims_timeline(const ClaimsTimeline& timeline, const std::string& title);

}  // namespace naoloop::team_sim
