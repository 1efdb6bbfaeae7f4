// JSON views of the team and localization topics (idl/team.idl, idl/localization.idl), declared in
// json_codec.h.
#include "platform/dds/json_codec.h"

namespace naoloop::dds {
namespace {

using json = nlohmann::ordered_json;

json pose(const msg::FieldPose& p) {
  return json{{"x_m", p.x_m()}, {"y_m", p.y_m()}, {"theta_rad", p.theta_rad()}};
}

const char* game_state_name(msg::TeamGameState s) {
  switch (s) {
    case msg::TEAM_GAME_INITIAL:
      return "initial";
    case msg::TEAM_GAME_READY:
      return "ready";
    case msg::TEAM_GAME_SET:
      return "set";
    case msg::TEAM_GAME_PLAYING:
      return "playing";
    case msg::TEAM_GAME_FINISHED:
      return "finished";
    case msg::TEAM_GAME_STANDBY:
      return "standby";
  }
  return "unknown";
}

const char* team_method_name(msg::TeamAssignmentMethod method) {
  switch (method) {
    case msg::TEAM_METHOD_POSTS_ROLES:
      return "posts_roles";
    case msg::TEAM_METHOD_AUCTION:
      return "auction";
    case msg::TEAM_METHOD_CLAIMS:
      return "claims";
  }
  return "unknown";
}

}  // namespace

const char* team_role_name(msg::TeamRole role) {
  switch (role) {
    case msg::TEAM_ROLE_GOALKEEPER:
      return "GoalKeeper";
    case msg::TEAM_ROLE_DEFENDER:
      return "Defender";
    case msg::TEAM_ROLE_LEADER:
      return "Leader";
    case msg::TEAM_ROLE_LEADER2:
      return "Leader2";
    case msg::TEAM_ROLE_SUPPORTER:
      return "Supporter";
    case msg::TEAM_ROLE_PALANG:
      return "Palang";
    case msg::TEAM_ROLE_HALFBACK:
      return "Halfback";
    case msg::TEAM_ROLE_FORWARD:
      return "Forward";
    case msg::TEAM_ROLE_NONE:
      return "None";
  }
  return "unknown";
}

json to_json(const msg::TeamState& m) {
  return json{{"robot_id", m.robot_id()},
              {"stamp_ns", m.stamp_ns()},
              {"cycle", m.cycle()},
              {"team_number", m.team_number()},
              {"player", m.player()},
              {"pose", pose(m.pose())},
              {"pose_std_m", m.pose_std_m()},
              {"pose_from_localization", m.pose_from_localization()},
              {"ball_seen", m.ball_seen()},
              {"ball_x_m", m.ball_x_m()},
              {"ball_y_m", m.ball_y_m()},
              {"ball_age_s", m.ball_age_s()},
              {"fallen", m.fallen()},
              {"penalised", m.penalised()},
              {"intention", team_role_name(m.intention())},
              {"assignment_hash", m.assignment_hash()},
              {"messages_sent", m.messages_sent()},
              {"messages_received", m.messages_received()},
              {"messages_dropped", m.messages_dropped()},
              {"gc_packets_received", m.gc_packets_received()},
              {"gc_packets_dropped", m.gc_packets_dropped()},
              {"sends_held_by_budget", m.sends_held_by_budget()}};
}

json to_json(const msg::TeamDecision& m) {
  json roles = json::object(), targets = json::object(), tasks = json::object();
  for (int p = 1; p < 6; ++p) {
    const std::string key = std::to_string(p);
    roles[key] = team_role_name(m.role_of_player()[p]);
    targets[key] = pose(m.target_of_player()[p]);
    tasks[key] = m.task_of_player()[p];
  }
  return json{{"robot_id", m.robot_id()},
              {"stamp_ns", m.stamp_ns()},
              {"cycle", m.cycle()},
              {"player", m.player()},
              {"method", team_method_name(m.method())},
              {"role_of_player", roles},
              {"target_of_player", targets},
              {"task_of_player", tasks},
              {"hash", m.hash()},
              {"teammates_heard", m.teammates_heard()}};
}

json to_json(const msg::TeamPerception& m) {
  return json{{"robot_id", m.robot_id()}, {"cycle", m.cycle()},           {"time_s", m.time_s()},
              {"pose", pose(m.pose())},   {"pose_std_m", m.pose_std_m()}, {"ball_seen", m.ball_seen()},
              {"ball_x_m", m.ball_x_m()}, {"ball_y_m", m.ball_y_m()},     {"ball_age_s", m.ball_age_s()},
              {"fallen", m.fallen()}};
}

json to_json(const msg::GameControl& m) {
  std::vector<int> penalties;
  for (int p = 1; p < 21; ++p) penalties.push_back(m.penalty_of_player()[p]);
  return json{{"robot_id", m.robot_id()},
              {"stamp_ns", m.stamp_ns()},
              {"packet_number", m.packet_number()},
              {"state", game_state_name(m.state())},
              {"set_play", m.set_play()},
              {"first_half", m.first_half()},
              {"kicking_team", m.kicking_team()},
              {"our_kickoff", m.our_kickoff()},
              {"secs_remaining", m.secs_remaining()},
              {"secondary_time", m.secondary_time()},
              {"team_number", m.team_number()},
              {"opponent_team_number", m.opponent_team_number()},
              {"message_budget", m.message_budget()},
              {"penalty_of_player", penalties},
              {"packets_received", m.packets_received()},
              {"packets_dropped", m.packets_dropped()}};
}

const char* field_feature_type_name(msg::FieldFeatureType type) {
  switch (type) {
    case msg::FEATURE_LINE:
      return "line";
    case msg::FEATURE_L_CORNER:
      return "L";
    case msg::FEATURE_T_JUNCTION:
      return "T";
    case msg::FEATURE_X_CROSS:
      return "X";
    case msg::FEATURE_CENTRE_CIRCLE:
      return "centre_circle";
    case msg::FEATURE_PENALTY_MARK:
      return "penalty_mark";
    case msg::FEATURE_GOAL_POST:
      return "goal_post";
    case msg::FEATURE_BALL:
      return "ball";
  }
  return "unknown";
}

json to_json(const msg::FieldFeatures& m) {
  json features = json::array();
  for (const auto& f : m.features()) {
    features.push_back({{"type", field_feature_type_name(f.type())},
                        {"x_m", f.x_m()},
                        {"y_m", f.y_m()},
                        {"covariance_m2", f.covariance_m2()},
                        {"own_covariance_m2", f.own_covariance_m2()},
                        {"shared_jacobian", f.shared_jacobian()},
                        {"orientation_rad", f.orientation_rad()},
                        {"orientation_stddev_rad", f.orientation_stddev_rad()},
                        {"u_px", f.u_px()},
                        {"v_px", f.v_px()}});
  }
  return json{{"robot_id", m.robot_id()},
              {"camera", camera_name(m.camera())},
              {"stamp_ns", m.stamp_ns()},
              {"image_sequence_number", m.image_sequence_number()},
              {"persistent_variance_rad2", m.persistent_variance_rad2()},
              {"white_variance_rad2", m.white_variance_rad2()},
              {"features", features}};
}

json to_json(const msg::RobotPose& m) {
  return json{{"robot_id", m.robot_id()}, {"stamp_ns", m.stamp_ns()},
              {"pose", pose(m.pose())},   {"covariance", m.covariance()},
              {"quality", m.quality()},   {"particle_count", m.particle_count()}};
}

json to_json(const msg::BallEstimate& m) {
  return json{{"robot_id", m.robot_id()}, {"stamp_ns", m.stamp_ns()},
              {"known", m.known()},       {"x_m", m.x_m()},
              {"y_m", m.y_m()},           {"vx_mps", m.vx_mps()},
              {"vy_mps", m.vy_mps()},     {"covariance_m2", m.covariance_m2()},
              {"age_s", m.age_s()},       {"sightings", m.sightings()}};
}

}  // namespace naoloop::dds
