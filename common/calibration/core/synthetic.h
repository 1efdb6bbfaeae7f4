// Synthetic calibration samples: a known robot with hidden offsets seen through the model.
// Used by the tests, the simulated robot, the observability tool and the accuracy benchmark.
//
// For each pose the TRUE joint angles put both feet at their template places (a stance from the
// IK, or given true angles that must close the loop). The robot then reports measured angles
// q = theta - dq (+ encoder noise; one encoder for both hip yaw-pitch joints), the camera sees the
// marker corners through the true model (+ pixel noise; corners outside the image are not seen),
// and the inertial unit reads the true torso roll/pitch + its offset (+ noise).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "calibration/core/samples.h"
#include "calibration/core/settings.h"
#include "platform/kinematics/stance_ik.h"

namespace naoloop::calibration {

struct SyntheticPose {
  std::string camera = "bottom";
  kinematics::StancePose stance;                        // used when true_joint_angles_rad is empty
  std::map<std::string, double> true_joint_angles_rad;  // or: true leg and head angles by name
};

struct SyntheticOptions {
  ParamVector hidden_offsets_rad{};
  double pixel_noise_px = 0.0;   // standard deviation per coordinate
  double joint_noise_rad = 0.0;  // encoder noise, standard deviation
  double inertial_noise_rad = 0.0;
  unsigned seed = 1;
  int image_width_px = 0;  // 0: the camera's reference resolution
  int image_height_px = 0;
  double image_margin_px = 2.0;  // corners closer to the border are not seen
  int min_corners = 4;           // poses that see fewer are dropped
  bool with_inertial = true;
  bool check_joint_limits = true;  // throw for a pose outside the joint limits
  std::string robot_id = "synthetic";
};

// Throws std::invalid_argument for a pose that is out of reach, outside the joint limits or does
// not close the loop.
SampleSet make_synthetic_samples(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                                 const std::vector<SyntheticPose>& poses, const SyntheticOptions& options);

// A pose set (20 stances: 12 bottom camera, 8 top camera) that sees the default marker under
// torso rolls up to 15 deg, pitches up to 30 deg and two knee bends, head turned and pitched;
// all default parameters are observable (condition number about 300). With both feet parallel in
// the template the torso can hardly yaw: the HipYawPitch joints yaw the legs in opposite directions.
std::vector<SyntheticPose> default_calibration_poses();

// Offsets drawn uniformly from [-range, range] for the enabled parameters (0 for the others).
ParamVector random_offsets(const ParamMask& enabled, double range_rad, unsigned seed);

}  // namespace naoloop::calibration
