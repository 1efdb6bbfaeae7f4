#include "calibration/core/backlash.h"

#include <algorithm>
#include <cmath>

#include "platform/config/yaml_fields.h"
#include "platform/kinematics/rigid_transform.h"
#include "platform/util/angles.h"
#include "platform/util/config_dir.h"

namespace naoloop::calibration {

std::string backlash_param_name(int joint) {
  return std::string(kBacklashPrefix) + kParamNames[kBacklashJointParams[joint]];
}

BacklashSettings::BacklashSettings() {
  working_approach.fill(1);
  for (int p : {kLHipPitch, kRHipPitch, kLAnklePitch, kRAnklePitch}) {
    for (int k = 0; k < kNumBacklashJoints; ++k) {
      if (kBacklashJointParams[k] == p) working_approach[k] = -1;
    }
  }
}

BacklashSettings load_backlash_settings(const std::string& path) {
  using config::Range;
  const config::Fields root = config::YamlFile::load(path).root();
  root.allow_only({"load_weight", "tilt_load_gain", "ankle_pitch_load", "head_pitch_load", "working_approach",
                   "wear_threshold_deg", "min_side_spread", "extra_poses"});
  BacklashSettings s;
  if (root.has("load_weight")) s.load_weight = root.number("load_weight", Range::closed(0.0, 1.0));
  if (root.has("tilt_load_gain")) s.tilt_load_gain = root.number("tilt_load_gain", Range::closed(0.0, 100.0));
  if (root.has("ankle_pitch_load"))
    s.ankle_pitch_load = root.number("ankle_pitch_load", Range::closed(-1.0, 1.0));
  if (root.has("head_pitch_load"))
    s.head_pitch_load = root.number("head_pitch_load", Range::closed(-1.0, 1.0));
  if (root.has("wear_threshold_deg"))
    s.wear_threshold_rad = util::deg_to_rad(root.number("wear_threshold_deg", Range::closed(0.0, 10.0)));
  if (root.has("min_side_spread"))
    s.min_side_spread = root.number("min_side_spread", Range::closed(0.0, 2.0));
  if (root.has("extra_poses")) s.extra_poses = root.integer("extra_poses", 0, 1000);
  if (root.has("working_approach")) {
    const config::Fields w = root.map("working_approach");
    const int fallback = w.has("default") ? w.integer("default", -1, 1) : 1;
    if (fallback == 0) throw w.error("default", "must be 1 (from below) or -1 (from above)");
    s.working_approach.fill(fallback);
    for (const std::string& name : w.keys()) {
      if (name == "default") continue;
      int joint = -1;
      for (int k = 0; k < kNumBacklashJoints; ++k) {
        if (name == kParamNames[kBacklashJointParams[k]]) joint = k;
      }
      if (joint < 0)
        throw w.error(name, "not a joint with a reading (HipYawPitch, LHipRoll, ..., HeadPitch)");
      const int sign = w.integer(name, -1, 1);
      if (sign == 0) throw w.error(name, "must be 1 (from below) or -1 (from above)");
      s.working_approach[joint] = sign;
    }
  }
  return s;
}

BacklashSettings default_backlash_settings() {
  return load_backlash_settings(util::config_path("calibration/backlash.yaml"));
}

double gravity_load(int joint, double torso_roll_rad, double torso_pitch_rad, double head_pitch_rad,
                    const BacklashSettings& s) {
  const double g = s.tilt_load_gain;
  double load = 0.0;
  switch (kBacklashJointParams[joint]) {
    case kHeadPitch:
      load = s.head_pitch_load + std::sin(head_pitch_rad);
      break;
    case kLKneePitch:
    case kRKneePitch:
      load = 1.0;
      break;
    case kLHipPitch:
    case kRHipPitch:
      load = -g * std::sin(torso_pitch_rad);
      break;
    case kLAnklePitch:
    case kRAnklePitch:
      load = s.ankle_pitch_load - g * std::sin(torso_pitch_rad);
      break;
    case kLHipRoll:
    case kRHipRoll:
    case kLAnkleRoll:
    case kRAnkleRoll:
      load = g * std::sin(torso_roll_rad);
      break;
    default:
      load = 0.0;
  }
  return std::clamp(load, -1.0, 1.0);
}

namespace {

double side_of(double approach, double load, const BacklashSettings& s) {
  const double w = s.load_weight * std::abs(load);
  return std::clamp((1.0 - w) * approach + w * (load >= 0 ? 1.0 : -1.0), -1.0, 1.0);
}

}  // namespace

BacklashVector contact_sides(int approach_sign, double torso_roll_rad, double torso_pitch_rad,
                             double head_pitch_rad, const BacklashSettings& s) {
  BacklashVector out{};
  if (approach_sign == 0) return out;
  for (int k = 0; k < kNumBacklashJoints; ++k) {
    out[k] = side_of(approach_sign > 0 ? 1.0 : -1.0,
                     gravity_load(k, torso_roll_rad, torso_pitch_rad, head_pitch_rad, s), s);
  }
  return out;
}

BacklashVector working_sides(int state, double torso_roll_rad, double torso_pitch_rad, double head_pitch_rad,
                             const BacklashSettings& s) {
  BacklashVector out{};
  for (int k = 0; k < kNumBacklashJoints; ++k) {
    const double approach = (state >= 0 ? 1.0 : -1.0) * s.working_approach[k];
    out[k] = side_of(approach, gravity_load(k, torso_roll_rad, torso_pitch_rad, head_pitch_rad, s), s);
  }
  return out;
}

BacklashVector sample_sides(const MeasurementModel& model, const SampleKinematics& joints, int approach_sign,
                            const ParamVector& p, const BacklashSettings& s) {
  const kinematics::Transformd torso = model.torso_in_feet(p.data(), joints);
  const Eigen::Vector2d rp = kinematics::roll_pitch_from_up(torso.rotation);
  return contact_sides(approach_sign, rp(0), rp(1), joints.head_rad[1] + p[kHeadPitch], s);
}

BacklashMask observable_backlash(const std::vector<BacklashVector>& sides, const BacklashSettings& s) {
  BacklashMask out{};
  for (int k = 0; k < kNumBacklashJoints; ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (const BacklashVector& v : sides) {
      lo = std::min(lo, v[k]);
      hi = std::max(hi, v[k]);
    }
    out[k] = !sides.empty() && hi - lo >= s.min_side_spread;
  }
  return out;
}

bool has_both_approaches(const SampleSet& samples) {
  bool below = false, above = false;
  for (const CalibrationSample& s : samples.samples) {
    below = below || s.approach_sign > 0;
    above = above || s.approach_sign < 0;
  }
  return below && above;
}

}  // namespace naoloop::calibration
