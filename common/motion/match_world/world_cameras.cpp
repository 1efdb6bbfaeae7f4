#include "motion/match_world/world_cameras.h"

#include <algorithm>

#include "calibration/camera/pinhole_camera.h"
#include "calibration/core/parameters.h"
#include "calibration/rig/template_robot.h"
#include "localization/field/field_dimensions.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::match_world {
namespace {

constexpr int kSamplesPerAxis = 1;  // one ray per pixel, as the physics backend's cameras

std::unique_ptr<field_render::FieldRenderer> renderer(const field::FieldModel& field, const char* camera,
                                                      int width_px, int height_px) {
  const auto intrinsics =
      camera::load_camera(camera::default_camera_path(), camera).scaled_to(width_px, height_px);
  return std::make_unique<field_render::FieldRenderer>(field, intrinsics, kSamplesPerAxis);
}

}  // namespace

calibration::ParamVector hidden_parameters(std::uint64_t world_seed, int robot) {
  const calibration::ParamVector drawn =
      rig::draw_hidden_parameters(world_seed + static_cast<std::uint64_t>(robot));
  calibration::ParamVector hidden{};
  for (const int first : {calibration::kTopCameraX, calibration::kBottomCameraX}) {
    for (int i = first; i < first + 3; ++i)
      hidden[static_cast<std::size_t>(i)] = drawn[static_cast<std::size_t>(i)];
  }
  return hidden;
}

WorldCameras::WorldCameras(const MatchWorld& world, int width_px, int height_px)
    : ball_radius_m_(0.5 * world.config().ball.diameter_m),
      nao_(kinematics::NaoModel::load_default()),
      field_(field::load_field_dimensions(field::default_field_path())),
      top_(renderer(field_, "top", width_px, height_px)),
      bottom_(renderer(field_, "bottom", width_px, height_px)) {
  for (int k = 0; k < world.robot_count(); ++k) {
    const calibration::ParamVector hidden = hidden_parameters(world.config().physics.seed, k);
    std::array<double, 6> xyz{};
    const double* top = calibration::camera_correction(hidden.data(), kinematics::CameraId::kTop);
    const double* bottom = calibration::camera_correction(hidden.data(), kinematics::CameraId::kBottom);
    std::copy(top, top + 3, xyz.begin());
    std::copy(bottom, bottom + 3, xyz.begin() + 3);
    corrections_.push_back(xyz);
  }
  settings_.samples_per_axis = kSamplesPerAxis;
}

WorldCameras::~WorldCameras() = default;

kinematics::Transformd WorldCameras::field_from_optical(const WorldTruth& truth, int robot,
                                                        kinematics::CameraId camera) const {
  const std::size_t k = static_cast<std::size_t>(robot);
  const physics::JointArray& q = truth.joint_positions_rad.at(k);
  const double head[2] = {q[robot::index(robot::Joint::kHeadYaw)], q[robot::index(robot::Joint::kHeadPitch)]};
  const double* correction = corrections_.at(k).data() + (camera == kinematics::CameraId::kTop ? 0 : 3);
  kinematics::Transformd field_from_torso;
  field_from_torso.rotation = truth.robots.at(k).torso_in_world.rotation();
  field_from_torso.translation = truth.robots.at(k).torso_in_world.translation();
  return field_from_torso * nao_.optical_in_torso(camera, head, correction);
}

field_render::FieldScene WorldCameras::scene_seen_by(const WorldTruth& truth, int robot) const {
  field_render::FieldScene scene;
  scene.ball_m = truth.ball.position_m.head<2>();
  scene.ball_radius_m = ball_radius_m_;
  for (std::size_t k = 0; k < truth.robots.size(); ++k) {
    if (static_cast<int>(k) == robot) continue;
    field_render::SceneRobot other;
    other.position_m = truth.robots[k].torso_in_world.translation().head<2>();
    scene.robots.push_back(other);
  }
  for (const FieldPose& at : truth.opponents) {  // where they are at the truth's instant
    field_render::SceneRobot other;
    other.position_m = Eigen::Vector2d(at.x_m, at.y_m);
    scene.robots.push_back(other);
  }
  return scene;
}

field_render::FieldFrame WorldCameras::render(const WorldTruth& truth, int robot, kinematics::CameraId camera,
                                              std::uint64_t seed) const {
  const field_render::FieldRenderer& r = camera == kinematics::CameraId::kTop ? *top_ : *bottom_;
  return r.render(field_from_optical(truth, robot, camera), scene_seen_by(truth, robot), settings_, seed);
}

}  // namespace naoloop::match_world
