// What `naoloop sim-team` and `naoloop bench-team` write: JSON of a run, and the PNG pictures.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "team/team_coordination/sim_team_run.h"

namespace naoloop::team_coordination {

// metrics_json of the run's SyncMetrics plus the run's own counters and times.
nlohmann::json sim_team_json(const SimTeamOptions& options, const SimTeamResult& result);
// formation_ready.png and formation_playing.png of the run in `dir` (created if needed); returns
// the paths written.
std::vector<std::string> write_formation_plots(const SimTeamResult& result, const std::string& dir,
                                               const std::string& prefix);

}  // namespace naoloop::team_coordination
