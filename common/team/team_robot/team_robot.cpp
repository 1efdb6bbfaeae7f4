#include "team/team_robot/team_robot.h"

#include <stdexcept>
#include <string>

#include "team/team_robot/assigner_robot.h"
#include "team/team_robot/claims_team_robot.h"

namespace naoloop::team_robot {

std::unique_ptr<TeamRobot> make_team_robot(const TeamRobotConfig& config) {
  if (config.team_size < 1 || config.team_size > team::kMaxPlayers)
    throw std::invalid_argument("team size must be 1.." + std::to_string(team::kMaxPlayers) + ", got " +
                                std::to_string(config.team_size));
  if (config.player < 1 || config.player > config.team_size)
    throw std::invalid_argument("player must be 1.." + std::to_string(config.team_size) + ", got " +
                                std::to_string(config.player));
  if (config.method == team::AssignmentMethod::kClaims) return std::make_unique<ClaimsTeamRobot>(config);
  return std::make_unique<AssignerRobot>(config);
}

}  // namespace naoloop::team_robot
