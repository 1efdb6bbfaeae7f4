// The sensing service's physics backend: a MuJoCo NAO (common/motion/physics) driven over DDS.
//
// WRITES  naoloop/joint_state     (sensor_stream) every cycle: encoder angles (no offsets: version 0),
//                                 the applied targets (commanded_rad) and stiffness, currents, temperatures
//         naoloop/inertial_state  (sensor_stream) every cycle: torso angles as the NAO computes them, gyro,
//                                 accelerometer
//         naoloop/foot_pressure   (sensor_stream) every cycle: the 8 FSRs in LoLA order, per-foot totals
//         All three carry the cycle's sequence number and one stamp.
//         naoloop/camera_image    (image QoS; physics.field_image_rate_hz per camera, 0: none) what both
//                                 cameras see of the SPL field from the MuJoCo robot's head, placed on the
//                                 field at physics.field_start, through the robot's hidden camera offsets
//                                 (drawn from the seed as the template rig draws them; never published)
// READS   naoloop/joint_command   (command_stream; this robot's key): the targets, applied from the next
//                                 physics cycle; the first command per frame counts
//         naoloop/joint_state     (other writers of this robot's key: robot_id_guard.h)
//         naoloop/push_command    (reliable; this robot's key; push_subscriber.h): pushes, applied
//                                 before the step from their start cycle
// PARAMETERS (sensing_config.h: the shared fields and PhysicsBackendConfig)
//   physics.clock        realtime: a fixed-rate loop on absolute deadlines (clock_nanosleep,
//   CLOCK_MONOTONIC);
//                  each cycle applies the latest command, steps, publishes. A cycle whose previous frame
//                  had no answer before the cycle's start counts as missed.
//                lockstep: publish frame k, wait for the command answering frame k (bounded: 30 s for the
//                  first frame, which is published again every 0.2 s until answered; then 1 s, or one
//                  cycle while commands are missing), apply it, step. No answer in time counts as missed
//                  and the loop goes on. Same seed, same commands: the same run, bit for bit.
//   rate_hz      83.3 (LoLA's 12 ms) by default, or 100; 1/rate must be a whole number of 2 ms steps
//   seed         sensor noise
//   physics.floor_pitch_deg  an inclined floor (positive: uphill along +x)
//   duration_s   stop after round(duration_s x rate) cycles (simulated time; 0: until stopped)
//   truth_out    the test rig's ground truth summary at exit (truth_summary.h)
//   loop_stats_out  latency, missed cycles, jitter at exit (loop_stats.h)
// Every command passes the one safety path (joint_safety.h: limits, speed, stiffness ramps; when
// commands stop: hold 0.3 s, crouch over 1.0 s, stiffness to 0 over 1.0 s), its state said on stderr.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "localization/field/field_model.h"
#include "motion/physics/physics_robot.h"
#include "platform/dds/discovery_monitor.h"
#include "platform/dds/messages.h"
#include "platform/kinematics/nao_model.h"
#include "platform/util/stop_signal.h"
#include "robot/sensing/joint_safety.h"
#include "robot/sensing/loop_stats.h"
#include "robot/sensing/push_subscriber.h"
#include "robot/sensing/robot_backend.h"
#include "robot/sensing/robot_id_guard.h"
#include "robot/sensing/sample_publisher.h"
#include "robot/sensing/sim_camera_stream.h"
#include "robot/sensing/truth_summary.h"

namespace naoloop::sensing {

inline constexpr double kPhysicsRateHz = 1.0 / 0.012;  // the default of rate_hz, as LoLA

// config.rate_hz, or the physics backend's default.
double physics_rate_hz(const SensingConfig& config);

// The physics cycle for a rate: 1/rate_hz rounded to whole 2 ms steps; throws util::InputError
// (--rate-hz) when the rate is not within 0.5 % of such a cycle.
double physics_cycle_s(double rate_hz);

class PhysicsBackend final : public RobotBackend {
 public:
  // `stop` outlives the backend: it ends the robot-id check's wait and run() at once.
  PhysicsBackend(const dds::DdsOptions& dds_options, const SensingConfig& config,
                 const util::StopSignal& stop);
  ~PhysicsBackend() override;

  // Runs the loop until `stop` or duration_s; writes the truth and loop stats files. Returns cycles.
  std::uint64_t run() override;

 private:
  struct ReceivedCommand {
    msg::JointCommand command;
    std::uint64_t received_ns = 0;
  };
  void on_command(const msg::JointCommand& command);
  void publish(std::uint64_t sequence_number);
  // The newest command received, if it answers a frame >= `min_cycle`.
  std::optional<ReceivedCommand> newest_command(std::uint64_t min_cycle);
  std::optional<ReceivedCommand> wait_for_command(std::uint64_t cycle, double timeout_s, bool republish);
  void apply(const std::optional<ReceivedCommand>& received);
  void record_truth();
  // A frame without its answer: counted as missed once commands have begun.
  void count_unanswered_frame();
  // Applies the command (or holds), steps one cycle, records and publishes the next frame.
  void step_cycle(const std::optional<ReceivedCommand>& received);
  void run_loop();  // the clock's loop; the outputs are written after it, also after a failure
  void run_realtime();
  void run_lockstep();
  void write_outputs();
  // The camera images' inputs after a cycle: the torso's true pose and head angles.
  void snapshot_camera_pose();
  kinematics::Transformd field_from_optical(kinematics::CameraId camera);  // the image thread's
  void start_field_images();

  SensingConfig config_;
  PhysicsBackendConfig physics_;  // config_.physics
  const util::StopSignal& stop_;
  physics::PhysicsRobot robot_;
  double cycle_s_;
  std::uint64_t max_cycles_ = 0;  // 0: unbounded
  std::uint64_t cycle_ = 0;       // the frame being published / answered
  JointSafety safety_;
  SafetyState reported_state_ = SafetyState::kWaitingForFirst;
  JointTargets initial_;
  JointTargets applied_;
  std::optional<std::uint64_t> last_applied_cycle_;
  LoopStats stats_;
  TruthSummary truth_;

  std::mutex command_mutex_;
  std::condition_variable command_arrived_;
  std::optional<ReceivedCommand> newest_;
  std::optional<std::uint64_t> newest_latency_cycle_;  // the last frame whose latency was counted

  dds::DiscoveryMonitor discovery_;
  dds::Participant participant_;
  PushSubscriber pushes_;  // before the robot-id check's wait: senders find it early
  RobotIdGuard robot_id_guard_;
  SamplePublisher samples_;                 // joint state (no offsets), inertial state, foot pressure
  dds::JointCommandReader command_reader_;  // its callback uses the members above

  // The field camera images (physics.field_image_rate_hz > 0).
  kinematics::NaoModel nao_;
  field::FieldModel field_;
  std::array<std::array<double, 3>, 2> hidden_camera_xyz_rad_{};  // top, bottom: roll, pitch, yaw
  std::mutex camera_mutex_;
  Eigen::Isometry3d torso_in_world_ = Eigen::Isometry3d::Identity();
  std::array<double, 2> head_rad_{};
  std::unique_ptr<dds::CameraImageWriter> image_writer_;
  std::unique_ptr<SimCameraStream> field_images_;  // last: its thread uses the members above
};

}  // namespace naoloop::sensing
