// naoloop demo: the main job. Starts a simulated robot on this machine and shows its live streams.
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <mutex>

#include "command.h"
#include "dds/cli_options.h"
#include "dds/messages.h"
#include "executable_dir.h"
#include "robot/nao_joints.h"
#include "util/child_process.h"
#include "util/shutdown_signal.h"

namespace naoloop::cli {
namespace {

struct DemoOptions {
  dds::DdsFlags dds;
  std::string robot = "nao-1";
  double duration_s = 5.0;
  std::uint64_t seed = 1;
};

struct StreamStats {
  std::mutex mutex;
  long joint_samples = 0;
  long inertial_samples = 0;
  msg::JointState last_joints;
  msg::InertialState last_inertial;
};

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

int run_demo(const DemoOptions& options) {
  util::install_shutdown_handlers();
  const dds::DdsOptions dds_options = options.dds.resolve();
  std::cout << "naoloop demo: starting the simulated robot '" << options.robot << "' on DDS domain "
            << dds_options.domain_id << " (profile " << dds_options.profile << ")\n";
  util::ChildProcess sensing({executable_dir() + "/naoloop-sensing", "--robot", options.robot, "--seed",
                              std::to_string(options.seed), "--domain", std::to_string(dds_options.domain_id),
                              "--dds-profile", dds_options.profile},
                             /*capture_stdout=*/false);
  StreamStats stats;
  dds::Participant participant(dds_options, "naoloop-demo");
  dds::JointStateReader joints(participant, dds::topics::kJointState,
                               [&](const msg::JointState& m, const auto&) {
                                 std::lock_guard<std::mutex> lock(stats.mutex);
                                 if (m.robot_id() != options.robot) return;
                                 ++stats.joint_samples;
                                 stats.last_joints = m;
                               });
  dds::InertialStateReader inertial(participant, dds::topics::kInertialState,
                                    [&](const msg::InertialState& m, const auto&) {
                                      std::lock_guard<std::mutex> lock(stats.mutex);
                                      if (m.robot_id() != options.robot) return;
                                      ++stats.inertial_samples;
                                      stats.last_inertial = m;
                                    });
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  long last_joint = 0;
  long last_inertial = 0;
  bool any = false;
  const double period_s = 0.5;
  while (!util::shutdown_requested() && std::chrono::duration<double>(Clock::now() - start).count() < options.duration_s) {
    util::wait_for_shutdown(std::chrono::milliseconds(static_cast<int>(period_s * 1000)));
    if (!sensing.running()) throw std::runtime_error("naoloop-sensing exited early");
    std::lock_guard<std::mutex> lock(stats.mutex);
    const double joint_hz = (stats.joint_samples - last_joint) / period_s;
    const double inertial_hz = (stats.inertial_samples - last_inertial) / period_s;
    last_joint = stats.joint_samples;
    last_inertial = stats.inertial_samples;
    if (stats.joint_samples == 0) {
      std::cout << "  waiting for discovery ...\n";
      continue;
    }
    any = true;
    const auto& q = stats.last_joints.position_rad();
    std::cout << std::fixed << std::setprecision(1) << "  joint_state " << std::setw(5) << joint_hz
              << " Hz  inertial_state " << std::setw(5) << inertial_hz << " Hz  | HeadPitch "
              << std::setprecision(2) << q[robot::index(robot::Joint::kHeadPitch)] * kRadToDeg << " deg  LKneePitch "
              << q[robot::index(robot::Joint::kLKneePitch)] * kRadToDeg << " deg  torso roll "
              << stats.last_inertial.torso_roll_rad() * kRadToDeg << " pitch "
              << stats.last_inertial.torso_pitch_rad() * kRadToDeg << " deg  accel z "
              << stats.last_inertial.accel_m_s2()[2] << " m/s^2\n";
  }
  sensing.stop();
  std::cout << "naoloop demo: received " << stats.joint_samples << " joint and " << stats.inertial_samples
            << " inertial samples from " << options.robot << "\n";
  return any ? kOk : kFailed;
}

void add_demo_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DemoOptions>();
  auto* cmd = app.add_subcommand("demo", "run the main job: a simulated robot on this machine, over DDS");
  cmd->add_option("--robot", options->robot, "robot id of the simulated robot");
  cmd->add_option("--duration-s", options->duration_s, "how long to show the streams")->check(CLI::Range(0.5, 3600.0));
  cmd->add_option("--seed", options->seed, "seed of the simulated robot");
  options->dds.add_to(*cmd);
  cmd->callback([options, &exit_code] { exit_code = run_demo(*options); });
}

}  // namespace

NAOLOOP_REGISTER_COMMAND(demo, add_demo_command);

}  // namespace naoloop::cli
