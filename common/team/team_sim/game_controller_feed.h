// The GameController of the simulation on the wire: twice a second a RoboCupGameControlData v18
// packet (spl/game_control_data.h, serialised and parsed as on the field) with the scripted state,
// the kicking team, our penalties, the goalkeeper it names (GameControllerModel::goalkeeper) and
// the team's remaining message budget. Our players numbered after `our_players` carry the
// substitute penalty (14), as the GameController shows robots that are not on the field. Each robot receives
// each packet through the channel model (channel_model.h) with the team channel's loss rate, so robots know
// the game only as late as the packets they got.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "team/spl/game_control_data.h"
#include "team/team_sim/channel_model.h"
#include "team/team_sim/game_script.h"

namespace naoloop::team_sim {

inline constexpr int kOurTeam = 1;
inline constexpr int kTheirTeam = 2;

struct GameControllerFeedConfig {
  double period_s = 0.5;  // GameController 3: 2 Hz
  double loss_rate = 0.0;
  std::uint64_t seed = 1;
  double game_duration_s = 600.0;       // secsRemaining counts down from this (one half, no second)
  int our_team = kOurTeam;              // the opponents are our_team + 1
  int our_players = team::kMaxPlayers;  // ours on the field: players after them are substitutes
};

// The feed of a run whose team channel has `loss_rate` and `channel_seed` (the GameController's
// packets lost at the same rate, drawn from their own stream), in one process and over DDS alike.
GameControllerFeedConfig feed_config_for(double loss_rate, std::uint64_t channel_seed, double game_duration_s,
                                         int our_team = kOurTeam);

// The packet of the simulated GameController now.
spl::GameControlData game_control_packet(const GameControllerModel& gc, double time_s, int budget_remaining,
                                         double game_duration_s, std::uint8_t packet_number,
                                         int our_team = kOurTeam, int our_players = team::kMaxPlayers);

class GameControllerFeed {
 public:
  explicit GameControllerFeed(GameControllerFeedConfig config, int players = team::kMaxPlayers);

  // At most one packet per period: [p] the bytes robot p receives this cycle (none if lost or not due).
  std::array<std::optional<std::vector<std::uint8_t>>, 6> step(const GameControllerModel& gc, double time_s,
                                                               std::uint64_t cycle, int budget_remaining);
  int packets() const { return packets_; }
  int lost() const { return model_.lost(); }

 private:
  GameControllerFeedConfig config_;
  ChannelModel model_;
  double next_s_ = 0.0;
  int packets_ = 0;
  std::vector<Delivery> scratch_;
};

}  // namespace naoloop::team_sim
