// The sensing service: one robot's joint and inertial state every motion cycle, its camera images,
// and the calibration poses the station commands.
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
// PARAMETERS
//   robot_id       the key of every sample
//   rate_hz        motion cycle rate (100 Hz as on the NAO's motion thread)
//   backend        "sim": the simulated NAO in the calibration template (common/calibration/rig)
//   seed, hidden_file  the simulated robot's hidden parameters (drawn from the seed, or a file)
//   truth_out      where the test rig writes the hidden parameters for comparisons after the fact
//   image_*        camera images: rate, resolution, encoding (yuv422 | bgr8 | jpeg)
//   cameras        "sim": rendered images (image_*); "v4l2": the robot's cameras (v4l2_cameras.h),
//                  set up by cameras_config (config/robots/cameras.yaml by default)
//   config_dir     where the robot keeps its offsets ($HOME/.naoloop/robot/<robot_id> by default)
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "calibration/core/settings.h"
#include "calibration/rig/template_robot.h"
#include "platform/dds/discovery_monitor.h"
#include "platform/dds/messages.h"
#include "robot/sensing/calibration_command.h"
#include "robot/sensing/push_subscriber.h"
#include "robot/sensing/robot_calibration_link.h"
#include "robot/sensing/robot_id_guard.h"
#include "robot/sensing/sample_publisher.h"
#include "robot/sensing/sim_camera_stream.h"
#include "robot/sensing/v4l2_cameras.h"

namespace naoloop::sensing {

struct SensingConfig {
  std::string robot_id;
  double rate_hz = 100.0;
  std::uint64_t seed = 1;
  std::string hidden_file;     // empty: hidden parameters drawn from the seed
  std::string truth_out;       // empty: not written
  double duration_s = 0.0;     // 0: run until stopped
  std::string config_dir;      // empty: $HOME/.naoloop/robot/<robot_id>
  double image_rate_hz = 5.0;  // per camera; 0: no images
  int image_width_px = 640;
  int image_height_px = 480;
  std::string image_encoding = "yuv422";
  double backlash_deg = 0.15;
  // How long the service listens for another publisher of its robot id before it publishes.
  double duplicate_check_s = 2.5;
  std::string cameras = "sim";  // "sim" | "v4l2"
  std::string cameras_config;   // v4l2: empty = config/robots/cameras.yaml
};

class SensingApp : private CalibrationPoses {
 public:
  SensingApp(const dds::DdsOptions& dds_options, const SensingConfig& config);
  ~SensingApp();

  // Publishes until a shutdown signal (or duration_s). Returns the cycles published. Throws
  // std::runtime_error when another participant starts publishing this robot's id.
  std::uint64_t run();

 private:
  static SensingConfig checked(const SensingConfig& config);
  void publish_cycle(std::uint64_t sequence_number);
  void on_command(const msg::CalibrationCommand& command);
  // CalibrationPoses, with robot_mutex_ held: the template robot moves at its own joint speeds.
  void move_to_pose(const std::array<double, robot::kNumJoints>& joint_target_rad) override;
  void return_from_session() override;  // to the standing pose
  bool pose_moving() const override;

  SensingConfig config_;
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
