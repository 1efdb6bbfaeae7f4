// What a team cares about, cycle by cycle, from the roles the robots claim for themselves
// and the GameController's truth (never given to the robots).
//
// Counted cycles: READY, SET and PLAYING; robots in play: those that decided (not penalised).
//   valid claims: in PLAYING exactly one robot claims Leader; the GameController's goalkeeper, when
//     in play, claims GoalKeeper; no role is claimed by two robots; the Defender is claimed when the
//     situation's task list, cut to the field players in play, holds it;
//   one Leader: PLAYING cycles with exactly one Leader claim; two-Leader episodes: runs of PLAYING
//     cycles with two or more (the longest, in seconds);
//   leader view sync: PLAYING cycles (two robots in play or more) in which every robot's assignment
//     names the same Leader;
//   re-convergence: from a GameController change (state, kicking team, a penalty or its end, the
//     goalkeeper it names) or a Leader switch (a robot newly claims Leader in PLAYING) to the first
//     cycle whose claims are valid and whose views agree (every robot the same assignment hash);
//     events still open at the end of the run are dropped.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/team_sim/team_world.h"

namespace naoloop::team_sim {

struct ValidityFigures {
  double valid_claims_rate = 1.0;
  double one_leader_rate = 1.0;
  double leader_view_sync = 1.0;
  double longest_two_leader_s = 0.0;
  double reconverge_p50_s = 0.0;  // NaN: no event closed
  double reconverge_p95_s = 0.0;
  int reconverge_events = 0;
  std::vector<double> reconverge_samples_s;  // every closed event's time
  int playing_cycles = 0;
};

class ValidityRecorder {
 public:
  ValidityRecorder(double cycle_s, team::Formation formation);

  void record(const team::GameInfo& game, const std::array<std::optional<team::Assignment>, 6>& decisions,
              const WorldTruth& truth);
  ValidityFigures finish() const;

 private:
  bool claims_valid(const team::GameInfo& game,
                    const std::array<std::optional<team::Assignment>, 6>& decisions,
                    const WorldTruth& truth) const;
  void note_events(const team::GameInfo& game,
                   const std::array<std::optional<team::Assignment>, 6>& decisions, const WorldTruth& truth);

  double cycle_s_;
  team::Formation formation_;
  double time_s_ = 0.0;
  int counted_ = 0, valid_ = 0, playing_ = 0, one_leader_ = 0, leader_sync_ = 0, leader_sync_counted_ = 0;
  int two_leader_run_ = 0, longest_two_leader_run_ = 0;
  bool have_previous_ = false;
  team::GameState previous_state_ = team::GameState::kInitial;
  bool previous_kickoff_ = false;
  std::uint32_t previous_penalised_ = 0;
  int previous_keeper_ = 0;
  std::array<bool, 6> was_leader_{};
  std::vector<double> open_events_s_;
  std::vector<double> reconverge_s_;
};

}  // namespace naoloop::team_sim
