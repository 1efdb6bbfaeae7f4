#include "motion/match_sim/match_processes.h"

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "motion/match_sim/world_image_publisher.h"
#include "motion/match_world/world_lola_server.h"
#include "platform/launch/executable_dir.h"

namespace naoloop::match_sim {

MatchProcesses::MatchProcesses(const MatchProcessesConfig& c) {
  const std::string bin = launch::executable_dir();
  std::vector<util::ChildProcess*> teams;
  for (int k = 1; k <= c.robots; ++k) {
    const std::string id = robot_id(k);
    launch::FieldFeaturesLaunch features;
    features.robot = id;
    features.dds = c.dds;
    start(id + " naoloop-field-features", features.argv(bin));
    launch::LocalizationLaunch localization;
    localization.robot = id;
    localization.player = k;
    localization.seed = c.seed + static_cast<std::uint64_t>(k);
    localization.dds = c.dds;
    start(id + " naoloop-localization", localization.argv(bin));
    launch::TeamLaunch team;
    team.robot = id;
    team.player = k;
    team.team = 1;  // team_sim::kOurTeam
    team.method = "claims";
    team.bind = "127.0.0.1";
    team.return_port = c.gc_return.port;
    team.team_dest = c.relay.to_string();
    team.dds = c.dds;
    start(id + " naoloop-team", team.argv(bin), true);
    teams.push_back(children_.back().process.get());
    launch::StabilityLaunch stability;
    stability.robot = id;
    stability.engine = "preview";
    stability.dds = c.dds;
    start(id + " naoloop-stability", stability.argv(bin));
    launch::BehaviourLaunch behaviour;
    behaviour.robot = id;
    behaviour.no_kick = true;  // the preview engine dribbles
    behaviour.dds = c.dds;
    start(id + " naoloop-behaviour", behaviour.argv(bin));
  }
  for (int k = 1; k <= c.robots; ++k) read_team_ports(*teams[static_cast<std::size_t>(k - 1)], k);
}

void MatchProcesses::start_sensing(const MatchProcessesConfig& c) {
  const std::string bin = launch::executable_dir();
  for (int k = 1; k <= c.robots; ++k) {
    launch::SensingLaunch sensing;
    sensing.robot = robot_id(k);
    sensing.backend = "lola";
    sensing.lola_socket = match_world::socket_path(c.lola_dir, k);
    // Its stored offsets: none at kick-off (the directory emptied), then only the station's over DDS.
    sensing.config_dir = c.lola_dir + "/" + robot_id(k);
    std::filesystem::remove_all(sensing.config_dir);
    sensing.dds = c.dds;
    start(robot_id(k) + " naoloop-sensing", sensing.argv(bin));
  }
}

MatchProcesses::~MatchProcesses() { stop(); }

void MatchProcesses::start(const std::string& name, const std::vector<std::string>& argv,
                           bool capture_stdout) {
  children_.push_back({name, std::make_unique<util::ChildProcess>(argv, capture_stdout, false)});
}

void MatchProcesses::read_team_ports(util::ChildProcess& team, int robot) {
  const auto line = team.read_line(std::chrono::milliseconds(30000));
  if (!line)
    throw std::runtime_error("naoloop-team of robot " + std::to_string(robot) + " did not start (" +
                             team.how_it_ended() + ")");
  const auto ready = nlohmann::json::parse(*line);
  gc_ports_.push_back(spl::Endpoint{"127.0.0.1", ready.at("gc_port").get<std::uint16_t>()});
  team_ports_.push_back(spl::Endpoint{"127.0.0.1", ready.at("team_port").get<std::uint16_t>()});
}

std::vector<std::string> MatchProcesses::ended() {
  std::vector<std::string> out;
  for (Child& c : children_) {
    if (!c.process->running()) out.push_back(c.name + ": " + c.process->how_it_ended());
  }
  return out;
}

std::vector<std::string> MatchProcesses::stop() {
  if (stopped_) return {};
  stopped_ = true;
  std::vector<std::string> crashed = ended();
  for (Child& c : children_) {
    if (c.process->running()) c.process->stop(2, std::chrono::milliseconds(5000));  // SIGINT
  }
  return crashed;
}

}  // namespace naoloop::match_sim
