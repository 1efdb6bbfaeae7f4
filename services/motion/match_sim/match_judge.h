// The judge of a simulated match: the only reader of the world's truth. Per robot its falls (the
// physics' fallen: torso tilted over 45 deg or below 0.15 m, counted when it starts), the distance
// its torso walked on the floor (sampled every team cycle), its true and estimated paths, and its
// localization error: each naoloop/robot_pose is stamped with the exposure of the image it came
// from (world_image_publisher.h), so it is paired with the truth of that image's instant exactly.
// The ball: touches (a player touching it, counted when a contact starts) and goals (the ball's
// centre behind a goal line between the posts, counted when it gets there); each robot's own ball
// estimate against the true ball at its image's instant.
// Field frame of match_world_config.h.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "motion/match_sim/world_image_publisher.h"
#include "motion/match_world/match_world.h"
#include "platform/dds/messages.h"

namespace naoloop::match_sim {

struct PathPoint {
  double time_s = 0.0;
  double x_m = 0.0, y_m = 0.0, heading_rad = 0.0;
};

struct RobotVerdict {
  int falls = 0;
  std::vector<double> fall_times_s;  // the simulated time of each fall
  double distance_m = 0.0;
  int poses = 0;            // robot_pose samples received
  int poses_paired = 0;     // of them paired with an image instant
  double rmse_m = 0.0;      // over the paired poses while playing and not penalised (NaN: none)
  double rmse_all_m = 0.0;  // over every paired pose (NaN: none)
  // Over the paired poses while playing and standing (not fallen at the image's instant): the
  // localization of a robot in play, apart from what a fall does to it (NaN: none).
  double rmse_upright_m = 0.0;
  std::vector<PathPoint> truth, estimate;
  std::vector<PathPoint> truth_at_estimate;  // the truth of each estimate's image instant
  // The robot's own ball (naoloop/ball_estimate), paired like the poses: how often it knew the ball
  // and how far its ball was from the true one then (NaN: never known).
  int ball_estimates_paired = 0;
  int ball_known = 0;
  double ball_rmse_m = 0.0;
};

struct MatchVerdict {
  std::vector<RobotVerdict> robots;
  int ball_touches = 0;
  int goals_for = 0, goals_against = 0;
};

class MatchJudge {
 public:
  explicit MatchJudge(int robots);
  // After each world cycle; `playing` is the GameController's state then, `penalised` each robot's
  // penalty (a penalised robot is out of play: its poses count in rmse_all_m only; empty: none).
  void on_cycle(const match_world::WorldTruth& truth, bool playing, const std::vector<bool>& penalised = {});
  // A robot's (1..N) pose, paired through the image instants.
  void on_pose(int robot, const msg::RobotPose& pose, const std::map<std::uint64_t, ImageInstant>& instants);
  // A robot's ball estimate, paired the same way.
  void on_ball(int robot, const msg::BallEstimate& ball,
               const std::map<std::uint64_t, ImageInstant>& instants);
  MatchVerdict verdict() const;

 private:
  struct Errors {
    double sum_sq_m2 = 0.0;
    int count = 0;
  };
  MatchVerdict v_;
  std::vector<bool> fallen_;
  std::vector<Errors> playing_errors_, all_errors_, upright_errors_, ball_errors_;
  std::vector<double> playing_since_s_;  // the simulated times the judge saw PLAYING start and end
  bool playing_ = false;
  std::vector<std::vector<double>> penalised_since_s_;  // per robot, the times its penalties began and ended
  std::vector<bool> penalised_;
  bool ball_touched_ = false, ball_in_goal_ = false;
  double next_sample_s_ = 0.0;
  bool in_play_at(std::size_t robot, double time_s) const;
};

}  // namespace naoloop::match_sim
