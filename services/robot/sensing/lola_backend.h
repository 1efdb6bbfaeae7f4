// The sensing service's LoLA backend: a real NAO V6 (or `naoloop fake-lola`) behind LoLA's Unix
// socket (common/robot_io/lola). One MessagePack frame arrives every 12 ms; each is published and answered
// at once with the output of the one safety path (joint_safety.h).
//
// WRITES  naoloop/joint_state     (sensor_stream) every frame: calibrated and raw angles (offsets of
//                                 the stored file applied, as the sim backend), the targets sent,
//                                 the measured stiffness, currents, temperatures; `moving`
//         naoloop/inertial_state  (sensor_stream) every frame: LoLA's Angles (+ inertial offsets), gyro,
//                                 accelerometer (frames.h: +9.81 m/s^2 on z at rest)
//         naoloop/foot_pressure   (sensor_stream) every frame: the 8 FSRs in LoLA order, per-foot totals
//         naoloop/calibration_status  source "robot": moving, settled, aborted (as the sim backend)
//         All of one frame carry its sequence number and one stamp.
// READS   naoloop/calibration_command  (this robot's key): poses, executed by pose_executor.h
//         naoloop/calibration_offsets  (durable; this robot's key): stored, then applied
//         naoloop/joint_command        (this robot's key): the motion loop's targets, when no
//                                      calibration session drives the joints
//         naoloop/joint_state          (other writers of this robot's key: robot_id_guard.h)
// PARAMETERS (sensing_config.h: the shared fields and LolaBackendConfig)
//   robot_id     empty: RobotConfig's body id from the first frame
//   lola.socket_path  LoLA's socket (/tmp/robocup)
//   duration_s   stop after round(duration_s / 12 ms) frames (0: until the stop signal)
//   loop_stats_out  the LoLA cycle counts at exit (JSON)
//   cameras      "v4l2": the robot's two cameras (v4l2_cameras.h) are published with the LoLA
//                frames' robot id; anything else: no camera images from this process
// Cycle counts: a frame that arrives more than 1.5 cycles after the one before is late, and the
// whole cycles it skipped are missed (LoLA sends nothing for a cycle whose answer it did not get in
// time). Counted from the first frame; said on stderr every 10 s when they grew, at exit, and in
// loop_stats_out ("cycles", "late_cycles", "missed_cycles", "malformed_frames").
// The stop signal (SIGTERM / SIGINT): the safety path lowers the robot to its crouch and removes stiffness;
// the service ends after the frame that answered with stiffness 0.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "platform/dds/discovery_monitor.h"
#include "platform/dds/messages.h"
#include "platform/util/stop_signal.h"
#include "robot/sensing/calibration_command.h"
#include "robot/sensing/joint_safety.h"
#include "robot/sensing/pose_executor.h"
#include "robot/sensing/robot_backend.h"
#include "robot/sensing/robot_calibration_link.h"
#include "robot/sensing/robot_id_guard.h"
#include "robot/sensing/sample_publisher.h"
#include "robot/sensing/v4l2_cameras.h"
#include "robot_io/lola/frame_stream.h"

namespace naoloop::sensing {

inline constexpr double kLolaCycleS = 0.012;

struct LolaCycleCounts {
  std::uint64_t cycles = 0;  // frames received and answered
  std::uint64_t late = 0;
  std::uint64_t missed = 0;
  std::uint64_t malformed = 0;
  std::uint64_t answered_with_older = 0;  // while commands came, the frame's own command was late
};

class LolaBackend final : public RobotBackend, private CalibrationPoses {
 public:
  // Connects to LoLA (retrying until lola.connect_timeout_s or `stop`) and reads the first frame
  // (the robot id); then DDS. `stop` outlives the backend.
  LolaBackend(const dds::DdsOptions& dds_options, const SensingConfig& config, const util::StopSignal& stop);
  ~LolaBackend() override;

  // Answers every frame until `stop` (then crouch, stiffness 0) or duration_s. Returns the cycles.
  std::uint64_t run() override;
  const std::string& robot_id() const { return config_.robot_id; }

 private:
  struct Connection {
    std::unique_ptr<lola::FrameStream> stream;
    lola::SensorFrame first;
  };
  static Connection connect(const SensingConfig& config, const util::StopSignal& stop);
  static SensingConfig with_robot_id(SensingConfig config, const lola::SensorFrame& first);
  std::uint64_t answer_until_stopped();
  void answer_queued_frames();  // the frames that queued while DDS started: only the newest

  void on_joint_command(const msg::JointCommand& command);
  void on_calibration_command(const msg::CalibrationCommand& command);
  // CalibrationPoses, with mutex_ held: poses through pose_executor.h, then the safety path.
  void move_to_pose(const std::array<double, robot::kNumJoints>& joint_target_rad,
                    const std::array<double, robot::kNumJoints>& joint_approach_rad) override;
  void return_from_session() override;  // to the pose it stood in before the first pose
  bool pose_moving() const override;
  void cycle(const lola::SensorFrame& frame);
  // Publishes the frame's state; returns its sequence number.
  std::uint64_t publish(const lola::SensorFrame& frame);
  // With mutex_ held: waits up to command_wait_s for the command answering `sequence` while commands
  // come; counts the frames answered with an older one.
  void wait_for_command(std::unique_lock<std::mutex>& lock, std::uint64_t sequence);
  void report_counts(const char* when);
  void write_stats();

  const util::StopSignal& stop_;
  Connection connection_;
  SensingConfig config_;
  std::unique_ptr<V4l2Cameras> cameras_;  // opened before DDS: a missing device fails early
  JointSafety safety_;
  PoseExecutor poses_;
  LolaCycleCounts counts_;
  SafetyState reported_state_ = SafetyState::kWaitingForFirst;
  std::uint64_t sequence_ = 0;

  std::mutex mutex_;  // everything below, shared with the DDS callbacks
  std::optional<msg::JointCommand> newest_command_;
  std::condition_variable command_came_;
  std::chrono::steady_clock::time_point last_command_arrival_{};
  std::optional<std::uint64_t> applied_command_cycle_;
  std::array<double, robot::kNumJoints> session_start_{};  // the pose before the first calibration pose
  bool pending_release_ = false;
  bool reported_settled_ = true;

  dds::DiscoveryMonitor discovery_;
  dds::Participant participant_;
  RobotIdGuard robot_id_guard_;
  SamplePublisher samples_;  // joint state, inertial state, foot pressure
  dds::CameraImageWriter image_writer_;
  RobotCalibrationLink calibration_;  // statuses; stored and received offsets
  // Readers last: their callbacks use the members above.
  dds::CalibrationCommandReader calibration_reader_;
  dds::JointCommandReader command_reader_;
};

}  // namespace naoloop::sensing
