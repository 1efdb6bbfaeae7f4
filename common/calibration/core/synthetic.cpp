#include "calibration/core/synthetic.h"

#include <random>
#include <stdexcept>

#include "calibration/core/measurement_model.h"
#include "platform/util/angles.h"

namespace naoloop::calibration {

namespace {

// The true joint angles of a pose: HipYawPitch and the leg joints of each leg, head yaw and pitch.
struct TrueAngles {
  std::array<double, 6> left{}, right{};
  std::array<double, 2> head{};
};

// From the stance by inverse kinematics, or as given (then checked to put the right foot in the
// template).
TrueAngles true_angles(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                       const SyntheticPose& pose, const ParamVector& dq, const SyntheticOptions& options,
                       const std::string& where) {
  TrueAngles t;
  if (pose.true_joint_angles_rad.empty()) {
    kinematics::StanceSolution stance;
    try {
      stance = kinematics::solve_stance(setup.model, feet, pose.stance, dq[kRHipYawPitchDelta]);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
    if (options.check_joint_limits && !stance.within_limits()) {
      throw std::invalid_argument(where + ": outside the joint limits: " + stance.limit_violations.front());
    }
    t.left = stance.left_leg_rad;
    t.right = stance.right_leg_rad;
    t.head = stance.head_rad;
    return t;
  }
  auto get = [&](const char* name) {
    const auto it = pose.true_joint_angles_rad.find(name);
    if (it == pose.true_joint_angles_rad.end())
      throw std::invalid_argument(where + ": joint '" + std::string(name) + "' missing");
    return it->second;
  };
  for (int i = 0; i < 6; ++i) t.left[i] = get(kinematics::kLeftLegJointNames[i]);
  t.right[0] = t.left[0] + dq[kRHipYawPitchDelta];
  for (int i = 1; i < 6; ++i) t.right[i] = get(kinematics::kRightLegJointNames[i]);
  for (int i = 0; i < 2; ++i) t.head[i] = get(kinematics::kHeadJointNames[i]);
  const kinematics::Transformd rsole = feet.left_sole_in_feet *
                                       setup.model.torso_in_sole(kinematics::Leg::kLeft, t.left.data()) *
                                       setup.model.sole_in_torso(kinematics::Leg::kRight, t.right.data());
  if ((rsole.translation - feet.right_sole_in_feet.translation).norm() > 1e-6 ||
      (rsole.rotation - feet.right_sole_in_feet.rotation).norm() > 1e-6) {
    throw std::invalid_argument(where + ": the true joint angles do not put the right foot in the template");
  }
  return t;
}

// Measured angles: q = theta - dq; the robot has one HipYawPitch encoder.
SampleKinematics measured_angles(const TrueAngles& t, const ParamVector& dq, const std::string& camera) {
  SampleKinematics measured;
  measured.camera = kinematics::camera_from_name(camera);
  measured.left_rad[0] = t.left[0] - dq[kHipYawPitch];
  for (int i = 1; i < 6; ++i) {
    measured.left_rad[i] = t.left[i] - dq[kLHipRoll + i - 1];
    measured.right_rad[i] = t.right[i] - dq[kRHipRoll + i - 1];
  }
  measured.right_rad[0] = measured.left_rad[0];
  measured.head_rad = {t.head[0] - dq[kHeadYaw], t.head[1] - dq[kHeadPitch]};
  return measured;
}

// The encoder noise on the readings, in the random stream's order.
void add_joint_noise(double sigma_rad, std::mt19937& rng, std::normal_distribution<double>& normal,
                     SampleKinematics& measured) {
  const double hyp_noise = sigma_rad * normal(rng);
  measured.left_rad[0] += hyp_noise;
  for (int i = 1; i < 6; ++i) {
    measured.left_rad[i] += sigma_rad * normal(rng);
    measured.right_rad[i] += sigma_rad * normal(rng);
  }
  for (double& h : measured.head_rad) h += sigma_rad * normal(rng);
}

void write_joint_angles(const SampleKinematics& measured, CalibrationSample& sample) {
  for (int i = 0; i < 6; ++i)
    sample.joint_angles_rad[kinematics::kLeftLegJointNames[i]] = measured.left_rad[i];
  for (int i = 1; i < 6; ++i)
    sample.joint_angles_rad[kinematics::kRightLegJointNames[i]] = measured.right_rad[i];
  sample.joint_angles_rad["HeadYaw"] = measured.head_rad[0];
  sample.joint_angles_rad["HeadPitch"] = measured.head_rad[1];
}

}  // namespace

SampleSet make_synthetic_samples(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                                 const std::vector<SyntheticPose>& poses, const SyntheticOptions& options) {
  const ParamVector& dq = options.hidden_offsets_rad;
  const MeasurementModel model(setup.model, feet);
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  SampleSet set;
  set.robot_id = options.robot_id;
  set.truth_rad = dq;
  for (std::size_t index = 0; index < poses.size(); ++index) {
    const SyntheticPose& pose = poses[index];
    const std::string where = "synthetic pose " + std::to_string(index);
    const auto cam = setup.cameras.find(pose.camera);
    if (cam == setup.cameras.end())
      throw std::invalid_argument(where + ": unknown camera '" + pose.camera + "'");
    camera::CameraIntrinsics intrinsics = cam->second;
    if (options.image_width_px > 0)
      intrinsics = intrinsics.scaled_to(options.image_width_px, options.image_height_px);

    SampleKinematics measured =
        measured_angles(true_angles(setup, feet, pose, dq, options, where), dq, pose.camera);

    // What the camera and the inertial unit see (through the true model: q + dq = theta).
    const kinematics::Transformd optical_feet = model.optical_in_feet(dq.data(), measured).inverse();
    CalibrationSample sample;
    sample.id = "s" + std::string(index < 10 ? "0" : "") + std::to_string(index);
    sample.camera = pose.camera;
    if (options.image_width_px > 0) {
      sample.image_width_px = options.image_width_px;
      sample.image_height_px = options.image_height_px;
    }
    for (int id = 0; id < setup.board.num_corners(); ++id) {
      const Eigen::Vector3d p = optical_feet * setup.board.corner_in_feet(id);
      Eigen::Vector2d uv;
      if (!intrinsics.project(p.data(), uv.data())) continue;
      if (!intrinsics.inside_image(uv, options.image_margin_px)) continue;
      if (options.pixel_noise_px > 0) {
        uv += options.pixel_noise_px * Eigen::Vector2d(normal(rng), normal(rng));
      }
      sample.corners.push_back(CornerObservation{id, uv});
    }
    if (static_cast<int>(sample.corners.size()) < options.min_corners) continue;
    if (options.with_inertial) {
      const kinematics::Transformd torso = model.torso_in_feet(dq.data(), measured);
      const Eigen::Vector2d rp = kinematics::roll_pitch_from_up(torso.rotation);
      sample.inertial = InertialAngles{rp(0) + dq[kImuRoll] + options.inertial_noise_rad * normal(rng),
                                       rp(1) + dq[kImuPitch] + options.inertial_noise_rad * normal(rng)};
    }
    if (options.joint_noise_rad > 0) add_joint_noise(options.joint_noise_rad, rng, normal, measured);
    write_joint_angles(measured, sample);
    set.samples.push_back(std::move(sample));
  }
  return set;
}

std::vector<SyntheticPose> default_calibration_poses() {
  auto pose = [](const char* camera, double hip_height_m, double roll_deg, double pitch_deg,
                 double head_yaw_deg, double head_pitch_deg) {
    SyntheticPose p;
    p.camera = camera;
    p.stance.hip_height_m = hip_height_m;
    p.stance.torso_roll_rad = util::deg_to_rad(roll_deg);
    p.stance.torso_pitch_rad = util::deg_to_rad(pitch_deg);
    p.stance.head_yaw_rad = util::deg_to_rad(head_yaw_deg);
    p.stance.head_pitch_rad = util::deg_to_rad(head_pitch_deg);
    return p;
  };
  std::vector<SyntheticPose> poses;
  // Bottom camera: two knee bends x torso roll -15/0/+15 deg x torso pitch 0/25 deg; the head turns
  // towards the board and pitches up as the torso leans forward.
  for (double h : {0.19, 0.23}) {
    for (double roll : {-15.0, 0.0, 15.0}) {
      for (double pitch : {0.0, 25.0}) {
        poses.push_back(
            pose("bottom", h, roll, pitch, roll > 0 ? 15.0 : (roll < 0 ? -15.0 : 0.0), -0.8 * pitch));
      }
    }
  }
  // Top camera: leaning forward 15/30 deg and looking down, rolled -10/+10 deg.
  for (double h : {0.19, 0.23}) {
    for (double roll : {-10.0, 10.0}) {
      for (double pitch : {15.0, 30.0}) {
        poses.push_back(pose("top", h, roll, pitch, roll > 0 ? 10.0 : -10.0, 29.0 - (pitch - 15.0)));
      }
    }
  }
  return poses;
}

ParamVector random_offsets(const ParamMask& enabled, double range_rad, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-range_rad, range_rad);
  ParamVector out{};
  for (int i = 0; i < kNumParams; ++i) {
    const double v = uniform(rng);
    out[i] = enabled[i] ? v : 0.0;
  }
  return out;
}

}  // namespace naoloop::calibration
