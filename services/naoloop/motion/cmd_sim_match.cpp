// naoloop sim-match: one simulated match in which the robots run their real processes
// (services/motion/match_sim/match_run.h).
//
//   naoloop sim-match [--quick] [--seconds S] [--robots N] [--opponents none|static|walking] [--loss P]
//                     [--calibration none|station] [--calibration-approach-deg A] [--seed N]
//                     [--image-rate-hz R] [--image-width W]
//                     [--image-height H] [--json OUT] [--plots DIR] [--record F.mcap]
//                     [--lola-dir DIR] [DDS flags]
// --quick: 60 s, three robots. Prints the run's figures; --json writes them (OUT "-": stdout).
// --plots DIR: DIR/paths.png, every robot's true path and its localization's estimates; poses.csv,
// the estimates beside the truth; roles.png and roles.csv, the roles claimed over time.
// --calibration station: before kick-off the station calibrates every robot in turn over DDS and
// distributes the offsets (match_calibration.h). --opponents walking: the opponents walk towards the
// ball (match_world/walking_opponents.h). --record F.mcap: every topic of the run, the calibration
// included (naoloop record).
// Exit code: 0 done with no process crashed (and the recording finished), 1 a process crashed or
// the recording failed, 2 bad usage, 130 interrupted.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "command.h"
#include "motion/match_sim/match_plots.h"
#include "motion/match_sim/match_run.h"
#include "motion_commands.h"
#include "platform/dds/cli_options.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::cli {
namespace {

struct SimMatchOptions {
  match_sim::MatchOptions run;
  bool quick = false;
  std::string opponents = "none";
  std::string calibration = "none";
  double loss_percent = 0.0;
  double calibration_approach_deg = 2.0;
  std::string json_out;
  std::string plots_dir;
  dds::DdsFlags dds;
};

void resolve(SimMatchOptions& o, const CLI::App& cmd) {
  if (cmd.count("--calibration-approach-deg") > 0 && o.calibration != "station")
    throw util::InputError("--calibration-approach-deg", "", "only with --calibration station");
  if (!o.run.record_file.empty()) {
    const auto parent = std::filesystem::absolute(o.run.record_file).parent_path();
    if (!std::filesystem::is_directory(parent))
      throw util::InputError("--record", o.run.record_file,
                             "its directory " + parent.string() + " does not exist");
  }
  if (o.quick) {
    if (cmd.count("--seconds") == 0) o.run.seconds = 60.0;
    if (cmd.count("--robots") == 0) o.run.robots = 3;
  }
  o.run.opponents = match_world::opponents_from_name(o.opponents, "--opponents");
  o.run.calibration_station = o.calibration == "station";
  o.run.calibration_approach_rad = o.calibration_approach_deg * M_PI / 180.0;
  o.run.loss_rate = o.loss_percent / 100.0;
  o.run.dds = o.dds.resolve();
}

void print(const match_sim::MatchResult& r, const std::string& record_file, std::ostream& out) {
  out << std::fixed << std::setprecision(3) << "sim-match: " << r.sim_s << " s simulated in " << r.wall_s
      << " s wall (" << r.sim_s / std::max(r.wall_s, 1e-9) << " x real time; setup " << r.setup_wall_s
      << " s), missed cycles " << r.missed_cycles << ", crashed processes " << r.crashed.size() << " of "
      << r.processes << "\n";
  if (!r.calibration.robots.empty()) {
    out << "  calibration: " << r.calibration.robots_accepted << " of " << r.calibration.robots.size()
        << " robots accepted in " << r.calibration.seconds << " s simulated (" << r.calibration_wall_s
        << " s wall)\n";
  }
  for (std::size_t k = 0; k < r.verdict.robots.size(); ++k) {
    const auto& v = r.verdict.robots[k];
    out << "  robot " << k + 1 << ": falls " << v.falls << ", walked " << v.distance_m << " m, poses "
        << v.poses << " (" << v.poses_paired << " paired), localization RMSE " << v.rmse_m << " m playing ("
        << v.rmse_upright_m << " m standing), " << v.rmse_all_m << " m overall; ball known in "
        << v.ball_known << " of " << v.ball_estimates_paired << " frames, RMSE " << v.ball_rmse_m << " m\n";
  }
  out << "  team: valid claims " << r.team.validity.valid_claims_rate << ", view sync " << r.team.sync_rate
      << ", " << r.team_cycles << " cycles, " << r.missed_decisions << " decisions missed\n";
  out << "  ball: " << r.verdict.ball_touches << " touches, goals " << r.verdict.goals_for << ":"
      << r.verdict.goals_against << "\n";
  out << "  referee: " << r.referee.pickups << " robots taken off lying, " << r.referee.carried
      << " carried to the touchline for a penalty\n";
  for (const auto& c : r.crashed) out << "  crashed: " << c << "\n";
  if (!record_file.empty())
    out << "  recording: " << record_file << (r.recorded ? "" : " (not finished)") << "\n";
}

int run_sim_match(SimMatchOptions& o, const CLI::App& cmd) {
  resolve(o, cmd);
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  const match_sim::MatchResult r = match_sim::run_match(o.run, stop);
  std::ostream& out = o.json_out == "-" ? std::cerr : std::cout;
  print(r, o.run.record_file, out);
  if (!o.json_out.empty()) {
    const auto j = match_sim::match_json(o.run, r);
    if (o.json_out == "-") {
      std::cout << j.dump(2) << "\n";
    } else {
      std::ofstream file(o.json_out);
      file << j.dump(2) << "\n";
      if (!file) throw util::InputError("--json", o.json_out, "cannot write the file");
    }
  }
  if (!o.plots_dir.empty()) {
    std::filesystem::create_directories(o.plots_dir);
    out << "  wrote " << match_sim::write_path_plot(r.verdict, o.plots_dir) << "\n";
    out << "  wrote " << match_sim::write_pose_table(r.verdict, o.plots_dir) << "\n";
    for (const auto& path : match_sim::write_roles(r.roles, o.run.robots, o.plots_dir))
      out << "  wrote " << path << "\n";
  }
  if (r.interrupted) return kInterrupted;
  if (!o.run.record_file.empty() && !r.recorded) return kFailed;
  return r.crashed.empty() ? kOk : kFailed;
}

}  // namespace

void add_sim_match_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimMatchOptions>();
  auto* cmd = app.add_subcommand(
      "sim-match",
      "one simulated match: the match world in lockstep, on each robot its own processes (sensing on "
      "LoLA, field features, localization, team, stability with the preview walk, behaviour), the "
      "GameController's half and the lossy team channel");
  cmd->add_flag("--quick", o->quick, "60 s with three robots (unless --seconds / --robots say otherwise)");
  cmd->add_option("--seconds", o->run.seconds, "simulated seconds (the half's length)")
      ->check(CLI::Range(10.0, 3600.0));
  cmd->add_option("--robots", o->run.robots, "our robots")->check(CLI::Range(1, 5));
  cmd->add_option("--opponents", o->opponents,
                  "none; static: standing obstacles at our poses mirrored through the centre spot; "
                  "walking: the same, walking towards the ball at 0.15 m/s (turning at most 0.5 rad/s) "
                  "and stopping 0.25 m short of it, pushing whatever is in the way")
      ->check(CLI::IsMember({"none", "static", "walking"}));
  cmd->add_option("--loss", o->loss_percent, "team message loss per receiver, percent")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--calibration", o->calibration,
                  "none: the robots play with their hidden offsets uncorrected; station: before kick-off "
                  "the station calibrates every robot in turn over DDS (a simulated robot with that "
                  "robot's hidden offsets, the dense pose set) and distributes the accepted offsets to "
                  "the team")
      ->check(CLI::IsMember({"none", "station"}));
  cmd->add_option("--calibration-approach-deg", o->calibration_approach_deg,
                  "station: every leg and head joint reaches each pose from this far below, as naoloop "
                  "calibrate does (2); 0 moves straight to it (the world's robots have no gear backlash)")
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--seed", o->run.seed, "seed of the world, the channel and the robots' filters");
  cmd->add_option("--image-rate-hz", o->run.image_rate_hz, "camera images per camera per simulated second")
      ->check(CLI::Range(0.5, 30.0));
  cmd->add_option("--pace", o->run.pace,
                  "the world runs no faster than this times real time (lockstep; the services keep "
                  "wall-clock timers)")
      ->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--pickup-after-s", o->run.pickup_after_s,
                  "the referee takes a robot that lies this long off for a penalty, then puts it back on "
                  "the touchline (the robots have no get-up motion); 0: never (10)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_option("--image-width", o->run.image_width_px, "camera images' width in pixels")
      ->check(CLI::Range(32, 1280));
  cmd->add_option("--image-height", o->run.image_height_px, "camera images' height in pixels")
      ->check(CLI::Range(24, 960));
  cmd->add_option("--discovery-timeout-s", o->run.discovery_timeout_s,
                  "wait at most this long for the robots' processes to start")
      ->check(CLI::Range(5.0, 600.0));
  cmd->add_option("--plots", o->plots_dir,
                  "write paths.png (true and estimated paths), poses.csv, roles.png and roles.csv (the roles "
                  "claimed over time) here (created)");
  cmd->add_option(
      "--record", o->run.record_file,
      "record every topic of the run, the calibration included, into this MCAP file (naoloop record)");
  cmd->add_option("--lola-dir", o->run.lola_dir,
                  "directory of the robots' LoLA sockets (created; default /tmp/naoloop-sim-match-<pid>)");
  cmd->add_option("--json", o->json_out, "write the figures as JSON ('-': stdout)");
  o->dds.add_to(*cmd);
  cmd->callback([o, cmd, &exit_code] { exit_code = run_sim_match(*o, *cmd); });
}

}  // namespace naoloop::cli
