// What stands behind `naoloop fake-lola`'s socket (fake_lola_server.h): a source of sensor frames
// that takes the answers. A test double: no production library links it. Four kinds:
//   standing  generated values: an upright robot whose joints reach the sent targets at once, the
//             sent stiffness, 9.81 m/s^2 up, 1.3 kg on each FSR
//   physics   the MuJoCo NAO of common/motion/physics on a floor (the motion loop through LoLA framing)
//   sim       the calibration template's robot of common/calibration/rig with hidden offsets (naoloop demo
//             --robot-io lola); its true camera poses render the camera images
//             (services/robot/sensing/fake_lola.h)
//   replay    the sensor frames of a file (MessagePack maps back to back), in turn, then again
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "calibration/core/settings.h"
#include "calibration/rig/template_robot.h"
#include "platform/kinematics/rigid_transform.h"
#include "robot_io/lola/frames.h"
#ifdef NAOLOOP_HAVE_PHYSICS
#include "motion/physics/frames.h"
#endif

namespace naoloop::fakes {

class FakeLolaRobot {
 public:
  virtual ~FakeLolaRobot() = default;
  virtual lola::SensorFrame sense() = 0;
  virtual void actuate(const lola::ActuatorFrame& answer) = 0;
  virtual void step() = 0;  // one 12 ms cycle
};

lola::RobotConfig fake_robot_config(const std::string& body_id);

std::unique_ptr<FakeLolaRobot> make_standing_robot(const std::string& body_id);
std::unique_ptr<FakeLolaRobot> make_replay_robot(const std::string& file);  // util::InputError naming it
#ifdef NAOLOOP_HAVE_PHYSICS
std::unique_ptr<FakeLolaRobot> make_physics_robot(const std::string& body_id, std::uint64_t seed);

// A physics NAO's readings as its LoLA sends them (the fake's battery, sonar and temperatures besides),
// and the physics command of an answer: the physics robot's and the match world's LoLA side.
lola::SensorFrame physics_sensor_frame(const physics::SensorFrame& readings, const lola::RobotConfig& config);
physics::JointCommandFrame physics_command(const lola::ActuatorFrame& answer);
#endif

// The calibration template's robot; camera_pose() is thread-safe (the image thread asks).
class SimLolaRobot final : public FakeLolaRobot {
 public:
  SimLolaRobot(const std::string& body_id, std::uint64_t seed, double backlash_deg,
               const std::string& hidden_file);
  lola::SensorFrame sense() override;
  void actuate(const lola::ActuatorFrame& answer) override;
  void step() override;
  kinematics::Transformd camera_pose(kinematics::CameraId camera);
  const calibration::ParamVector& hidden_parameters_rad() const { return robot_.hidden_parameters_rad(); }

 private:
  std::mutex mutex_;
  lola::RobotConfig config_;
  kinematics::FeetPlacement feet_;
  calibration::CalibrationSetup setup_;
  rig::TemplateRobot robot_;
  lola::JointValues last_target_{};
  lola::JointValues stiffness_{};
  bool commanded_ = false;
};

}  // namespace naoloop::fakes
