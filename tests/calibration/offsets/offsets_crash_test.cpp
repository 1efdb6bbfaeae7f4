// A process killed (SIGKILL) while it writes a robot's offsets file leaves the old file or the new
// one, never a broken one: a forked writer rewrites the file in a loop and is killed at a random
// instant, again and again, and the file is read after every kill.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <random>
#include <thread>

#include "calibration/offsets/robot_offsets.h"
#include "support/process_helpers.h"

namespace naoloop::offsets {
namespace {

using test::read_text;

namespace fs = std::filesystem;

RobotOffsets offsets_version(std::uint32_t version, double scale) {
  RobotOffsets o;
  o.robot_id = "nao-crash";
  o.version = version;
  o.station_id = "laptop";
  o.session_id = "s" + std::to_string(version);
  o.stamp_ns = 1797000000000000000ull + version;
  for (std::size_t i = 0; i < o.joint_offset_rad.size(); ++i) {
    o.joint_offset_rad[i] = scale * (0.001 * static_cast<double>(i) - 0.01);
    o.joint_stddev_rad[i] = 1e-4 * static_cast<double>(i + 1);
  }
  o.camera_top_rpy_rad = {0.01 * scale, -0.02, 0.003};
  o.inertial_offset_rad = {0.002 * scale, -0.003};
  // Named estimates restate the joint offsets they name.
  for (std::size_t p = 0; p < 21; ++p) {
    o.parameters.push_back({std::string(robot::kJointNames[p]), o.joint_offset_rad[p], 1e-4});
  }
  o.samples = 18;
  o.accepted = true;
  o.verdict = "accepted";
  return o;
}

TEST(RobotOffsetsCrash, AWriterKilledMidWriteLeavesTheOldOrTheNewFile) {
  const fs::path dir = test::fresh_dir("offsets-crash");
  const fs::path path = dir / "offsets.yaml";
  const RobotOffsets old_offsets = offsets_version(1, 1.0);
  const RobotOffsets new_offsets = offsets_version(2, -2.0);
  const std::string old_text = to_yaml(old_offsets);
  const std::string new_text = to_yaml(new_offsets);
  save_offsets(path.string(), old_offsets);

  // Kill instants spread over about two writes, as long as one takes on this machine now (the
  // flush to disk dominates, and varies with the load), counted from the moment the writer says it
  // starts writing: a fork takes longer than a write, so instants counted from the fork would mostly
  // land before the first write.
  auto write_us = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    save_offsets(path.string(), old_offsets);
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0)
        .count();
  };
  long slowest_us = 0;
  for (int i = 0; i < 5; ++i) slowest_us = std::max<long>(slowest_us, write_us());
  std::mt19937 rng(20240611);  // the kill instants, reproducible for a given write time
  std::uniform_int_distribution<long> delay_us(0, std::clamp<long>(4 * slowest_us, 400, 2000000));
  constexpr int kMinKills = 80;
  constexpr int kMaxKills = 1000;
  int kills = 0;
  int mid_write = 0;  // kills that left a temporary file: they landed between create and rename
  int saw_old = 0;
  int saw_new = 0;
  bool on_disk_is_old = true;
  // At least kMinKills, more (up to kMaxKills) until both outcomes and several mid-write kills.
  for (int round = 0; round < kMaxKills; ++round) {
    if (round >= kMinKills && saw_old > 0 && saw_new > 0 && mid_write >= 3) break;
    ++kills;
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0) << "fork failed";
    if (pid == 0) {
      // The writer: the other version than the one on disk first, then alternating, until it is
      // killed; so every completed write changes the file.
      ::close(ready[0]);
      const char go = 1;
      if (::write(ready[1], &go, 1) != 1) ::_exit(4);
      try {
        for (std::uint64_t n = on_disk_is_old ? 0 : 1;; ++n) {
          save_offsets(path.string(), n % 2 == 0 ? new_offsets : old_offsets);
        }
      } catch (...) {
        ::_exit(3);
      }
    }
    ::close(ready[1]);
    char go = 0;
    const bool started = ::read(ready[0], &go, 1) == 1;
    ::close(ready[0]);
    const long delay = delay_us(rng);
    if (delay > 0) std::this_thread::sleep_for(std::chrono::microseconds(delay));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(started) << "the writer did not start";
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped on its own (status " << status << ")";

    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path() == path) continue;
      ++mid_write;
      fs::remove(entry.path());  // what a half-done write leaves: its temporary file, never the target
    }
    ASSERT_TRUE(fs::exists(path)) << "after kill " << round;
    const std::string text = read_text(path);
    const bool is_old = text == old_text;
    const bool is_new = text == new_text;
    ASSERT_TRUE(is_old || is_new) << "after kill " << round << " the file is neither version:\n" << text;
    RobotOffsets loaded;
    ASSERT_NO_THROW(loaded = load_offsets(path.string())) << "after kill " << round;
    EXPECT_EQ(loaded.version, is_old ? 1u : 2u);
    on_disk_is_old = is_old;
    saw_old += is_old ? 1 : 0;
    saw_new += is_new ? 1 : 0;
  }
  // The kills must really have hit writes in progress, and both outcomes must have occurred;
  // otherwise the test proved nothing.
  EXPECT_GE(mid_write, 3) << "of " << kills << " kills";
  EXPECT_GT(saw_old, 0);
  EXPECT_GT(saw_new, 0);
  std::cout << kills << " kills (one write took up to " << slowest_us << " us): " << mid_write
            << " mid-write (temporary file left), old file " << saw_old << " times, new file " << saw_new
            << " times\n";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop::offsets
