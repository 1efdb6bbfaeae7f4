#include "platform/kinematics/stance_ik.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace naoloop::kinematics {
namespace {

constexpr int kUnknowns = 14;   // HipYawPitch, 5 left, 5 right, hip centre x and y, torso yaw
constexpr int kEquations = 12;  // both sole poses

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

struct StanceProblem {
  const NaoModel& model;
  const FeetPlacement& feet;
  const StancePose& pose;
  double hyp_delta;
  Eigen::Vector3d hip_centre_in_torso;

  void legs(const Eigen::Matrix<double, kUnknowns, 1>& x, std::array<double, 6>& left,
            std::array<double, 6>& right) const {
    left[0] = x(0);
    right[0] = x(0) + hyp_delta;
    for (int i = 1; i < 6; ++i) {
      left[i] = x(i);
      right[i] = x(5 + i);
    }
  }

  Transformd torso_in_feet(double hip_x, double hip_y, double yaw) const {
    Transformd t;
    t.rotation = rpy_rotation(pose.torso_roll_rad, pose.torso_pitch_rad, yaw);
    const Eigen::Vector3d hip(hip_x, hip_y, pose.hip_height_m);
    t.translation = hip - t.rotation * hip_centre_in_torso;
    return t;
  }

  Eigen::Matrix<double, kEquations, 1> residual(const Eigen::Matrix<double, kUnknowns, 1>& x) const {
    std::array<double, 6> left, right;
    legs(x, left, right);
    const Transformd f_torso = torso_in_feet(x(11), x(12), x(13));
    const Transformd f_lsole = f_torso * model.sole_in_torso(Leg::kLeft, left.data());
    const Transformd f_rsole = f_torso * model.sole_in_torso(Leg::kRight, right.data());
    Eigen::Matrix<double, kEquations, 1> r;
    r.segment<3>(0) = f_lsole.translation - feet.left_sole_in_feet.translation;
    r.segment<3>(3) = rotation_log(feet.left_sole_in_feet.rotation.transpose() * f_lsole.rotation);
    r.segment<3>(6) = f_rsole.translation - feet.right_sole_in_feet.translation;
    r.segment<3>(9) = rotation_log(feet.right_sole_in_feet.rotation.transpose() * f_rsole.rotation);
    return r;
  }
};

using Unknowns = Eigen::Matrix<double, kUnknowns, 1>;
using Residual = Eigen::Matrix<double, kEquations, 1>;

// Initial guess: legs straight down from the hips, knee bent for the hip height.
Unknowns initial_guess(const StancePose& pose) {
  const double thigh = 0.100, tibia = 0.1029, sole = 0.04511;
  const double d = std::clamp(pose.hip_height_m - sole, 0.05, thigh + tibia - 1e-6);
  const double knee =
      std::acos(std::clamp((d * d - thigh * thigh - tibia * tibia) / (2 * thigh * tibia), -1.0, 1.0));
  const double beta = std::asin(std::clamp(tibia * std::sin(knee) / d, -1.0, 1.0));
  Unknowns x = Unknowns::Zero();
  for (int leg = 0; leg < 2; ++leg) {
    const int o = leg == 0 ? 0 : 5;
    x(o + 1) = -pose.torso_roll_rad;          // hip roll
    x(o + 2) = -beta - pose.torso_pitch_rad;  // hip pitch
    x(o + 3) = knee;                          // knee
    x(o + 4) = -(knee - beta);                // ankle pitch
    x(o + 5) = 0.0;                           // ankle roll
  }
  x(11) = pose.hip_forward_m;
  x(12) = 0.0;
  x(13) = pose.torso_yaw_rad;
  return x;
}

// Damped minimum-norm Newton steps (12 equations, 14 unknowns: the solution closest to the start
// on the solution manifold), central-difference Jacobian; the residual decides the accuracy.
// Moves x to the solution and returns its residual.
Residual solve_newton(const StanceProblem& problem, Unknowns& x) {
  double lambda = 1e-6;
  Residual r = problem.residual(x);
  for (int iteration = 0; iteration < 400 && r.norm() > 1e-13; ++iteration) {
    Eigen::Matrix<double, kEquations, kUnknowns> jac;
    for (int k = 0; k < kUnknowns; ++k) {
      const double h = 1e-7;
      Unknowns xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      jac.col(k) = (problem.residual(xp) - problem.residual(xm)) / (2 * h);
    }
    bool improved = false;
    for (int attempt = 0; attempt < 20 && !improved; ++attempt) {
      const Eigen::Matrix<double, kEquations, kEquations> a =
          jac * jac.transpose() + lambda * Eigen::Matrix<double, kEquations, kEquations>::Identity();
      Unknowns step = -jac.transpose() * a.ldlt().solve(r);
      if (step.norm() > 0.05) step *= 0.05 / step.norm();  // short steps: stay on the nearest branch
      const Unknowns candidate = x + step;
      const Residual rc = problem.residual(candidate);
      if (rc.norm() < r.norm()) {
        x = candidate;
        r = rc;
        lambda = std::max(lambda * 0.1, 1e-12);
        improved = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return r;
}

// The joints of a solution outside their URDF limits, one line each.
std::vector<std::string> limit_violations(const RobotModel& robot, const StanceSolution& solution) {
  std::vector<std::string> out;
  for (const auto& [name, angle] : solution.joint_angles_rad()) {
    const JointInfo& j = robot.joint(name);
    if (!j.has_limits) continue;
    std::ostringstream msg;
    if (angle < j.lower) {
      msg << name << " = " << angle << " rad below " << j.lower << " rad";
    } else if (angle > j.upper) {
      msg << name << " = " << angle << " rad above " << j.upper << " rad";
    } else {
      continue;
    }
    out.push_back(msg.str());
  }
  return out;
}

}  // namespace

std::map<std::string, double> StanceSolution::joint_angles_rad() const {
  std::map<std::string, double> out;
  for (int i = 0; i < kLegJoints; ++i) {
    out[kLeftLegJointNames[i]] = left_leg_rad[i];
    out[kRightLegJointNames[i]] = right_leg_rad[i];
  }
  out[kHeadJointNames[0]] = head_rad[0];
  out[kHeadJointNames[1]] = head_rad[1];
  return out;
}

StanceSolution solve_stance(const NaoModel& model, const FeetPlacement& feet, const StancePose& pose,
                            double right_minus_left_hyp_rad) {
  const RobotModel& robot = model.robot();
  const Eigen::Vector3d hip_centre = 0.5 * (robot.joint(kLeftLegJointNames[0]).origin.translation +
                                            robot.joint(kRightLegJointNames[0]).origin.translation);
  StanceProblem problem{model, feet, pose, right_minus_left_hyp_rad, hip_centre};

  Unknowns x = initial_guess(pose);
  const Residual r = solve_newton(problem, x);
  if (!(r.cwiseAbs().maxCoeff() < 1e-10)) {
    std::ostringstream msg;
    msg << "stance out of reach: torso rpy (" << pose.torso_roll_rad << ", " << pose.torso_pitch_rad << ", "
        << pose.torso_yaw_rad << ") rad, hip height " << pose.hip_height_m << " m: both feet cannot be placed"
        << " (remaining error " << r.cwiseAbs().maxCoeff() << ")";
    throw std::runtime_error(msg.str());
  }

  StanceSolution out;
  std::array<double, 6> left, right;
  problem.legs(x, left, right);
  out.left_leg_rad = left;
  out.right_leg_rad = right;
  out.head_rad = {pose.head_yaw_rad, pose.head_pitch_rad};
  out.torso_in_feet = problem.torso_in_feet(x(11), x(12), x(13));
  out.max_residual = r.cwiseAbs().maxCoeff();
  out.limit_violations = limit_violations(robot, out);
  return out;
}

}  // namespace naoloop::kinematics
