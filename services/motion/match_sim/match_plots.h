// The picture of a simulated match: the SPL field (platform/plot/spl_field.h) with every robot's
// true path (a line, the judge's truth) and its own localization's estimates (dots) in the robot's
// colour, its start marked with a circle. Field frame of match_world_config.h.
#pragma once

#include <string>
#include <vector>

#include "motion/match_sim/match_judge.h"
#include "team/team_sim/claims_timeline.h"

namespace naoloop::match_sim {

// Writes dir/paths.png (the directory must exist); returns its path. Throws std::runtime_error when
// it cannot be written.
std::string write_path_plot(const MatchVerdict& verdict, const std::string& dir);

// Writes dir/poses.csv: one row per paired estimate (robot, time_s, the estimate's x_m, y_m,
// heading_rad, the truth's at the same instant, the position error_m); returns its path.
std::string write_pose_table(const MatchVerdict& verdict, const std::string& dir);

// Writes dir/roles.png (the roles each robot claimed over time, the GameController's state on top:
// team_sim::draw_claims_timeline) and dir/roles.csv (per team cycle: time_s, state, then role_<k>
// for each robot, "none" while penalised); returns both paths.
std::vector<std::string> write_roles(const team_sim::ClaimsTimeline& roles, int robots,
                                     const std::string& dir);

}  // namespace naoloop::match_sim
