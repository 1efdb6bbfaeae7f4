#include "motion/match_world/world_lola_server.h"

#include <sys/stat.h>
#include <sys/un.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "platform/util/input_error.h"
#include "robot_io/fakes/fake_lola_robots.h"

namespace naoloop::match_world {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kLolaCycle(12);

std::chrono::milliseconds left_until(Clock::time_point deadline) {
  return std::max(std::chrono::milliseconds(0),
                  std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The sockets of the run and what each robot is said to be.
class Ports {
 public:
  Ports(const std::string& lola_dir, int robots) {
    for (int k = 1; k <= robots; ++k) {
      ports_.push_back(std::make_unique<fakes::LolaPort>(socket_path(lola_dir, k), "",
                                                         "naoloop sim-world robot " + std::to_string(k)));
      lola::RobotConfig config = fakes::fake_robot_config(body_id(k));
      config.head_id = head_id(k);
      configs_.push_back(config);
    }
  }
  std::size_t size() const { return ports_.size(); }
  fakes::LolaPort& operator[](std::size_t k) { return *ports_[k]; }
  const lola::RobotConfig& config(std::size_t k) const { return configs_[k]; }
  int connected() const {
    return static_cast<int>(
        std::count_if(ports_.begin(), ports_.end(), [](const auto& p) { return p->connected(); }));
  }

 private:
  std::vector<std::unique_ptr<fakes::LolaPort>> ports_;
  std::vector<lola::RobotConfig> configs_;
};

void wait_for_robots(Ports& ports, double wait_s, const util::StopSignal& stop) {
  const Clock::time_point end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s));
  while (!stop.requested() && Clock::now() < end && ports.connected() < static_cast<int>(ports.size())) {
    for (std::size_t k = 0; k < ports.size(); ++k) ports[k].accept(std::chrono::milliseconds(10));
  }
}

// One lockstep cycle: frames out, answers in (bounded), the world stepped.
void exchange_and_step(Ports& ports, MatchWorld& world, std::chrono::milliseconds timeout) {
  std::vector<bool> sent(ports.size(), false);
  for (std::size_t k = 0; k < ports.size(); ++k) {
    ports[k].accept(std::chrono::milliseconds(0));
    const int robot = static_cast<int>(k);
    sent[k] = ports[k].send(fakes::physics_sensor_frame(world.sensors(robot), ports.config(k)));
  }
  const Clock::time_point deadline = Clock::now() + timeout;
  for (std::size_t k = 0; k < ports.size(); ++k) {
    if (!sent[k]) continue;
    if (const auto answer = ports[k].answer(left_until(deadline))) {
      world.set_command(static_cast<int>(k), fakes::physics_command(*answer));
    }
  }
  world.step_cycle();
}

void print_progress(std::ostream& out, const MatchWorld& world, Ports& ports, double wall_s) {
  out << "sim-world: cycle " << world.cycle() << " (" << world.time_s() << " s simulated, "
      << world.time_s() / std::max(wall_s, 1e-9) << " x real time), robots connected " << ports.connected()
      << "/" << ports.size() << ", missed";
  for (std::size_t k = 0; k < ports.size(); ++k)
    out << " " << ports[k].counts().missed + ports[k].counts().skipped;
  out << std::endl;
}

void write_stats(const std::string& path, const WorldServerResult& result) {
  if (path.empty()) return;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const fakes::FakeLolaCounts& c : result.robots) {
    robots.push_back({{"frames", c.cycles},
                      {"answered", c.answered},
                      {"missed_cycles", c.missed + c.skipped},
                      {"skipped_frames", c.skipped},
                      {"skipped_before_first_answer", c.skipped_before_first_answer},
                      {"cycles_before_first_answer", c.before_first_answer},
                      {"malformed_answers", c.malformed},
                      {"clients", c.clients}});
  }
  const nlohmann::ordered_json doc = {{"cycles", result.cycles},
                                      {"simulated_s", result.simulated_s},
                                      {"wall_s", result.wall_s},
                                      {"robots", robots}};
  std::ofstream file(path);
  file << doc.dump(2) << "\n";
  if (!file) throw util::InputError("--stats-out", "", "cannot write " + path);
}

}  // namespace

std::string socket_path(const std::string& lola_dir, int robot) {
  return lola_dir + "/robot" + std::to_string(robot) + ".sock";
}

std::string body_id(int robot) { return "P000000000000000SIM" + std::to_string(robot); }

std::string head_id(int robot) { return "P00000000000000SIMH" + std::to_string(robot); }

void validate(const WorldServerConfig& config, int robots) {
  struct stat info {};
  if (config.lola_dir.empty() || ::stat(config.lola_dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    throw util::InputError("--lola-dir", "", "'" + config.lola_dir + "' is not a directory");
  }
  if (socket_path(config.lola_dir, robots).size() >= sizeof(sockaddr_un::sun_path)) {
    throw util::InputError("--lola-dir", "", "too long for a Unix socket's path (at most 96 characters)");
  }
  if (config.answer_timeout_cycles < 1 || config.answer_timeout_cycles > 1000) {
    throw util::InputError("--answer-timeout-cycles", "", "must be 1..1000");
  }
  if (!(config.pace >= 0.01 && config.pace <= 1.0)) throw util::InputError("--pace", "", "must be 0.01..1");
  if (!(config.wait_for_robots_s >= 0.0 && config.wait_for_robots_s <= 3600.0)) {
    throw util::InputError("--wait-for-robots-s", "", "must be 0..3600");
  }
}

WorldServerResult serve_match_world(const WorldServerConfig& config, MatchWorld& world,
                                    const util::StopSignal& stop, std::ostream& out) {
  validate(config, world.robot_count());
  Ports ports(config.lola_dir, world.robot_count());
  out << "sim-world: " << world.robot_count() << " robots serving " << socket_path(config.lola_dir, 1)
      << " .. " << socket_path(config.lola_dir, world.robot_count()) << std::endl;
  wait_for_robots(ports, config.wait_for_robots_s, stop);
  const std::chrono::milliseconds timeout = kLolaCycle * config.answer_timeout_cycles;
  const auto cycle = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(world.config().physics.cycle_s / config.pace));
  const Clock::time_point start = Clock::now();
  Clock::time_point next = start;
  const std::uint64_t first = world.cycle();
  while (!stop.requested() && (config.cycles == 0 || world.cycle() - first < config.cycles)) {
    exchange_and_step(ports, world, timeout);
    if (config.after_cycle) config.after_cycle(world);
    if (config.real_time) {
      next += cycle;
      if (Clock::now() - next > 10 * cycle) next = Clock::now();  // overloaded: no burst afterwards
      if (next > Clock::now()) stop.wait_for(next - Clock::now());
    }
    if (config.progress_every_cycles > 0 && (world.cycle() - first) % config.progress_every_cycles == 0) {
      print_progress(out, world, ports, seconds_since(start));
    }
  }
  WorldServerResult result;
  result.cycles = world.cycle() - first;
  result.simulated_s = static_cast<double>(result.cycles) * world.config().physics.cycle_s;
  result.wall_s = seconds_since(start);
  for (std::size_t k = 0; k < ports.size(); ++k) result.robots.push_back(ports[k].counts());
  write_stats(config.stats_out, result);
  return result;
}

}  // namespace naoloop::match_world
