#include "team/team_coordination/sim_team_run.h"

#include <array>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <vector>

#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"
#include "platform/launch/executable_dir.h"
#include "platform/launch/service_launch.h"
#include "platform/util/child_process.h"
#include "team/core/formation.h"
#include "team/spl/udp_socket.h"
#include "team/team_coordination/team_wire.h"
#include "team/team_sim/game_controller_feed.h"
#include "team/team_sim/team_relay.h"
#include "team/team_sim/team_world.h"

namespace naoloop::team_coordination {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
constexpr int kPlayers = 5;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string robot_id(int player) { return "nao-" + std::to_string(player); }

struct Robot {
  std::unique_ptr<util::ChildProcess> process;
  spl::Endpoint gc;
  spl::Endpoint team;
};

// The robots' processes: each binds free ports and says which on its first stdout line; the relay
// learns their team ports.
std::array<Robot, kPlayers + 1> start_robots(const SimTeamOptions& o, const spl::UdpSocket& gc_socket,
                                             team_sim::TeamRelay& relay) {
  launch::TeamLaunch robot_launch;
  robot_launch.program = o.team_bin;
  robot_launch.team = o.team;
  robot_launch.method = team::method_name(o.method);
  robot_launch.bind = "127.0.0.1";
  robot_launch.return_port = gc_socket.local().port;
  robot_launch.team_dest = relay.local().to_string();
  robot_launch.dds = launch::ChildDds::from(o.dds);
  const std::string bin = launch::executable_dir();
  std::array<Robot, kPlayers + 1> robots;
  for (int p = 1; p <= kPlayers; ++p) {
    robot_launch.robot = robot_id(p);
    robot_launch.player = p;
    robots[p].process = std::make_unique<util::ChildProcess>(robot_launch.argv(bin), true, false);
  }
  std::vector<spl::Endpoint> team_ports;
  for (int p = 1; p <= kPlayers; ++p) {
    const auto line = robots[p].process->read_line(20000ms);
    if (!line)
      throw std::runtime_error("naoloop-team player " + std::to_string(p) + " did not start (" +
                               robots[p].process->how_it_ended() + ")");
    const auto ready = nlohmann::json::parse(*line);
    robots[p].gc = spl::Endpoint{"127.0.0.1", ready.at("gc_port").get<std::uint16_t>()};
    robots[p].team = spl::Endpoint{"127.0.0.1", ready.at("team_port").get<std::uint16_t>()};
    team_ports.push_back(robots[p].team);
  }
  relay.set_robots(team_ports);
  return robots;
}

// Until every robot reads the perceptions and writes its decisions.
void wait_for_team(dds::TeamPerceptionWriter& perception_writer, dds::TeamDecisionReader& decision_reader,
                   double discovery_timeout_s, Clock::time_point start, const util::StopSignal& stop) {
  while (perception_writer.matched_readers() < kPlayers || decision_reader.matched_writers() < kPlayers) {
    if (seconds_since(start) > discovery_timeout_s)
      throw std::runtime_error("the team processes were not discovered within " +
                               std::to_string(discovery_timeout_s) + " s (" +
                               std::to_string(perception_writer.matched_readers()) + " readers, " +
                               std::to_string(decision_reader.matched_writers()) + " writers)");
    if (stop.wait_for(20ms)) throw SimTeamInterrupted("interrupted while the team processes start");
  }
}

// Every robot's TeamDecision of cycle k, waiting at most timeout_s; counts the missed ones and the
// decisions whose hash is not that of their roles and tasks.
std::array<std::optional<team::Assignment>, 6> collect_decisions(dds::TeamDecisionReader& decision_reader,
                                                                 std::uint64_t k, double timeout_s,
                                                                 SimTeamResult& result) {
  std::array<std::optional<team::Assignment>, 6> decided{};
  int answered = 0;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (answered < kPlayers && Clock::now() < deadline) {
    decision_reader.wait_for_data(0.05);
    for (const auto& d : decision_reader.take()) {
      const int p = d.player();
      if (d.cycle() != k || p < 1 || p > kPlayers || decided[p]) continue;
      decided[p] = team_coordination::decision_from_wire(d);
      if (decided[p]->hash() != d.hash()) ++result.hash_mismatches;
      ++answered;
    }
  }
  result.missed_decisions += kPlayers - answered;
  return decided;
}

// This cycle's GameController packets (team_sim's feed: 2 Hz, each robot's copy lost at the team
// channel's rate) to the robots' GameController ports.
void send_game_control(team_sim::GameControllerFeed& feed, const team_sim::TeamWorld& world,
                       int budget_remaining, const std::array<Robot, kPlayers + 1>& robots,
                       spl::UdpSocket& gc_socket) {
  const auto packets = feed.step(world.game_controller(), world.time_s(), world.cycle(), budget_remaining);
  for (int p = 1; p <= kPlayers; ++p) {
    if (packets[static_cast<std::size_t>(p)])
      gc_socket.send_to(robots[p].gc, *packets[static_cast<std::size_t>(p)]);
  }
}

// The robots' decisions as the world moves them: a robot that missed the cycle keeps its last one.
std::array<std::optional<team::Assignment>, 6> apply_decisions(
    const team_sim::TeamWorld& world, const std::array<std::optional<team::Assignment>, 6>& decided,
    std::array<std::optional<team::Assignment>, 6>& last_assignment,
    team_sim::TeamDecisions& world_decisions) {
  std::array<std::optional<team::Assignment>, 6> in_play{};
  for (int p = 1; p <= kPlayers; ++p) {
    if (decided[p]) last_assignment[p] = decided[p];
    // A penalised robot keeps deciding but is out of play (as in team_sim's in-process run).
    if (world.truth().ours[p].penalised || !last_assignment[p]) {
      world_decisions[p] = {};
      continue;
    }
    in_play[p] = last_assignment[p];
    world_decisions[p].role = last_assignment[p]->role_of_player[p];
    world_decisions[p].target = last_assignment[p]->target_of_player[p];
  }
  return in_play;
}

// Where the game is, for the pictures (end of ready, 3 s into playing) and the leaders.
struct GamePhase {
  bool seen_set = false;
  bool seen_playing = false;
  double playing_start_s = -1.0;
  std::set<int> leaders;
};

// What the robots claimed in PLAYING, and the snapshots of the run's pictures.
void record_cycle(const team_sim::TeamWorld& world, const team_sim::TeamDecisions& world_decisions,
                  const std::array<std::optional<team::Assignment>, 6>& in_play, GamePhase& phase,
                  SimTeamResult& result) {
  const auto info = world.game_info();
  if (info.state == team::GameState::kPlaying) {
    bool palang = false;
    for (int p = 1; p <= kPlayers; ++p) {
      if (!in_play[p]) continue;
      const team::Role role = in_play[p]->role_of_player[p];
      ++result.playing_role_cycles[team::role_name(role)];
      if (role == team::Role::kPalang) palang = true;
      if (role == team::Role::kLeader) phase.leaders.insert(p);
    }
    if (palang) ++result.palang_cycles;
  }

  team_sim::FieldSnapshot snapshot;
  snapshot.time_s = world.time_s();
  snapshot.game = info;
  snapshot.truth = world.truth();
  for (int p = 1; p <= kPlayers; ++p) {
    snapshot.claimed[p] = world_decisions[p].role;
    snapshot.target[p] = world_decisions[p].target;
    snapshot.has_target[p] = in_play[p].has_value();
  }
  if (info.state == team::GameState::kReady && !phase.seen_set) result.end_of_ready = snapshot;
  if (info.state == team::GameState::kSet) phase.seen_set = true;
  if (info.state == team::GameState::kPlaying && !phase.seen_playing) {
    phase.seen_playing = true;
    phase.playing_start_s = world.time_s();
  }
  if (phase.seen_playing && !result.early_playing && world.time_s() >= phase.playing_start_s + 3.0)
    result.early_playing = snapshot;
}

// Stops the robots; their last stdout lines (counters), one per line.
std::string stop_robots(std::array<Robot, kPlayers + 1>& robots) {
  std::string summaries;
  for (int p = 1; p <= kPlayers; ++p) robots[p].process->stop(15, 5000ms);
  for (int p = 1; p <= kPlayers; ++p) {
    std::string last;
    while (auto line = robots[p].process->read_line(200ms)) last = *line;
    summaries += last + "\n";
  }
  return summaries;
}

team_sim::WorldConfig world_config_for(const SimTeamOptions& o) {
  team_sim::WorldConfig w;
  w.seed = o.seed;
  w.opponents = o.opponents;
  w.script = o.scenario == SimTeamScenario::kKickoff ? kickoff_script(o.seconds)
                                                     : team_sim::default_script(o.seconds);
  return w;
}

// The team channel's seed: the in-process benchmark's for the same seed and loss.
std::uint64_t seed_of_channel(const SimTeamOptions& o) {
  return team_sim::channel_seed(o.seed, static_cast<int>(std::lround(o.loss_percent)));
}

team_sim::TeamRelayConfig relay_config_for(const SimTeamOptions& o, int budget) {
  team_sim::TeamRelayConfig r;
  r.team = o.team;
  r.loss_rate = o.loss_percent / 100.0;
  r.delay_cycles = o.delay_cycles;
  r.message_budget = budget;
  r.seed = seed_of_channel(o);
  return r;
}

}  // namespace

team_sim::GameScript kickoff_script(double duration_s) {
  team_sim::GameScript s;
  s.duration_s = duration_s;
  const auto state = [](double t, team::GameState st) {
    team_sim::GameEvent e;
    e.time_s = t;
    e.kind = team_sim::GameEventKind::kState;
    e.state = st;
    e.our_kickoff = true;
    return e;
  };
  s.events = {state(0.0, team::GameState::kInitial), state(2.0, team::GameState::kReady),
              state(22.0, team::GameState::kSet), state(27.0, team::GameState::kPlaying)};
  return s;
}

SimTeamResult run_sim_team(const SimTeamOptions& o, const util::StopSignal& stop) {
  if (o.seconds <= 0) throw std::invalid_argument("--seconds must be positive");
  SimTeamResult result;
  const auto start = Clock::now();

  const team_sim::WorldConfig world_config = world_config_for(o);
  team_sim::TeamWorld world(world_config);
  result.timeline.cycle_s = world_config.cycle_s;
  const int budget = static_cast<int>(o.budget_per_minute * o.seconds / 60.0 + 0.5);
  team_sim::TeamRelay relay(relay_config_for(o, budget));
  spl::UdpSocket gc_socket(spl::Endpoint{"127.0.0.1", 0});

  auto robots = start_robots(o, gc_socket, relay);

  dds::Participant participant(o.dds, "sim-team");
  dds::TeamPerceptionWriter perception_writer(participant, dds::topics::kTeamPerception);
  dds::TeamDecisionReader decision_reader(participant, dds::topics::kTeamDecision);
  wait_for_team(perception_writer, decision_reader, o.discovery_timeout_s, start, stop);
  result.setup_time_s = seconds_since(start);

  const team::Formation formation = team::load_formation("");
  team_sim::SyncMetricsRecorder recorder(world_config.cycle_s, 1.0, 0.3, formation.palang_duration_s);
  recorder.set_formation(formation);
  team_sim::GameControllerFeed feed(team_sim::feed_config_for(o.loss_percent / 100.0, seed_of_channel(o),
                                                              world_config.script.duration_s, o.team));
  team_sim::TeamDecisions world_decisions{};
  std::array<std::optional<team::Assignment>, 6> last_assignment{};
  GamePhase phase;

  while (!world.finished()) {
    if (stop.requested()) throw SimTeamInterrupted("interrupted at cycle " + std::to_string(world.cycle()));
    const std::uint64_t k = world.cycle();
    relay.deliver(k);

    send_game_control(feed, world, relay.budget_remaining(), robots, gc_socket);
    while (gc_socket.receive(0ms)) {
      // Return data: read and discarded (their validity is checked by the integration tests).
    }

    for (int p = 1; p <= kPlayers; ++p) {
      perception_writer.write(team_coordination::perception_to_wire(
          world.perception(p), robot_id(p), static_cast<std::uint32_t>(k), world.time_s()));
    }

    const auto decided = collect_decisions(decision_reader, k, o.decision_timeout_s, result);
    relay.collect(k);

    const auto in_play = apply_decisions(world, decided, last_assignment, world_decisions);
    const auto info = world.game_info();
    recorder.record(info, in_play, world.truth());
    team_sim::append_cycle(result.timeline, info.state, in_play);
    record_cycle(world, world_decisions, in_play, phase, result);

    world.step(world_decisions);
  }
  result.cycles = world.cycle();
  result.leader_players = static_cast<int>(phase.leaders.size());
  result.metrics = recorder.finish(relay.accepted(), budget, relay.bytes_accepted(), relay.over_budget());
  result.gc_packets = feed.packets();
  result.gc_packets_lost = feed.lost();
  result.over_budget = relay.over_budget();
  result.messages_lost = relay.lost();
  result.relay_dropped = static_cast<int>(relay.drops().total());

  result.robot_summaries = stop_robots(robots);
  result.run_time_s = seconds_since(start);
  return result;
}

}  // namespace naoloop::team_coordination
