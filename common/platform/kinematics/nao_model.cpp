#include "platform/kinematics/nao_model.h"

#include <stdexcept>

#include "platform/util/config_dir.h"

namespace naoloop::kinematics {

const char* camera_name(CameraId camera) { return camera == CameraId::kTop ? "top" : "bottom"; }

CameraId camera_from_name(const std::string& name) {
  if (name == "top") return CameraId::kTop;
  if (name == "bottom") return CameraId::kBottom;
  throw std::invalid_argument("unknown camera '" + name + "' (expected 'top' or 'bottom')");
}

NaoModel::NaoModel(RobotModel model, NaoFrameNames frames)
    : robot_(std::move(model)), frames_(std::move(frames)) {
  for (const std::string* link : {&frames_.torso, &frames_.left_sole, &frames_.right_sole,
                                  &frames_.top_camera, &frames_.bottom_camera}) {
    if (!robot_.has_link(*link)) {
      throw std::invalid_argument("NAO model '" + robot_.source() + "' has no link '" + *link + "'");
    }
  }
  const std::vector<std::string> left(kLeftLegJointNames.begin(), kLeftLegJointNames.end());
  const std::vector<std::string> right(kRightLegJointNames.begin(), kRightLegJointNames.end());
  const std::vector<std::string> head(kHeadJointNames.begin(), kHeadJointNames.end());
  for (const auto& names : {left, right, head}) {
    for (const std::string& j : names) {
      if (!robot_.has_joint(j))
        throw std::invalid_argument("NAO model '" + robot_.source() + "' has no joint '" + j + "'");
    }
  }
  left_sole_torso_ = robot_.chain(frames_.left_sole, frames_.torso);
  right_sole_torso_ = robot_.chain(frames_.right_sole, frames_.torso);
  left_slots_ = left_sole_torso_.slots_in(left);
  right_slots_ = right_sole_torso_.slots_in(right);
  torso_sole_[0] = robot_.chain(frames_.torso, frames_.left_sole);
  torso_sole_[1] = robot_.chain(frames_.torso, frames_.right_sole);
  torso_sole_slots_[0] = torso_sole_[0].slots_in(left);
  torso_sole_slots_[1] = torso_sole_[1].slots_in(right);
  const std::string* camera_frames[2] = {&frames_.top_camera, &frames_.bottom_camera};
  const std::string* optical_frames[2] = {&frames_.top_optical, &frames_.bottom_optical};
  for (int c = 0; c < 2; ++c) {
    torso_camera_[c] = robot_.chain(frames_.torso, *camera_frames[c]);
    head_slots_[c] = torso_camera_[c].slots_in(head);
    if (robot_.has_link(*optical_frames[c])) {
      const KinematicChain optical = robot_.chain(*camera_frames[c], *optical_frames[c]);
      if (!optical.variables().empty()) {
        throw std::invalid_argument("NAO model: a joint moves between " + *camera_frames[c] + " and " +
                                    *optical_frames[c]);
      }
      camera_optical_[c] = optical.transform<double>(nullptr);
    } else {
      camera_optical_[c] = Transformd::FromRotation(rpy_rotation(-M_PI / 2, 0.0, -M_PI / 2));
    }
  }
}

NaoModel NaoModel::load(const std::string& urdf_path, NaoFrameNames frames) {
  return NaoModel(RobotModel::from_urdf_file(urdf_path), std::move(frames));
}

NaoModel NaoModel::load_default() { return load(util::config_path("robots/nao.urdf")); }

const std::string& NaoModel::camera_frame(CameraId camera) const {
  return camera == CameraId::kTop ? frames_.top_camera : frames_.bottom_camera;
}
const std::string& NaoModel::optical_frame(CameraId camera) const {
  return camera == CameraId::kTop ? frames_.top_optical : frames_.bottom_optical;
}

std::array<double, 2> NaoModel::limits_rad(const std::string& joint) const {
  const JointInfo& j = robot_.joint(joint);
  if (!j.has_limits) throw std::invalid_argument("joint '" + joint + "' has no limits in the model");
  return {j.lower, j.upper};
}

}  // namespace naoloop::kinematics
