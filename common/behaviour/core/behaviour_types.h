// What the behaviour decides from and what it decides.
//
// FRAMES (written once for common/behaviour)
//   field  common/team/core/team_state.h: origin at the centre of the field, x towards the opponent
//          goal, y to the left seen from our goal; metres; theta counter-clockwise from +x, radians.
//          Every pose, target and ball of the inputs is in it.
//   robot  the robot on the ground: origin below the torso, x forward, y left; theta counter-clockwise
//          seen from above. The walk command's speeds are in it (idl/motion.idl WalkRequest's torso
//          frame on the ground). A field point p seen from pose P: R(-P.theta) (p - P.xy).
#pragma once

#include "team/core/field_geometry.h"
#include "team/core/roles.h"
#include "team/core/team_state.h"

namespace naoloop::behaviour {

// The robot's own localization: the pose and one standard deviation of its position and heading
// (from the estimate's covariance: the square root of the larger eigenvalue of the x-y block, and of
// the theta variance).
struct PoseEstimate {
  team::Pose2 pose;
  double position_std_m = 0.0;
  double heading_std_rad = 0.0;
};

// The ball the team plays, field frame.
struct TeamBall {
  bool known = false;
  double x_m = 0.0, y_m = 0.0;
  double age_s = 1e9;  // since it was last seen
};

// The game as the GameController tells it, for this robot.
struct GameView {
  team::GameState state = team::GameState::kInitial;
  bool our_kickoff = false;
  bool penalised = false;           // this robot
  double secs_since_playing = 0.0;  // since the last change to PLAYING (0 outside PLAYING)
};

// This robot's part of the team's decision.
struct TeamOrder {
  team::Role role = team::Role::kNone;
  team::Pose2 target;            // where the team wants it (field frame; theta: the final heading)
  bool palang_assigned = false;  // a teammate holds the Palang post
  team::Pose2 palang_post;       // that post (the kick-off pass goes there)
};

struct BehaviourInput {
  PoseEstimate own;
  TeamOrder order;
  TeamBall ball;
  GameView game;
};

enum class Motion { kStand, kWalk, kKick };
enum class KickFoot { kLeft, kRight };

// A walk request in the robot frame, within WalkLimits.
struct WalkCommand {
  Motion motion = Motion::kStand;
  double forward_mps = 0.0;
  double left_mps = 0.0;
  double turn_rad_s = 0.0;
  KickFoot kick_foot = KickFoot::kLeft;
};

// What the behaviour does this cycle, named for logs and tests.
enum class Action {
  kStand,         // INITIAL, SET, FINISHED, penalised, no role, lost
  kGoToPost,      // turn towards the target and walk
  kAlign,         // close to the target: omnidirectional to it, turning to its heading
  kAtPost,        // within tolerance: stand
  kKeepGoal,      // the keeper on the line between the ball and the goal centre
  kGoAroundBall,  // on the wrong side of the ball: to a point beside it
  kGoBehindBall,  // to the point behind the ball facing the aim
  kDribble,       // walking through the ball towards the aim
  kKick,          // the kick motion at the ball
};
const char* action_name(Action action);

struct BehaviourOutput {
  WalkCommand command;
  Action action = Action::kStand;
};

// What the behaviour asks of the walk: what the preview engine holds under a match's changing
// requests on the physics NAO, not what the engines accept (Walk2014 0.3 / 0.15 / 0.1 m/s and 0.8
// rad/s, the preview engine 0.35 / 0.25 / 0.2 m/s and 2.1 rad/s). Asked 0.3 m/s and 0.8 rad/s, all
// three robots of a quick sim-match fell 5-9 s into their first walk; at these limits two of three
// walked the minute through (services/motion/match_sim/README.md). The engine clamps again.
struct WalkLimits {
  double max_forward_mps = 0.15;
  double max_backward_mps = 0.1;
  double max_left_mps = 0.08;
  double max_turn_rad_s = 0.4;
};

struct GoToParameters {
  double arrive_m = 0.15;              // within this (and the heading tolerance): at the post
  double leave_m = 0.3;                // at the post until farther than this (no dithering)
  double heading_tolerance_rad = 0.2;  // at the post within this of the target's heading
  double align_distance_m = 0.6;       // closer: omnidirectional, turning to the target's heading
  double walk_bearing_rad = 0.6;       // farther: walk forward only while the target is within this
  double turn_gain_per_s = 1.5;        // turn rate per radian of heading error
  double position_gain_per_s = 1.0;    // speed per metre of position error (align)
  double std_tolerance_factor = 1.0;   // arrive_m grows to this many position standard deviations
};

struct BallParameters {
  double behind_ball_m = 0.25;        // the point the approach ends at, behind the ball on the aim line
  double detour_m = 0.45;             // on the wrong side of the ball: to this far beside it
  double behind_margin_m = 0.1;       // "behind the ball": at least this far behind it along the aim line
  double through_lateral_m = 0.12;    // and within this of the aim line,
  double through_heading_rad = 0.35;  // and facing the aim within this: walk through it
  double dribble_mps = 0.15;          // forward speed through the ball (the walk's limit)
  double dribble_lateral_gain_per_s = 1.5;  // sideways speed per metre of the ball's lateral offset
  bool kick = true;                         // the engine kicks (Walk2014); false: dribble only (preview)
  double kick_reach_m = 0.22;               // kick when the ball is this close in front (robot frame x)
  double foot_offset_m = 0.05;              // the feet's lateral offset from the torso (hip offset)
  double kick_lateral_tolerance_m = 0.04;   // the ball within this of a foot's line
  double kick_hold_s = 3.5;  // after a kick request: stand this long (Walk2014 stops at the next
                             // step boundary, then kicks for 2.95 s; each kick request arms one more)
  double max_age_s = 4.0;    // a ball seen longer ago is not played (go to the target)
};

struct KeeperParameters {
  double distance_from_goal_m = 0.55;  // on the ball-goal line, this far from the goal centre
  double max_abs_y_m = 0.5;            // within the goal's width (the posts at +-0.75 m)
};

struct KickoffParameters {
  double palang_window_s = 15.0;  // our kick-off: the Leader passes to the Palang this long
                                  // (common/team/core Formation::palang_duration_s)
  double receive_radius_m = 1.0;  // the Palang plays the ball once it is this close
  double defend_window_s = 10.0;  // their kick-off: stay out of the centre circle this long
};

struct BehaviourParameters {
  WalkLimits limits;
  GoToParameters go_to;
  BallParameters ball;
  KeeperParameters keeper;
  KickoffParameters kickoff;
  team::FieldGeometry field;
  double lost_position_std_m = 1.0;  // a position more uncertain than this: stand (lost)
};

}  // namespace naoloop::behaviour
