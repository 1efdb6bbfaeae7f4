// The stability control service: one robot's walking engine and balance controller, run once per
// sensor frame, answering each frame with a joint command.
//
// READS   naoloop/joint_state      (this robot's key; sensor_stream)  \  joined by sequence number
//         naoloop/inertial_state   (this robot's key; sensor_stream)   > into one frame
//         naoloop/foot_pressure    (this robot's key; sensor_stream)  /  (frame_assembler.h)
//         naoloop/walk_request     (this robot's key; reliable, transient local): applied at their
//                                  start_cycle (0 = at once), request_schedule.h
// WRITES  naoloop/joint_command    (command_stream QoS) one per answered frame: cycle = the frame's
//                                  sequence number, sensor_stamp_ns = its stamp
//         naoloop/stability_state  (sensor_stream QoS) one per answered frame: mode, phase, support foot,
//                                  torso angle errors, controller terms, cycles_behind
//         naoloop/odometry         (sensor_stream QoS) one per answered frame: the torso's ground pose
//                                  since the service started, the engine's own steps turned by the
//                                  gyro's yaw (walk/gyro_odometry.h), the engine's name and its
//                                  current speeds
// PARAMETERS
//   robot_id      the key it reads and writes
//   engine        walking engine (walk_engines::walking_engine_names(): "walk2014", "preview")
//   controller    balance controller (stability::balance_controller_names(): "none", "torso_p", ...)
//   rate_hz       the robot's cycle rate (the engine's dt = 1 / rate_hz; must match the sensing service)
//   walk_config, preview_config, balance_config  parameter files (empty: config/motion/walk.yaml,
//                 preview_walk.yaml, balance.yaml)
//   duration_s    stop after this long (0: until SIGINT/SIGTERM)
//
// Each new complete frame is answered once. A frame seen again (a lockstep robot repeats its first frame
// until discovery completes) is answered again with the same command, without stepping the engine.
// Falling behind: frames never answered add to cycles_behind (and stderr says so, at most once a
// second): complete frames dropped because a newer one was complete, gaps in the sequence numbers,
// and a frame skipped because a newer one had begun to arrive (it is stale: answering it would only
// delay the answer to the newer one). After skipped frames the engine steps by the cycles missed
// (at most 3). A lockstep robot publishes frame k+1 only after the answer to frame k, so none of
// this happens in lockstep and runs stay reproducible.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "motion/stability/balance_controller.h"
#include "motion/stability_control/frame_assembler.h"
#include "motion/stability_control/request_schedule.h"
#include "motion/walk/fall_detector.h"
#include "motion/walk/gyro_odometry.h"
#include "motion/walk/walking_engine.h"
#include "motion/walk_engines/engine_factory.h"
#include "platform/dds/messages.h"
#include "platform/kinematics/nao_model.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"

namespace naoloop::stability_control {

struct StabilityConfig {
  std::string robot_id;
  std::string engine = "walk2014";
  std::string controller = "torso_p";
  double rate_hz = 1.0 / 0.012;
  std::string walk_config;
  std::string preview_config;
  std::string balance_config;
  double duration_s = 0.0;
};

struct StabilityCounters {
  std::uint64_t answered = 0;               // frames answered with a new command
  std::uint64_t repeated = 0;               // frames answered again (seen twice)
  std::uint64_t cycles_behind = 0;          // frames never answered
  std::uint64_t falls = 0;                  // the fall detector's, each restarting the engine
  std::uint64_t requests_while_fallen = 0;  // walk requests not taken: the robot lay
};

class StabilityApp final : public util::Application {
 public:
  // Throws util::InputError for an unknown engine or controller or a bad parameter file.
  StabilityApp(const dds::DdsOptions& dds_options, const StabilityConfig& config);
  ~StabilityApp() override;

  // Answers frames until stop() (or duration_s); says the counters on stderr.
  void run() override;
  void stop() override;

 private:
  StabilityCounters answer_until_stopped();
  void on_request(const msg::WalkRequest& request);
  // Steps the engine by `cycles` robot cycles (more than 1 after skipped frames) and publishes.
  void answer(const SensorFrame& frame, std::uint64_t cycles);
  void publish(const msg::JointCommand& command);
  // A fall: a fresh engine stands up from wherever the joints are; the odometry goes on from its pose.
  void restart_engine(std::uint64_t cycle);
  void publish_odometry(const SensorFrame& frame, const walk::WalkSensors& sensors,
                        const walk::WalkOutput& out);

  StabilityConfig config_;
  util::StopSignal stop_;
  double dt_s_;
  kinematics::NaoModel model_;
  walk_engines::EngineParameters engine_parameters_;  // read once: a fall starts a fresh engine from them
  std::unique_ptr<walk::WalkingEngine> engine_;
  std::unique_ptr<stability::BalanceController> controller_;

  std::mutex mutex_;  // the assembler, the schedule and the wake-up
  std::condition_variable wake_;
  FrameAssembler assembler_;
  RequestSchedule schedule_;
  std::uint64_t arrivals_ = 0;  // sensor samples received (the wake-up's condition)

  StabilityCounters counters_;
  std::optional<std::uint64_t> last_taken_;  // the newest frame taken (answered or skipped)
  std::optional<std::uint64_t> last_answered_;
  msg::JointCommand last_command_;
  msg::StabilityState last_state_;
  std::uint32_t request_in_force_ = 0;

  dds::Participant participant_;
  dds::JointCommandWriter command_writer_;
  dds::StabilityStateWriter state_writer_;
  dds::OdometryWriter odometry_writer_;
  walk::GyroOdometry gyro_odometry_;  // the engine's steps, the gyro's turns
  walk::FallDetector fall_detector_;  // the inertial board's tilt: lying or up
  // Readers last: their callbacks use the members above.
  dds::JointStateReader joint_reader_;
  dds::InertialStateReader inertial_reader_;
  dds::FootPressureReader feet_reader_;
  dds::WalkRequestReader request_reader_;
};

}  // namespace naoloop::stability_control
