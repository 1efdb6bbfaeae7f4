// The sensing service's sim backend (the default): the calibration template's robot with hidden
// offsets (common/calibration/rig); its joint and inertial state every motion cycle, its camera
// images, and the calibration poses the station commands.
//
// WRITES  naoloop/joint_state          (JointState, sensor_stream QoS, every cycle; names the offsets
//                                      applied: version, station, stamp of the stored file's offsets)
//         naoloop/inertial_state       (InertialState, sensor_stream QoS, every cycle)
//         naoloop/camera_image         (CameraImage, image QoS, image_rate_hz per camera)
//         naoloop/calibration_status   (CalibrationStatus, source "robot": moving, settled, ...)
// READS   naoloop/joint_state          (other writers of this robot's key: the robot id is in use; the
//                                      service refuses to start, or ends, saying which participant)
//         naoloop/calibration_command  (this robot's key only): move to pose / abort / finish
//         naoloop/push_command         (this robot's key only): refused, logged (no physics here)
//         naoloop/calibration_offsets  (durable; this robot's key only). A newer version is stored
//         atomically in <config_dir>/offsets.yaml, then applied to the joint and inertial readings
//         (calibrated = raw + offset); on start the stored file is loaded, and the temporary
//         files of writes a crash cut short are removed (the file itself is then the old one).
// PARAMETERS (sensing_config.h: the shared fields and SimBackendConfig)
//   robot_id       the key of every sample
//   rate_hz        motion cycle rate (100 Hz as on the NAO's motion thread, when not given)
//   seed, sim.hidden_file  the simulated robot's hidden parameters (drawn from the seed, or a file)
//   truth_out      where the test rig writes the hidden parameters for comparisons after the fact
//   sim.image_*    camera images: rate, resolution, encoding (yuv422 | bgr8 | jpeg)
//   sim.backlash_deg  joint backlash, hysteresis half-width
//   cameras        "sim": rendered images (sim.image_*); "v4l2": the robot's cameras (v4l2_cameras.h),
//                  set up by cameras_config (config/robots/cameras.yaml by default)
//   config_dir     where the robot keeps its offsets ($HOME/.naoloop/robot/<robot_id> by default)
//   duration_s     stop after this long (0: until the stop signal)
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "calibration/core/settings.h"
#include "calibration/rig/template_robot.h"
#include "platform/dds/discovery_monitor.h"
#include "platform/dds/messages.h"
#include "platform/util/stop_signal.h"
#include "robot/sensing/calibration_command.h"
#include "robot/sensing/push_subscriber.h"
#include "robot/sensing/robot_backend.h"
#include "robot/sensing/robot_calibration_link.h"
#include "robot/sensing/robot_id_guard.h"
#include "robot/sensing/sample_publisher.h"
#include "robot/sensing/sim_camera_stream.h"
#include "robot/sensing/v4l2_cameras.h"

namespace naoloop::sensing {

inline constexpr double kSimRateHz = 100.0;  // the default of rate_hz

class SimBackend final : public RobotBackend, private CalibrationPoses {
 public:
  // `stop` outlives the backend: it ends the robot-id check's wait and run().
  SimBackend(const dds::DdsOptions& dds_options, const SensingConfig& config, const util::StopSignal& stop);
  ~SimBackend() override;

  // Publishes until `stop` (or duration_s). Returns the cycles published. Throws
  // std::runtime_error when another participant starts publishing this robot's id.
  std::uint64_t run() override;

 private:
  static SensingConfig checked(const SensingConfig& config);
  std::uint64_t publish_until_stopped();
  void publish_cycle(std::uint64_t sequence_number);
  void on_command(const msg::CalibrationCommand& command);
  // CalibrationPoses, with robot_mutex_ held: the template robot moves at its own joint speeds.
  void move_to_pose(const std::array<double, robot::kNumJoints>& joint_target_rad,
                    const std::array<double, robot::kNumJoints>& joint_approach_rad) override;
  void return_from_session() override;  // to the standing pose
  bool pose_moving() const override;

  SensingConfig config_;
  double rate_hz_;
  const util::StopSignal& stop_;
  calibration::CalibrationSetup setup_;
  kinematics::FeetPlacement feet_;
  std::mutex robot_mutex_;  // the robot, reported_settled_ and the camera poses
  rig::TemplateRobot robot_;
  bool reported_settled_ = true;

  // Opened before any DDS entity exists, so a missing camera ends the service before it joins.
  std::unique_ptr<V4l2Cameras> v4l2_cameras_;

  dds::DiscoveryMonitor discovery_;  // names the participant that uses this robot id too
  dds::Participant participant_;
  RobotIdGuard robot_id_guard_;  // before any writer or reader: refuses a robot id in use
  SamplePublisher samples_;      // joint and inertial state
  dds::CameraImageWriter image_writer_;
  RobotCalibrationLink calibration_;  // statuses; stored and received offsets
  // Readers last: their callbacks use the members above.
  dds::CalibrationCommandReader command_reader_;
  PushSubscriber push_refusal_;                  // says why a push does nothing here
  std::unique_ptr<SimCameraStream> sim_images_;  // rendered images (cameras "sim")
};

}  // namespace naoloop::sensing
