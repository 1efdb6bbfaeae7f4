#include "team/team_coordination/sim_team_report.h"

#include <cmath>
#include <filesystem>

#include "team/team_sim/team_benchmark.h"
#include "team/team_sim/team_plots.h"

namespace naoloop::team_coordination {

nlohmann::json sim_team_json(const SimTeamOptions& o, const SimTeamResult& r) {
  nlohmann::json j = team_sim::metrics_json(r.metrics);
  for (const auto& [key, value] : team_sim::team_figures(r.metrics))
    j[key] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  j["method"] = team::method_name(o.method);
  j["loss_percent"] = o.loss_percent;
  j["seed"] = o.seed;
  j["seconds"] = o.seconds;
  j["transport"] = "dds";
  j["cycles"] = r.cycles;
  j["missed_decisions"] = r.missed_decisions;
  j["hash_mismatches"] = r.hash_mismatches;
  j["over_budget"] = r.over_budget;
  j["messages_lost"] = r.messages_lost;
  j["relay_dropped"] = r.relay_dropped;
  j["gc_packets"] = r.gc_packets;
  j["gc_packets_lost"] = r.gc_packets_lost;
  j["run_time_s"] = r.run_time_s;
  j["setup_time_s"] = r.setup_time_s;
  j["scenario"] = o.scenario == SimTeamScenario::kKickoff ? "kickoff" : "game";
  j["playing_role_cycles"] = r.playing_role_cycles;
  j["palang_cycles"] = r.palang_cycles;
  j["leader_players"] = r.leader_players;
  return j;
}

std::vector<std::string> write_formation_plots(const SimTeamResult& r, const std::string& dir,
                                               const std::string& prefix) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  const team::FieldGeometry field;
  if (r.end_of_ready) {
    const std::string path = dir + "/" + prefix + "formation_ready.png";
    team_sim::write_png(path, team_sim::draw_field_snapshot(*r.end_of_ready, field, "ready (end), over DDS"));
    written.push_back(path);
  }
  if (r.early_playing) {
    const std::string path = dir + "/" + prefix + "formation_playing.png";
    team_sim::write_png(path,
                        team_sim::draw_field_snapshot(*r.early_playing, field, "playing (+3 s), over DDS"));
    written.push_back(path);
  }
  return written;
}

}  // namespace naoloop::team_coordination
