#include "motion/walk/leg_ik.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace naoloop::walk {
namespace {

using kinematics::Leg;
using kinematics::Transformd;
using Vector11 = Eigen::Matrix<double, 11, 1>;
using Matrix11 = Eigen::Matrix<double, 11, 11>;

// Unknowns: x(0) HipYawPitch, x(1..5) left HipRoll..AnkleRoll, x(6..10) right HipRoll..AnkleRoll.
LegAngles to_angles(const Vector11& x) {
  LegAngles a;
  a.left_rad[0] = a.right_rad[0] = x(0);
  for (int i = 1; i < 6; ++i) {
    a.left_rad[i] = x(i);
    a.right_rad[i] = x(5 + i);
  }
  return a;
}

Vector11 from_angles(const LegAngles& a) {
  Vector11 x;
  x(0) = a.left_rad[0];
  for (int i = 1; i < 6; ++i) {
    x(i) = a.left_rad[i];
    x(5 + i) = a.right_rad[i];
  }
  return x;
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

}  // namespace

std::array<Transformd, 2> LegIk::soles_in_torso(const LegAngles& angles) const {
  return {model_.sole_in_torso(Leg::kLeft, angles.left_rad.data()),
          model_.sole_in_torso(Leg::kRight, angles.right_rad.data())};
}

LegIkResult LegIk::solve(const Transformd& left_target, const Transformd& right_target,
                         const LegAngles* start) const {
  const auto residual = [&](const Vector11& x) {
    const std::array<Transformd, 2> soles = soles_in_torso(to_angles(x));
    const Eigen::Vector3d left_rot = rotation_log(left_target.rotation.transpose() * soles[0].rotation);
    const Eigen::Vector3d right_rot = rotation_log(right_target.rotation.transpose() * soles[1].rotation);
    Vector11 r;
    r.segment<3>(0) = soles[0].translation - left_target.translation;
    r.segment<3>(3) = soles[1].translation - right_target.translation;
    r.segment<2>(6) = left_rot.head<2>();
    r.segment<2>(8) = right_rot.head<2>();
    r(10) = left_rot(2) - right_rot(2);
    return r;
  };

  Vector11 x;
  if (start != nullptr) {
    x = from_angles(*start);
  } else {  // knees bent, soles below the hips, flat
    x.setZero();
    for (int o : {0, 5}) {
      x(o + 2) = -0.4;
      x(o + 3) = 0.8;
      x(o + 4) = -0.4;
    }
  }

  Vector11 r = residual(x);
  double lambda = 1e-9;
  for (int iteration = 0; iteration < 60 && r.cwiseAbs().maxCoeff() > 1e-12; ++iteration) {
    Matrix11 jac;
    for (int k = 0; k < 11; ++k) {
      constexpr double h = 1e-7;
      Vector11 xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      jac.col(k) = (residual(xp) - residual(xm)) / (2 * h);
    }
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      const Matrix11 a = jac.transpose() * jac + lambda * Matrix11::Identity();
      Vector11 step = -a.partialPivLu().solve(jac.transpose() * r);
      if (step.norm() > 0.3) step *= 0.3 / step.norm();  // short steps keep the knee-forward branch
      const Vector11 candidate = x + step;
      const Vector11 rc = residual(candidate);
      if (rc.norm() < r.norm()) {
        x = candidate;
        r = rc;
        lambda = std::max(lambda * 0.1, 1e-12);
        improved = true;
      } else {
        lambda = std::max(lambda * 10.0, 1e-6);
      }
    }
    if (!improved) break;
  }
  LegIkResult out;
  out.angles = to_angles(x);
  out.max_residual = r.cwiseAbs().maxCoeff();
  out.converged = out.max_residual < 1e-9;
  return out;
}

}  // namespace naoloop::walk
