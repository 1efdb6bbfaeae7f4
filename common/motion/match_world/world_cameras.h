// What each robot's two cameras see of the match world: the SPL field (common/localization/
// field_render) from the camera's true optical frame, with the ball and the other players standing on
// it. The renderer's part of a match; publishing the images is its caller's (a DDS adapter).
//
// Robot k's cameras are those of the simulated NAO of seed world_seed + k (the robot whose noise it
// draws): their hidden offsets are rig::draw_hidden_parameters(seed + k)'s camera corrections, as the
// sensing service's physics backend does for one robot (services/robot/sensing/physics_backend.cpp).
//   T_field_optical = T_field_torso (MuJoCo's torso, the truth) * optical_in_torso(camera, true head
//                     angles, hidden correction)            (kinematics::NaoModel)
// Frames: the field frame of match_world_config.h; the optical frame x right, y down, z along the view.
// The scene a robot sees, all of it from the truth it is given (the world's at one instant): the ball
// at its ground point, every other player (ours at its torso, the opponents at their poses then,
// walking ones where they have walked) as field_render's upright cylinder; never itself.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "calibration/core/parameters.h"
#include "localization/field/field_model.h"
#include "localization/field_render/field_renderer.h"
#include "motion/match_world/match_world.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::match_world {

// The hidden calibration parameters of robot `robot` (0-based) of a world of seed `world_seed`: the
// camera corrections of rig::draw_hidden_parameters(world_seed + robot), every joint and inertial
// offset zero (the physics NAO's encoders and IMU read true). A calibration rig that simulates this
// robot is given exactly these (services/motion/match_sim/match_calibration.h); the judge's truth.
calibration::ParamVector hidden_parameters(std::uint64_t world_seed, int robot);

class WorldCameras {
 public:
  // The world's robots' cameras at width x height pixels (config/cameras' top and bottom, scaled);
  // the field of config/field. Throws util::InputError for unreadable files.
  WorldCameras(const MatchWorld& world, int width_px, int height_px);
  ~WorldCameras();
  WorldCameras(const WorldCameras&) = delete;  // the renderers hold the field by reference
  WorldCameras& operator=(const WorldCameras&) = delete;

  kinematics::Transformd field_from_optical(const WorldTruth& truth, int robot,
                                            kinematics::CameraId camera) const;
  field_render::FieldScene scene_seen_by(const WorldTruth& truth, int robot) const;
  // The image (BGR) and its truth (the judge's); `seed` draws the sensor's noise.
  field_render::FieldFrame render(const WorldTruth& truth, int robot, kinematics::CameraId camera,
                                  std::uint64_t seed) const;

 private:
  std::vector<std::array<double, 6>> corrections_;  // per robot: top x y z, bottom x y z (rad)
  double ball_radius_m_;
  kinematics::NaoModel nao_;
  field::FieldModel field_;
  std::unique_ptr<field_render::FieldRenderer> top_, bottom_;
  field_render::FieldRenderSettings settings_;
};

}  // namespace naoloop::match_world
