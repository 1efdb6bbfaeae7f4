// Joint backlash (gear play) as calibration parameters: the physical model.
//
// A joint's gear has a play of +-b (b: the half-width). The encoder reads the motor side, the output
// link sits somewhere in the play, so a reading is off the true angle by b * side:
//   theta = q + dq - b * side,        side in [-1, 1]   (theta true, q measured, dq the offset)
// Where the link rests (`side`): a motor that last moved in direction a (+1: it reached its target
// from below, -1: from above) leaves the link on that flank; the gravity torque tau about the joint
// pushes it to the flank of sign(tau). With the load figure l = tau / tau_sat clamped to [-1, 1]
// (tau_sat: the torque at which gravity alone holds the link against the motor's preload) and
// w = load_weight * |l|:
//   side = (1 - w) * a + w * sign(l)
// The load figures of a NAO standing in the template follow from where the mass sits (no mass model
// of the links needed, only its signs and the tilt that saturates it):
//   knees                 +1: the body's weight always bends them
//   hip pitch             -g sin(torso pitch): the upper body leaning forward pulls the hips forward
//   ankle pitch           c_a - g sin(torso pitch): the centre of mass ahead of the ankles
//   hip and ankle roll    +g sin(torso roll)
//   head pitch            c_h + sin(head pitch): the head's centre of mass ahead of its pitch axis
//   HipYawPitch, HeadYaw  0: their axes carry no gravity torque in a stance
// (g = tilt_load_gain, c_a, c_h from config/calibration/backlash.yaml). Torso roll and pitch are in
// the feet frame (kinematics' roll_pitch_from_up), positive pitch leaning forward.
//
// Which parameters can be estimated: b_j enters only through side_ij, so it is separable from the
// offset dq_j only when side_ij differs between samples: samples with both approach directions of a
// joint the load does not pin to one flank (observable_backlash()). A joint approached from one side
// only has its play folded into its offset.
//
// Published offsets: the offsets hold in one backlash state. The working stance (task_accuracy.h)
// is reached with the approach directions of config `working_approach`, so the published offset of
// joint j is dq_j - b_j * side_j(working stance), whose covariance includes b's.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "calibration/core/measurement_model.h"
#include "calibration/core/parameters.h"
#include "calibration/core/samples.h"

namespace naoloop::calibration {

// The 13 joints with a reading (HipYawPitch: one motor for both hips), in this order.
inline constexpr int kNumBacklashJoints = 13;
inline constexpr std::array<int, kNumBacklashJoints> kBacklashJointParams = {
    kHipYawPitch, kLHipRoll,   kLHipPitch,   kLKneePitch, kLAnklePitch, kLAnkleRoll, kRHipRoll,
    kRHipPitch,   kRKneePitch, kRAnklePitch, kRAnkleRoll, kHeadYaw,     kHeadPitch};
using BacklashVector = std::array<double, kNumBacklashJoints>;  // rad, or side figures
using BacklashMask = std::array<bool, kNumBacklashJoints>;

// "Backlash/LKneePitch": the name of a joint's half-width among a result's named estimates.
std::string backlash_param_name(int joint);
inline constexpr const char* kBacklashPrefix = "Backlash/";

// A joint is reported worn only when its play exceeds the threshold by this many standard deviations:
// a poorly observed play above the threshold is a note (measure again), not a verdict.
inline constexpr double kWearSignificanceSigmas = 2.0;
inline bool is_worn(double play_rad, double std_rad, double threshold_rad) {
  return play_rad - kWearSignificanceSigmas * (std_rad > 0.0 ? std_rad : 0.0) > threshold_rad;
}

struct BacklashSettings {
  double load_weight = 0.6;
  double tilt_load_gain = 4.0;
  double ankle_pitch_load = -0.3;
  double head_pitch_load = 0.6;
  std::array<int, kNumBacklashJoints> working_approach{};  // +1 / -1 per joint
  double wear_threshold_rad = 0.3 * 3.14159265358979323846 / 180.0;
  double min_side_spread = 0.2;
  int extra_poses = 6;
  BacklashSettings();
};

// config/calibration/backlash.yaml; throws util::InputError naming the file and the key.
BacklashSettings load_backlash_settings(const std::string& path);
BacklashSettings default_backlash_settings();  // the file in the config directory

// Gravity load figure in [-1, 1] of joint `joint` (index into kBacklashJointParams).
double gravity_load(int joint, double torso_roll_rad, double torso_pitch_rad, double head_pitch_rad,
                    const BacklashSettings& settings);
// The contact side of every joint for one approach direction in a pose.
BacklashVector contact_sides(int approach_sign, double torso_roll_rad, double torso_pitch_rad,
                             double head_pitch_rad, const BacklashSettings& settings);
// Per joint approach: the working stance's state (+1) or the opposite one (-1 flips every joint).
BacklashVector working_sides(int state, double torso_roll_rad, double torso_pitch_rad, double head_pitch_rad,
                             const BacklashSettings& settings);

// The contact sides of a sample at parameters `p` (torso angles through the leg chain, the head's
// true pitch); zero for a sample without a recorded approach.
BacklashVector sample_sides(const MeasurementModel& model, const SampleKinematics& joints, int approach_sign,
                            const ParamVector& p, const BacklashSettings& settings);

// What a session with both approach directions measured (CalibrationResult::backlash).
struct BacklashReport {
  bool estimated = false;
  BacklashVector value_rad{};  // half-width b per joint; 0 where not observable
  BacklashVector std_rad{};    // NaN where not observable
  BacklashMask observable{};
  BacklashVector working_side{};         // contact sides of the working stance the offsets are published for
  BacklashVector opposite_side{};        // every joint approached from the other side
  std::vector<double> distances_m;       // of the ground figures below (1 m, 3 m)
  std::vector<double> opposite_shift_m;  // top camera ground projection moved in the opposite state
  std::vector<int> worn;                 // joints whose play is above wear_threshold_rad by more than
                                         // kWearSignificanceSigmas standard deviations
  double wear_threshold_rad = 0.0;
  int samples_below = 0, samples_above = 0;
};

// Joints whose play the sides separate from their offsets (spread of side over the samples).
BacklashMask observable_backlash(const std::vector<BacklashVector>& sides, const BacklashSettings& settings);

// True when the samples hold both approach directions (the session measured backlash).
bool has_both_approaches(const SampleSet& samples);

// Applies the play to parameters: p_k -= side_k * b_k for every joint (the effective offsets of a
// state; templated for ceres::Jet).
template <typename T>
void apply_backlash(const BacklashVector& sides, const T* b, T* p) {
  for (int k = 0; k < kNumBacklashJoints; ++k) p[kBacklashJointParams[k]] -= T(sides[k]) * b[k];
}

}  // namespace naoloop::calibration
