// The team on the SPL field as a foxglove.SceneUpdate in the field frame (idl/team.idl: origin at
// the centre, x towards the opponent goal, metres, radians), built from what the robots publish:
// - each robot (naoloop/team_state): an arrow at its pose, a label "<robot> #<player> <role>"
//   (with "fallen" or "penalised"), coloured by its role;
// - its target (naoloop/team_decision, the deciding robot's own player): a sphere and a line from
//   the robot to it;
// - the ball, as the robot that saw it last reports it;
// - the field's lines (9 x 6 m, the SPL rules' areas and centre circle), in every update so a
//   viewer that joins late sees them.
// Every update carries the whole scene; entity ids are "field", "ball", "robot/<id>" and
// "target/<id>".
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "team.h"

namespace naoloop::foxglove {

class FieldScene {
 public:
  // At most this many robots are shown; states of further ids are ignored (ids come off the wire).
  static constexpr std::size_t kMaxRobots = 32;

  void update(const msg::TeamState& state);
  void update(const msg::TeamDecision& decision);

  // The scene as foxglove.SceneUpdate JSON text, stamped `stamp_ns`.
  std::string scene_json(std::uint64_t stamp_ns) const;

 private:
  struct Robot {
    int player = 0;
    double x_m = 0, y_m = 0, theta_rad = 0;
    msg::TeamRole role = msg::TEAM_ROLE_NONE;
    bool fallen = false, penalised = false;
    bool has_target = false;
    double target_x_m = 0, target_y_m = 0;
  };
  Robot* robot(const std::string& robot_id);

  std::map<std::string, Robot> robots_;
  bool ball_known_ = false;
  double ball_x_m_ = 0, ball_y_m_ = 0;
  std::uint64_t ball_stamp_ns_ = 0;
};

}  // namespace naoloop::foxglove
