// One run of `naoloop sim-team`: the team world of common/team/team_sim, five naoloop-team processes
// over DDS, the GameController's packets and the team channel (team_relay.h) on 127.0.0.1, in
// lockstep per team cycle.
//
// Cycle k: the relay delivers the team messages due at k -> GameController packets (team_sim's
// GameControllerFeed: 2 Hz, the keeper named, each robot's copy lost at the team channel's rate, as
// in the in-process team) to each robot's GameController port -> each
// robot's TeamPerception k on DDS -> wait (at most decision_timeout_s) for every robot's TeamDecision
// of cycle k -> the relay collects the team messages sent in k -> the metrics record k -> the world
// moves every robot towards its own decided target. A robot that misses a cycle keeps its last
// decision for the world and is counted (missed_decisions).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/util/stop_signal.h"
#include "team/core/roles.h"
#include "team/team_sim/claims_timeline.h"
#include "team/team_sim/in_process_run.h"
#include "team/team_sim/sync_metrics.h"

namespace naoloop::team_coordination {

enum class SimTeamScenario {
  kGame,     // team_sim's default_script: kick-offs for both teams, a fall, penalties
  kKickoff,  // initial, ready, set, then PLAYING on our kick-off to the end (the Palang scenario)
};

// initial (2 s), ready (to 22 s), set (to 27 s), playing on our kick-off until duration_s.
team_sim::GameScript kickoff_script(double duration_s);

struct SimTeamOptions {
  team::AssignmentMethod method = team::AssignmentMethod::kPostsRoles;
  SimTeamScenario scenario = SimTeamScenario::kGame;
  double seconds = 150.0;     // simulated duration (default_script: 100 s or more)
  double loss_percent = 0.0;  // per receiver
  int delay_cycles = 0;
  std::uint64_t seed = 1;
  bool opponents = true;
  double budget_per_minute = 60.0;  // SPL: 1200 messages in 20 minutes
  int team = 5;                     // our team number; the opponents are team + 1
  double decision_timeout_s = 2.0;  // per cycle
  double discovery_timeout_s = 30.0;
  std::string team_bin;  // naoloop-team (default: beside naoloop)
  dds::DdsOptions dds;
};

struct SimTeamResult {
  team_sim::SyncMetrics metrics;
  std::optional<team_sim::FieldSnapshot> end_of_ready;
  std::optional<team_sim::FieldSnapshot> early_playing;
  std::uint64_t cycles = 0;
  int missed_decisions = 0;
  int hash_mismatches = 0;      // published hash != hash of the published roles and tasks
  int over_budget = 0;          // messages the relay refused beyond the budget
  int messages_lost = 0;        // receptions lost by the channel
  int gc_packets = 0;           // the GameController's packets (each to every robot unless lost)
  int gc_packets_lost = 0;      // robot copies lost by the channel
  int relay_dropped = 0;        // team messages the relay refused as invalid
  double run_time_s = 0.0;      // wall clock, processes started to stopped
  double setup_time_s = 0.0;    // until every robot was discovered
  std::string robot_summaries;  // the robots' last stdout lines (counters), one per line
  // What the robots claimed in PLAYING: robot-cycles per role name, cycles in which some robot was
  // Palang, and how many different players were Leader.
  std::map<std::string, int> playing_role_cycles;
  int palang_cycles = 0;
  int leader_players = 0;
  team_sim::ClaimsTimeline timeline;  // every robot's claimed role, cycle by cycle
};

struct SimTeamInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws SimTeamInterrupted once `stop` is requested (the robots' processes are stopped).
SimTeamResult run_sim_team(const SimTeamOptions& options, const util::StopSignal& stop);

}  // namespace naoloop::team_coordination
