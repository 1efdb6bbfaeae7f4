// One simulated match (`naoloop sim-match`): the match world (common/motion/match_world) behind its
// LoLA sockets in lockstep, each robot's cameras on DDS (world_image_publisher.h), on each robot the
// software a NAO runs (match_processes.h), the GameController's half and the lossy team channel
// (match_team.h), and the judge (match_judge.h), for `seconds` of simulated time.
//
// Order: with record_file, naoloop record starts -> the world is built (the robots standing on their
// touchline start poses of the rules' INITIAL, self_locator/game_resets.h) -> with calibration_station, the
// station calibrates every robot in turn and keeps its solver up through the match (match_calibration.h) ->
// every process but sensing starts -> the match waits (at most discovery_timeout_s) until the robots'
// localization, team and field features are discovered
// -> the robots' naoloop-sensing start and connect to their sockets -> the world serves
// seconds / 12 ms cycles in lockstep -> every process is stopped (bounded waits, then killed) ->
// the recording is finished.
// Per world cycle (after the step): the cameras due, the team cycles due, the judge; the poses
// received are given to the judge and to the team's perceptions.
// Every wait is bounded; `stop` ends the run after the current cycle.
#pragma once

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motion/match_sim/match_calibration.h"
#include "motion/match_sim/match_judge.h"
#include "motion/match_sim/match_referee.h"
#include "motion/match_world/match_world_config.h"
#include "platform/dds/dds_options.h"
#include "platform/util/stop_signal.h"
#include "team/team_sim/claims_timeline.h"
#include "team/team_sim/sync_metrics.h"

namespace naoloop::match_sim {

struct MatchOptions {
  double seconds = 600.0;  // simulated
  int robots = 5;
  // none, static (standing at our poses mirrored) or walking towards the ball
  // (match_world/walking_opponents.h: 0.15 m/s, 0.5 rad/s, stopping 0.25 m short of the ball).
  match_world::Opponents opponents = match_world::Opponents::kNone;
  double loss_rate = 0.0;  // team channel, per receiver
  std::uint64_t seed = 1;
  // Before kick-off the station calibrates every robot and distributes the offsets over DDS
  // (match_calibration.h); false: the robots play with their hidden offsets uncorrected.
  bool calibration_station = false;
  double calibration_approach_rad = 2.0 * M_PI / 180.0;  // MatchCalibrationConfig::approach_rad
  double image_rate_hz = 5.0;
  int image_width_px = 320;
  int image_height_px = 240;
  // The world runs no faster than pace x real time: the robots' services keep wall-clock timers and
  // must answer every 12 ms LoLA frame; on a loaded machine a slower pace keeps them in time.
  double pace = 0.5;
  // The referee takes a robot off that lies this long (match_referee.h); 0: never.
  double pickup_after_s = 10.0;
  double discovery_timeout_s = 60.0;
  std::string lola_dir;  // empty: /tmp/naoloop-sim-match-<pid>
  // Every topic of the run, the station's calibration included, into this MCAP file (naoloop
  // record, from before the calibration until every process stopped); empty: no recording.
  std::string record_file;
  dds::DdsOptions dds;
};

struct MatchResult {
  MatchVerdict verdict;
  team_sim::SyncMetrics team;
  team_sim::ClaimsTimeline roles;  // every team cycle's claimed roles
  int missed_decisions = 0;
  std::uint64_t team_cycles = 0;
  std::uint64_t missed_cycles = 0;   // the world's: answers not in time, every robot summed
  std::vector<std::string> crashed;  // processes that ended before the end of the run
  int processes = 0;
  std::uint64_t images = 0;
  std::uint64_t images_skipped = 0;  // not renderable: a fallen robot's camera on the floor
  double sim_s = 0.0;
  double wall_s = 0.0;        // the world's cycles
  double setup_wall_s = 0.0;  // processes started until the first cycle
  MatchCalibrationResult calibration;
  double calibration_wall_s = 0.0;
  RefereeCounts referee;
  bool recorded = false;  // with record_file: the recorder finished the file
  bool interrupted = false;
};

// Throws util::InputError for bad options, std::runtime_error when the processes do not start.
MatchResult run_match(const MatchOptions& options, const util::StopSignal& stop);

// The JSON of `naoloop sim-match --json`.
nlohmann::ordered_json match_json(const MatchOptions& options, const MatchResult& result);

}  // namespace naoloop::match_sim
