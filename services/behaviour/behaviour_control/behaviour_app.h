// naoloop-behaviour: one robot's behaviour on DDS (common/behaviour/core's Behaviour between its
// samples): from its pose, its team's decision and the game to its walk requests.
//
// READS   naoloop/robot_pose     (RobotPose, best effort; own key, from naoloop-localization): the
//                                pose and its covariance (the spread widens the post tolerance; a
//                                position standard deviation above 1 m stands: lost)
//         naoloop/team_decision  (TeamDecision, reliable; own key, from naoloop-team): the robot's
//                                role and target (its player is the decision's `player`), the
//                                Palang's post, and the team ball behind the Leader's target
//                                (behaviour_wire.h)
//         naoloop/game_control   (GameControl, durable latest; own key, relayed by naoloop-team):
//                                state, kick-off, this robot's penalty
// WRITES  naoloop/walk_request   (WalkRequest, reliable, transient local; own key): rate_hz times a
//                                second, start_cycle 0 (at once), request_id counting up; all zero
//                                (MOTION_STAND) while the pose is older than pose_timeout_s, the
//                                decision older than decision_timeout_s or the game older than
//                                game_timeout_s (by arrival; nothing received: stale)
// A sample that is not one (NaN, a covariance that is not one, a player outside 1..5) is refused
// and counted; the last good one stays (and goes stale).
// PARAMETERS
//   robot_id; rate_hz (10); pose_timeout_s (1), decision_timeout_s (2), game_timeout_s (5);
//   formation_file (the Leader's behind-the-ball distance; default config/team/formation.yaml);
//   kick (true: the Leader kicks, Walk2014; false: it dribbles, the preview engine);
//   duration_s (0: until stopped)
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"

namespace naoloop::behaviour_control {

struct BehaviourConfig {
  std::string robot_id;
  double rate_hz = 10.0;
  double pose_timeout_s = 1.0;
  double decision_timeout_s = 2.0;
  double game_timeout_s = 5.0;
  std::string formation_file;  // empty: config/team/formation.yaml
  bool kick = true;
  double duration_s = 0.0;
};

struct BehaviourSummary {
  std::uint64_t poses = 0, poses_refused = 0, decisions = 0, decisions_refused = 0, game_packets = 0;
  std::uint64_t requests = 0, stale_cycles = 0, walk_cycles = 0, kicks = 0;
};

class BehaviourApp final : public util::Application {
 public:
  // Throws util::InputError for a bad configuration or formation file.
  BehaviourApp(const dds::DdsOptions& dds_options, const BehaviourConfig& config);
  ~BehaviourApp() override;
  // Until stop() or duration_s: one JSON line on stdout when ready, one at the end with the counters.
  void run() override;
  void stop() override { stop_.request(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  util::StopSignal stop_;
};

}  // namespace naoloop::behaviour_control
