// Rigid transforms templated on the scalar type, so the same kinematics runs on double and on
// ceres::Jet (automatic derivatives).
//
// Convention, used everywhere in naoloop: `Transform<T> a_T_b` (written `T_a_b` in comments) maps
// coordinates in frame b to coordinates in frame a: p_a = T_a_b * p_b. Composition reads left to
// right along the frame chain: T_a_c = T_a_b * T_b_c. Lengths are metres, angles radians.
// Euler angles follow URDF's rpy: R = Rz(yaw) * Ry(pitch) * Rx(roll).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace naoloop::kinematics {

template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

template <typename T>
struct Transform {
  Matrix3<T> rotation = Matrix3<T>::Identity();
  Vector3<T> translation = Vector3<T>::Zero();

  static Transform Identity() { return Transform{}; }
  static Transform FromTranslation(const Vector3<T>& t) {
    Transform out;
    out.translation = t;
    return out;
  }
  static Transform FromRotation(const Matrix3<T>& r) {
    Transform out;
    out.rotation = r;
    return out;
  }

  Transform operator*(const Transform& other) const {
    Transform out;
    out.rotation = rotation * other.rotation;
    out.translation = rotation * other.translation + translation;
    return out;
  }
  Vector3<T> operator*(const Vector3<T>& point) const { return rotation * point + translation; }

  Transform inverse() const {
    Transform out;
    out.rotation = rotation.transpose();
    out.translation = -(out.rotation * translation);
    return out;
  }

  template <typename U>
  Transform<U> cast() const {
    Transform<U> out;
    out.rotation = rotation.template cast<U>();
    out.translation = translation.template cast<U>();
    return out;
  }

  // The 4x4 homogeneous matrix.
  Eigen::Matrix<T, 4, 4> matrix() const {
    Eigen::Matrix<T, 4, 4> m = Eigen::Matrix<T, 4, 4>::Identity();
    m.template topLeftCorner<3, 3>() = rotation;
    m.template topRightCorner<3, 1>() = translation;
    return m;
  }
};

using Transformd = Transform<double>;

template <typename T>
Matrix3<T> rotation_x(const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  Matrix3<T> r;
  r << T(1), T(0), T(0), T(0), c, -s, T(0), s, c;
  return r;
}

template <typename T>
Matrix3<T> rotation_y(const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  Matrix3<T> r;
  r << c, T(0), s, T(0), T(1), T(0), -s, T(0), c;
  return r;
}

template <typename T>
Matrix3<T> rotation_z(const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  Matrix3<T> r;
  r << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
  return r;
}

// out = out * fixed, written out row by row (Eigen's products on Jet scalars copy temporaries),
// skipping an identity rotation or a zero translation: most URDF origins have one of them.
template <typename T>
void post_multiply(Transform<T>& out, const Transformd& fixed) {
  const bool rotates = !fixed.rotation.isIdentity(0.0);
  const bool moves = !fixed.translation.isZero(0.0);
  if (!rotates && !moves) return;
  const Eigen::Matrix3d& f = fixed.rotation;
  const Eigen::Vector3d& t = fixed.translation;
  for (int row = 0; row < 3; ++row) {
    const T a = out.rotation(row, 0), b = out.rotation(row, 1), c = out.rotation(row, 2);
    if (moves) out.translation(row) += a * t.x() + b * t.y() + c * t.z();
    if (rotates) {
      for (int col = 0; col < 3; ++col)
        out.rotation(row, col) = a * f(0, col) + b * f(1, col) + c * f(2, col);
    }
  }
}

// r = r * Rot_axis(angle) for axis 0, 1, 2 (x, y, z), in place: only the two columns orthogonal
// to the axis change, so no 3x3 product is formed (what makes it cheap for ceres::Jet).
template <typename T>
void post_rotate_about_axis(Matrix3<T>& r, int axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  for (int row = 0; row < 3; ++row) {
    const T ra = r(row, a), rb = r(row, b);
    r(row, a) = c * ra + s * rb;
    r(row, b) = c * rb - s * ra;
  }
}

// Rotation by `angle` about a unit axis given in double (Rodrigues' formula).
template <typename T>
Matrix3<T> axis_angle_rotation(const Eigen::Vector3d& unit_axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle), v = T(1) - c;
  const T x = T(unit_axis.x()), y = T(unit_axis.y()), z = T(unit_axis.z());
  Matrix3<T> r;
  r << c + x * x * v, x * y * v - z * s, x * z * v + y * s,  //
      y * x * v + z * s, c + y * y * v, y * z * v - x * s,   //
      z * x * v - y * s, z * y * v + x * s, c + z * z * v;
  return r;
}

// URDF rpy: R = Rz(yaw) * Ry(pitch) * Rx(roll).
template <typename T>
Matrix3<T> rpy_rotation(const T& roll, const T& pitch, const T& yaw) {
  return rotation_z(yaw) * rotation_y(pitch) * rotation_x(roll);
}

// Inverse of rpy_rotation (pitch in [-pi/2, pi/2]).
inline Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& r) {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  double roll, yaw;
  if (std::abs(std::cos(pitch)) < 1e-12) {  // gimbal lock: put everything in yaw
    roll = 0.0;
    yaw = std::atan2(-r(0, 1), r(1, 1));
  } else {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  }
  return {roll, pitch, yaw};
}

// Roll and pitch of a body whose orientation in a gravity-aligned frame (z up) is `r`, as an
// inertial unit reports them: the ZYX Euler roll and pitch, computed from the up vector seen in the
// body frame u = r^T * e_z: roll = atan2(u_y, u_z), pitch = atan2(-u_x, sqrt(u_y^2 + u_z^2)).
// Independent of the body's yaw.
template <typename T>
Eigen::Matrix<T, 2, 1> roll_pitch_from_up(const Matrix3<T>& r) {
  using std::atan2;
  using std::sqrt;
  const Vector3<T> up = r.row(2).transpose();  // r^T * (0, 0, 1)
  Eigen::Matrix<T, 2, 1> rp;
  rp(0) = atan2(up.y(), up.z());
  rp(1) = atan2(-up.x(), sqrt(up.y() * up.y() + up.z() * up.z()));
  return rp;
}

}  // namespace naoloop::kinematics
