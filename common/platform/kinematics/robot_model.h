// A robot's kinematic tree loaded from URDF (with urdfdom), and chains between any two links.
//
// The tree keeps what forward kinematics needs: for each joint its parent and child link, the
// fixed origin T_parent_joint, the unit axis (normalised on load: published URDFs write
// 0.707106 for 1/sqrt(2)), its type, limits, mimic and calibration tags. Visuals, collisions,
// inertias and sensors are ignored, so URDFs with meshes and many fixed frames load as well.
//
// A joint at angle q contributes T_parent_child(q) = T_origin * Rot(axis, q) (revolute and
// continuous) or T_origin * Trans(axis * q) (prismatic); fixed joints contribute T_origin.
// URDF <calibration> tags are kept but never applied by the kinematics: callers add them when
// they want a calibrated model (see JointInfo::calibration_rising_rad).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "platform/kinematics/rigid_transform.h"

namespace naoloop::kinematics {

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

struct JointMimic {
  std::string master;  // joint whose value this joint copies
  double multiplier = 1.0;
  double offset = 0.0;  // rad (or m for prismatic)
};

struct JointInfo {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent_link;
  std::string child_link;
  Transformd origin;                                // T_parent_joint
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in the joint frame
  bool has_limits = false;
  double lower = 0.0;  // rad (or m)
  double upper = 0.0;
  std::optional<JointMimic> mimic;
  std::optional<double> calibration_rising_rad;  // the URDF's <calibration rising="..."/>

  bool movable() const { return type != JointType::kFixed; }
};

// A path through the tree from one link to another (up towards the root, then down).
// Consecutive fixed joints are merged when the chain is built, so evaluation costs one transform
// product per movable joint. Each movable joint on the path is a "variable"; values are passed in
// variables() order, or through a caller's own array and a slot map.
class KinematicChain {
 public:
  const std::string& from_link() const { return from_; }
  const std::string& to_link() const { return to_; }
  // Movable joints along the path, in path order.
  const std::vector<std::string>& variables() const { return variables_; }

  // T_from_to for joint values in variables() order.
  template <typename T>
  Transform<T> transform(const T* values) const {
    return evaluate<T>([values](int v) { return values[v]; });
  }

  // T_from_to, variable v taking values[slot[v]]: lets a caller keep its own joint order.
  template <typename T>
  Transform<T> transform(const T* values, const std::vector<int>& slot) const {
    return evaluate<T>([values, &slot](int v) { return values[slot[v]]; });
  }

  // out = out * T_from_to, in place, variable v taking values[slot[v]]. Cheaper than a product with
  // transform() for ceres::Jet: the fixed parts enter as double (mixed products) and each joint
  // only mixes two columns, so no 3x3 product of Jets is formed.
  template <typename T>
  void append_to(Transform<T>& out, const T* values, const std::vector<int>& slot) const {
    for (const Step& step : steps_) {
      post_multiply(out, step.fixed_before);
      const T q = step.reverse ? T(-values[slot[step.variable]]) : values[slot[step.variable]];
      apply_motion(out, step, q);
    }
    post_multiply(out, fixed_after_);
  }

  // For each variable, its index in `names`; throws std::invalid_argument naming a missing one.
  std::vector<int> slots_in(const std::vector<std::string>& names) const;

 private:
  friend class RobotModel;
  struct Step {
    Transformd fixed_before;  // fixed transform applied before the joint motion
    JointType type = JointType::kRevolute;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    int variable = 0;
    bool reverse = false;  // walked child -> parent: the motion is inverted
    int axis_index = -1;   // 0, 1, 2 when the axis is +-x, +-y, +-z; -1 for any other axis
    double axis_sign = 1.0;
  };

  // Evaluation avoids needless products for ceres::Jet: fixed transforms stay in double (mixed
  // products, Ceres defines the Eigen traits), and rotations about a frame axis mix two columns.
  template <typename T>
  static void apply_motion(Transform<T>& out, const Step& step, const T& q) {
    if (step.type == JointType::kPrismatic) {
      out.translation = out.translation + out.rotation * step.axis * q;
    } else if (step.axis_index < 0) {
      out.rotation = (out.rotation * axis_angle_rotation(step.axis, q)).eval();
    } else {
      post_rotate_about_axis(out.rotation, step.axis_index, T(step.axis_sign * q));
    }
  }

  template <typename T, typename Get>
  Transform<T> evaluate(Get get) const {
    Transform<T> out;
    bool first = true;
    for (const Step& step : steps_) {
      if (first) {
        out = step.fixed_before.cast<T>();
        first = false;
      } else {
        post_multiply(out, step.fixed_before);
      }
      const T q = step.reverse ? T(-get(step.variable)) : T(get(step.variable));
      apply_motion(out, step, q);
    }
    if (first) return fixed_after_.cast<T>();
    post_multiply(out, fixed_after_);
    return out;
  }

  std::string from_, to_;
  std::vector<std::string> variables_;
  std::vector<Step> steps_;
  Transformd fixed_after_;
};

class RobotModel {
 public:
  // Throws std::runtime_error naming the file or the problem when the URDF cannot be used.
  static RobotModel from_urdf_file(const std::string& path);
  static RobotModel from_urdf_string(const std::string& xml, const std::string& source_name = "<string>");

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }  // file path or "<string>"
  const std::string& urdf_xml() const { return xml_; }   // the text it was loaded from
  const std::string& root_link() const { return root_; }

  bool has_link(const std::string& link) const;
  bool has_joint(const std::string& joint) const { return joints_.count(joint) > 0; }
  const JointInfo& joint(const std::string& name) const;  // throws std::invalid_argument
  // The joint whose child is `link` (nullptr at the root). Throws for an unknown link.
  const JointInfo* parent_joint(const std::string& link) const;
  std::vector<std::string> movable_joints() const;

  // Chain from link `from` to link `to`; throws std::invalid_argument naming an unknown link.
  KinematicChain chain(const std::string& from, const std::string& to) const;

  // T_from_to for joint values by name. Joints not given are 0; a mimic joint follows its master
  // (giving a mimic joint's value explicitly is an error, so the coupling cannot be broken by
  // accident). With apply_calibration, each joint's own <calibration rising> is added to its value
  // (a mimic joint copies its master's uncalibrated value, as one shared encoder reading would).
  Transformd transform(const std::string& from, const std::string& to,
                       const std::map<std::string, double>& joint_values,
                       bool apply_calibration = false) const;

 private:
  std::string name_, source_, xml_, root_;
  std::map<std::string, JointInfo> joints_;
  std::map<std::string, std::string> parent_joint_of_link_;  // link -> joint ("" for the root)
};

}  // namespace naoloop::kinematics
