// What stands on the field besides its lines: the goals, the ball, other robots, and the colours of
// everything, in the field frame (common/localization/field/README.md: x towards the opponent goal,
// y left, z up, metres).
//
//   goal posts  white vertical cylinders on the goal lines at the field model's post centres, from
//               the ground to post_height_m, the crossbar (optional) a horizontal cylinder between
//               the tops of a goal's posts
//   ball        the SPL ball: a sphere of 100 mm diameter lying on the ground, white with black
//               patches (the 12 pentagons of a football, around an icosahedron's vertices)
//   robots      white upright cylinders standing on the ground (a NAO's silhouette, simplified)
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "calibration/camera/checkerboard.h"

namespace naoloop::field_render {

using camera::Rgb;

struct SceneRobot {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // field frame, the cylinder's axis
  double radius_m = 0.12;
  double height_m = 0.57;
};

struct FieldScene {
  std::optional<Eigen::Vector2d> ball_m;  // the ball's centre above this ground point
  double ball_radius_m = 0.05;
  std::vector<SceneRobot> robots;
  double post_radius_m = 0.05;  // SPL posts: 100 mm diameter
  double post_height_m = 0.8;
  bool crossbar = true;
};

struct SceneColours {
  Rgb carpet{45, 125, 50};
  Rgb line{235, 235, 230};
  Rgb floor{120, 105, 90};        // the hall's floor beyond the carpet
  Rgb background{165, 165, 160};  // above the horizon
  Rgb goal{240, 240, 240};
  Rgb ball_white{240, 240, 240};
  Rgb ball_black{30, 30, 30};
  Rgb robot{215, 215, 220};
};

}  // namespace naoloop::field_render
