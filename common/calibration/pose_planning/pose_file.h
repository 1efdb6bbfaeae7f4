// Calibration pose files: the poses the station commands, one sample per pose.
//
// Format (YAML; config/calibration/poses.yaml is the planned set):
//   poses:
//     - torso_roll_deg: 15      # torso orientation in the feet frame (URDF rpy), both feet fixed
//       torso_pitch_deg: 25     #   in the template; positive pitch leans forward
//       torso_yaw_deg: 0
//       head_yaw_deg: 15        # positive: looking left
//       head_pitch_deg: -20     # positive: looking down
//       camera: bottom          # top | bottom: the camera that must see the marker
//       hip_height_mm: 190      # optional (default 200): hip centre above the ground
// Leg angles follow from inverse kinematics of both legs with the HipYawPitch coupling
// (kinematics/stance_ik.h). A pose outside the joint limits, out of reach, or hiding part of the
// marker from its camera (through the nominal model) is rejected with the reason.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "calibration/core/settings.h"
#include "platform/kinematics/stance_ik.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::pose_planning {

struct CalibrationPose {
  kinematics::StancePose stance;
  std::string camera = "bottom";
};

// Throws util::InputError naming the file, the pose (poses[i]) and the key that is missing or wrong.
std::vector<CalibrationPose> read_pose_file(const std::string& path);
std::vector<CalibrationPose> parse_poses_yaml(const std::string& text, const std::string& source = "poses");
std::string poses_to_yaml(const std::vector<CalibrationPose>& poses);

// config/calibration/poses.yaml
std::string default_pose_file();

struct PlannedPose {
  CalibrationPose pose;
  kinematics::StanceSolution stance;                    // nominal true angles of the pose
  std::array<double, robot::kNumJoints> targets_rad{};  // joint targets, wire order (arms standing)
  int corners_visible = 0;                              // marker corners in the camera's image (nominal)
  int approach_sign = 1;  // +1: every leg and head joint reaches its target from below, -1: from above
  std::vector<std::string> problems;  // empty: usable

  bool usable() const { return problems.empty(); }
};

// IK, joint limits and marker visibility of one pose through the nominal model.
// `margin_px`: a corner closer to the image border counts as hidden.
PlannedPose plan_pose(const calibration::CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                      const CalibrationPose& pose, double margin_px = 8.0);

}  // namespace naoloop::pose_planning
