// The sensing service's one configuration: what every robot backend shares, then one section per
// backend (sim, physics, lola). main.cpp fills it from the command line; each backend reads the
// shared fields and its own section (robot_backend.h), so nothing is copied field by field.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "robot/sensing/joint_safety.h"
#include "robot/sensing/pose_executor.h"

namespace naoloop::sensing {

enum class LoopClock { kRealtime, kLockstep };

// sim (sim_backend.h): the calibration template's robot with hidden offsets.
struct SimBackendConfig {
  std::string hidden_file;     // empty: hidden parameters drawn from the seed
  double backlash_deg = 0.15;  // joint backlash, hysteresis half-width
  double image_rate_hz = 5.0;  // rendered images per camera; 0: none
  int image_width_px = 640;
  int image_height_px = 480;
  std::string image_encoding = "yuv422";  // yuv422 | bgr8 | jpeg
};

// physics (physics_backend.h): a MuJoCo NAO on a floor.
struct PhysicsBackendConfig {
  LoopClock clock = LoopClock::kRealtime;
  double floor_pitch_deg = 0.0;  // positive: uphill along +x
  SafetyParameters safety;
  int truth_decimation = 4;  // a ground truth sample every 4 cycles (48 ms at 83.3 Hz)
  // Camera images of the SPL field (field_camera.h) per second per camera; 0: none. Resolution and
  // encoding: the shared sim.image_* fields.
  double field_image_rate_hz = 0.0;
  // Where the world frame (the floor under the initial torso, x along the initial heading) is on
  // the field (field frame: common/localization/field/README.md): x_m, y_m, theta_rad.
  std::array<double, 3> field_start{-3.0, 0.0, 0.0};
};

// lola (lola_backend.h): a NAO V6 (or `naoloop fake-lola`) behind LoLA's socket.
struct LolaBackendConfig {
  std::string socket_path = "/tmp/robocup";
  double connect_timeout_s = 10.0;  // LoLA starts with the robot: the socket may appear late
  SafetyParameters safety;
  PoseExecutorParameters poses;
  // Each frame's state is published first, then its answer waits up to this long for the joint
  // command of that very frame (the motion loop's answer within the cycle, as an in-process
  // framework gives it); past it the newest command goes out. Waited only while commands come (one
  // within the last kCommandStreamS). 0: answer at once with the newest command.
  double command_wait_s = 0.006;  // half of LoLA's 12 ms cycle
};

struct SensingConfig {
  std::string backend = "sim";  // sim | physics | lola (robot_backend_names(): those built)
  std::string robot_id;         // the key of every sample; lola: empty = RobotConfig's body id
  // Motion cycle rate; empty: the backend's own (sim 100 Hz, physics 83.3 Hz; lola: LoLA's 12 ms).
  std::optional<double> rate_hz;
  std::uint64_t seed = 1;      // sim: hidden offsets, noise; physics: sensor noise
  double duration_s = 0.0;     // 0: until stopped
  std::string config_dir;      // sim, lola: where the offsets are stored ($HOME/.naoloop/robot/<id>)
  std::string truth_out;       // test rig: sim the hidden parameters, physics the ground truth
  std::string loop_stats_out;  // physics, lola: loop figures as JSON at exit
  // How long the service listens for another publisher of its robot id before it publishes.
  double duplicate_check_s = 2.5;
  std::string cameras = "sim";  // "sim": rendered (sim backend) | "v4l2": the robot's (sim, lola)
  std::string cameras_config;   // v4l2: empty = config/robots/cameras.yaml

  SimBackendConfig sim;
  PhysicsBackendConfig physics;
  LolaBackendConfig lola;
};

}  // namespace naoloop::sensing
