// When the GameController says where a robot is: the resets its localization takes from the game.
//
// A robot knows its pose on the field only up to the field's point symmetry; the game's rules break
// it (B-Human's and rUNSWift's practice):
//   initial   a robot starts a half (INITIAL) on a touchline of its own half, facing the field: the
//             filter starts around both touchline poses of the player (initial_touchline_poses);
//   re-entry  a penalised robot is put back on a touchline level with our penalty mark, facing into
//             the field: when this player's penalty ends, the filter starts around both re-entry
//             poses (amcl::penalty_reentry_poses).
// Anything else (READY, SET, PLAYING, a goal, FINISHED) keeps the filter as it is: the robot walks
// to its kick-off position by itself and the filter follows it.
#pragma once

#include <optional>
#include <vector>

#include "localization/field/field_dimensions.h"
#include "localization/field/field_pose.h"

namespace naoloop::self_locator {

enum class GamePhase { kInitial, kReady, kSet, kPlaying, kFinished, kStandby };

// What one GameController packet says that matters to the localization of one player.
struct GameView {
  GamePhase phase = GamePhase::kInitial;
  bool penalised = false;  // this player
};

enum class Reset { kInitial, kPenaltyReentry };
const char* reset_name(Reset reset);  // "initial", "penalty_reentry"

// The player's start poses (player 1..5) on both touchlines of our half, facing into the field:
// x = -length/2 + 0.5 m + 0.75 m (player - 1) (the keeper nearest its goal), y = +-width/2, theta
// = -+pi/2. Throws std::invalid_argument for a player outside 1..5.
std::vector<field::FieldPose> initial_touchline_poses(const field::FieldDimensions& field, int player);

// The resets a stream of GameController packets calls for, one packet at a time.
class GameResets {
 public:
  // The reset this packet calls for, if any: kInitial for the first packet in INITIAL and for every
  // change into INITIAL; kPenaltyReentry when this player's penalty has just ended (not in INITIAL,
  // where the initial poses apply).
  std::optional<Reset> on_packet(const GameView& view);

 private:
  std::optional<GameView> last_;
};

}  // namespace naoloop::self_locator
