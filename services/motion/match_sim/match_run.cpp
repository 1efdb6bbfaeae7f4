#include "motion/match_sim/match_run.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "motion/match_sim/match_processes.h"
#include "motion/match_sim/match_team.h"
#include "motion/match_sim/world_image_publisher.h"
#include "motion/match_world/world_lola_server.h"
#include "platform/dds/participant.h"
#include "platform/launch/executable_dir.h"
#include "platform/launch/run_recording.h"
#include "platform/util/input_error.h"

namespace naoloop::match_sim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void check(const MatchOptions& o) {
  if (!(o.seconds >= 10.0 && o.seconds <= 3600.0))
    throw util::InputError("--seconds", "", "must be 10..3600");
  if (o.robots < 1 || o.robots > match_world::kMaxRobots)
    throw util::InputError("--robots", "", "must be 1..5");
  if (!(o.loss_rate >= 0.0 && o.loss_rate <= 1.0)) throw util::InputError("--loss", "", "must be 0..1");
}

// Player p's start pose of the rules' INITIAL: on the left touchline of our half, facing into the
// field (self_locator/game_resets.h's initial_touchline_poses, the first of the two).
match_world::FieldPose touchline_pose(int player) {
  return {-match_world::kFieldLengthM / 2 + 0.5 + 0.75 * (player - 1), match_world::kFieldWidthM / 2,
          -M_PI / 2};
}

match_world::MatchWorldConfig world_config(const MatchOptions& o) {
  match_world::MatchWorldConfig c;
  for (int p = 1; p <= o.robots; ++p) c.robots.push_back(touchline_pose(p));
  c.opponents = o.opponents;
  c.physics.seed = o.seed;
  return c;
}

std::string lola_dir_of(const MatchOptions& o) {
  const std::string dir =
      o.lola_dir.empty() ? "/tmp/naoloop-sim-match-" + std::to_string(::getpid()) : o.lola_dir;
  struct stat info {};
  if ((::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) || ::stat(dir.c_str(), &info) != 0 ||
      !S_ISDIR(info.st_mode))
    throw util::InputError("--lola-dir", "", "cannot create the directory '" + dir + "'");
  return dir;
}

void wait_discovered(const MatchTeam& team, const WorldImagePublisher& images,
                     const dds::RobotPoseReader& poses, const MatchOptions& o, const util::StopSignal& stop) {
  const auto start = Clock::now();
  while (
      !(team.discovered() && images.matched_readers() >= o.robots && poses.matched_writers() >= o.robots)) {
    if (seconds_since(start) > o.discovery_timeout_s)
      throw std::runtime_error("the robots' processes were not discovered within " +
                               std::to_string(o.discovery_timeout_s) + " s");
    if (stop.wait_for(std::chrono::milliseconds(50))) return;
  }
}

int robot_of(const std::string& id) {
  if (id.rfind("nao-", 0) != 0) return 0;
  try {
    return std::stoi(id.substr(4));
  } catch (const std::exception&) {
    return 0;
  }
}

// With calibration_station: the station up, every robot calibrated in turn (r.calibration).
std::unique_ptr<MatchCalibrationStation> calibrate_before_kick_off(const MatchOptions& o,
                                                                   const std::string& lola_dir,
                                                                   dds::Participant& participant,
                                                                   const util::StopSignal& stop,
                                                                   MatchResult& r) {
  if (!o.calibration_station) return nullptr;
  const auto start = Clock::now();
  MatchCalibrationConfig config{o.robots, o.seed, lola_dir + "/calibration", o.calibration_approach_rad,
                                launch::ChildDds{}};
  config.dds.domain_id = o.dds.domain_id;
  config.dds.profile = o.dds.profile;
  auto station = std::make_unique<MatchCalibrationStation>(config);
  r.calibration = station->calibrate_team(participant, stop);
  r.calibration_wall_s = seconds_since(start);
  return station;
}

}  // namespace

MatchResult run_match(const MatchOptions& o, const util::StopSignal& stop) {
  check(o);
  MatchResult r;
  launch::RunRecording recording("naoloop sim-match", launch::executable_dir(), o.record_file,
                                 launch::ChildDds::from(o.dds));
  match_world::MatchWorld world(world_config(o));
  dds::Participant participant(o.dds, "naoloop sim-match");
  std::vector<std::string> ids;
  for (int k = 1; k <= o.robots; ++k) ids.push_back(robot_id(k));
  WorldImagePublisher images(participant, world, ids,
                             {o.image_rate_hz, o.image_width_px, o.image_height_px, o.seed});
  MatchTeam team(participant, {o.robots, o.seconds, o.loss_rate, o.seed, 2.0});
  dds::RobotPoseReader poses(participant, dds::topics::kRobotPose);
  dds::BallEstimateReader balls(participant, dds::topics::kBallEstimate);
  dds::OdometryReader odometry(participant, dds::topics::kOdometry);
  MatchJudge judge(o.robots);
  MatchReferee referee(o.robots, {o.pickup_after_s, world.config().physics.cycle_s});

  match_world::WorldServerConfig server;
  server.lola_dir = lola_dir_of(o);
  server.cycles = static_cast<std::uint64_t>(std::lround(o.seconds / world.config().physics.cycle_s));
  server.real_time = true;  // the robots' services keep wall-clock timers
  server.pace = o.pace;
  server.wait_for_robots_s = o.discovery_timeout_s;
  server.progress_every_cycles =
      static_cast<std::uint64_t>(std::lround(10.0 / world.config().physics.cycle_s));
  match_world::validate(server, o.robots);
  const auto station = calibrate_before_kick_off(o, server.lola_dir, participant, stop, r);
  if (stop.requested()) {
    r.interrupted = true;
    return r;
  }

  const auto start = Clock::now();
  MatchProcessesConfig pc{o.robots,           server.lola_dir,       o.seed,
                          launch::ChildDds{}, team.relay_endpoint(), team.gc_return_endpoint()};
  pc.dds.domain_id = o.dds.domain_id;
  pc.dds.profile = o.dds.profile;
  MatchProcesses processes(pc);
  team.set_robot_ports(processes.gc_ports(), processes.team_ports());
  wait_discovered(team, images, poses, o, stop);
  processes.start_sensing(pc);

  r.setup_wall_s = seconds_since(start);
  std::vector<std::string> ended;  // checked every simulated second while the world runs
  server.after_cycle = [&](const match_world::MatchWorld& w) {
    if (w.cycle() % 83 == 0) ended = processes.ended();
    images.on_cycle(w);
    for (const msg::RobotPose& p : poses.take()) {
      judge.on_pose(robot_of(p.robot_id()), p, images.instants());
      team.note_pose(robot_of(p.robot_id()), p);
    }
    for (const msg::Odometry& m : odometry.take()) team.note_fallen(robot_of(m.robot_id()), m.fallen());
    for (const msg::BallEstimate& b : balls.take())
      judge.on_ball(robot_of(b.robot_id()), b, images.instants());
    team.on_cycle(w);
    const match_world::WorldTruth truth = w.truth();  // the cycle's, before any carry
    referee.on_cycle(truth, world, team);
    std::vector<bool> penalised;
    for (int p = 1; p <= o.robots; ++p) penalised.push_back(team.penalised(p));
    judge.on_cycle(truth, team.state() == team::GameState::kPlaying, penalised);
  };
  const match_world::WorldServerResult served =
      match_world::serve_match_world(server, world, stop, std::cout);
  const std::vector<std::string> after = processes.stop();
  r.crashed = ended.size() >= after.size() ? ended : after;  // sensing ends with its socket
  if (station) {
    if (const std::string gone = station->ended(); !gone.empty()) r.crashed.push_back(gone);
    station->stop();
  }
  r.recorded = recording.active() && recording.stop();
  r.processes = processes.count() + (station ? 1 : 0);                          // the station's solver
  for (const auto& c : served.robots) r.missed_cycles += c.missed + c.skipped;  // skipped: not read in time
  r.verdict = judge.verdict();
  r.referee = referee.counts();
  r.team = team.figures();
  r.roles = team.timeline();
  r.missed_decisions = team.missed_decisions();
  r.team_cycles = team.cycles();
  r.images = images.images_published();
  r.images_skipped = images.images_skipped();
  r.sim_s = served.simulated_s;
  r.wall_s = served.wall_s;
  r.interrupted = stop.requested() && served.cycles < server.cycles;
  return r;
}

nlohmann::ordered_json match_json(const MatchOptions& o, const MatchResult& r) {
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.verdict.robots.size(); ++k) {
    const RobotVerdict& v = r.verdict.robots[k];
    robots.push_back(
        {{"id", robot_id(static_cast<int>(k) + 1)},
         {"falls", v.falls},
         {"localization_rmse_m", v.rmse_m},
         {"localization_rmse_all_m", v.rmse_all_m},
         {"localization_rmse_upright_m", v.rmse_upright_m},
         {"fall_times_s", v.fall_times_s},
         {"poses", v.poses},
         {"poses_paired", v.poses_paired},
         {"distance_m", v.distance_m},
         {"ball_known_rate",
          v.ball_estimates_paired > 0 ? static_cast<double>(v.ball_known) / v.ball_estimates_paired : 0.0},
         {"ball_rmse_m", v.ball_rmse_m}});
  }
  return {{"robots", robots},
          {"team",
           {{"valid_claims_rate", r.team.validity.valid_claims_rate},
            {"view_sync_rate", r.team.sync_rate},
            {"team_cycles", r.team_cycles},
            {"missed_decisions", r.missed_decisions},
            {"messages_sent", r.team.messages_sent}}},
          {"calibration", calibration_json(o.calibration_station ? "station" : "none", r.calibration)},
          {"ball",
           {{"touches", r.verdict.ball_touches},
            {"goals_for", r.verdict.goals_for},
            {"goals_against", r.verdict.goals_against}}},
          {"referee", {{"pickups", r.referee.pickups}, {"carried", r.referee.carried}}},
          {"crashed_processes", r.crashed},
          {"processes", r.processes},
          {"missed_cycles", r.missed_cycles},
          {"images", r.images},
          {"images_skipped", r.images_skipped},
          {"seed", o.seed},
          {"loss", o.loss_rate},
          {"opponents", match_world::opponents_name(o.opponents)},
          {"sim_s", r.sim_s},
          {"wall_s", r.wall_s},
          {"setup_wall_s", r.setup_wall_s},
          {"calibration_wall_s", r.calibration_wall_s},
          {"recording", o.record_file.empty()
                            ? nlohmann::ordered_json(nullptr)
                            : nlohmann::ordered_json{{"file", o.record_file}, {"finished", r.recorded}}},
          {"real_time_factor", r.sim_s / std::max(r.wall_s, 1e-9)}};
}

}  // namespace naoloop::match_sim
