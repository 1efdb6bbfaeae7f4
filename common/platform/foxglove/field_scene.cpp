#include "platform/foxglove/field_scene.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "platform/dds/json_codec.h"
#include "platform/foxglove/channel_names.h"
#include "platform/foxglove/json_text.h"
#include "platform/foxglove/json_time.h"

namespace naoloop::foxglove {
namespace {

using nlohmann::json;

// The SPL field (rules 2024), metres.
constexpr double kLength_m = 9.0, kWidth_m = 6.0;
constexpr double kPenaltyAreaLength_m = 1.65, kPenaltyAreaWidth_m = 4.0;
constexpr double kGoalAreaLength_m = 0.6, kGoalAreaWidth_m = 2.2;
constexpr double kCentreCircleRadius_m = 0.75;

json color(double r, double g, double b, double a = 1.0) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }
json point(double x_m, double y_m, double z_m = 0.0) { return {{"x", x_m}, {"y", y_m}, {"z", z_m}}; }
json pose(double x_m, double y_m, double z_m, double yaw_rad) {
  return {
      {"position", point(x_m, y_m, z_m)},
      {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw_rad / 2)}, {"w", std::cos(yaw_rad / 2)}}}};
}

json entity(const std::string& id, const json& timestamp) {
  return {{"timestamp", timestamp},     {"frame_id", kFieldFrame}, {"id", id},
          {"lifetime", json_time(0)},   {"frame_locked", false},   {"metadata", json::array()},
          {"arrows", json::array()},    {"cubes", json::array()},  {"spheres", json::array()},
          {"cylinders", json::array()}, {"lines", json::array()},  {"triangles", json::array()},
          {"texts", json::array()},     {"models", json::array()}};
}

json line(int type, json points, const json& line_color, double thickness_m) {
  return {{"type", type},
          {"pose", pose(0, 0, 0, 0)},
          {"thickness", thickness_m},
          {"scale_invariant", false},
          {"points", std::move(points)},
          {"color", line_color},
          {"colors", json::array()},
          {"indices", json::array()}};
}

// A rectangle's four sides as segment pairs of a LINE_LIST.
void add_rectangle(json& segments, double x0_m, double y0_m, double x1_m, double y1_m) {
  const double xs[] = {x0_m, x1_m, x1_m, x0_m}, ys[] = {y0_m, y0_m, y1_m, y1_m};
  for (int i = 0; i < 4; ++i) {
    segments.push_back(point(xs[i], ys[i]));
    segments.push_back(point(xs[(i + 1) % 4], ys[(i + 1) % 4]));
  }
}

json field_entity(const json& timestamp) {
  json e = entity("field", timestamp);
  const double hx = kLength_m / 2, hy = kWidth_m / 2;
  json segments = json::array();
  add_rectangle(segments, -hx, -hy, hx, hy);
  segments.push_back(point(0, -hy));
  segments.push_back(point(0, hy));
  for (const double side : {-1.0, 1.0}) {
    add_rectangle(segments, side * hx, -kPenaltyAreaWidth_m / 2, side * (hx - kPenaltyAreaLength_m),
                  kPenaltyAreaWidth_m / 2);
    add_rectangle(segments, side * hx, -kGoalAreaWidth_m / 2, side * (hx - kGoalAreaLength_m),
                  kGoalAreaWidth_m / 2);
  }
  const json white = color(1, 1, 1);
  e["lines"].push_back(line(2, std::move(segments), white, 0.05));  // LINE_LIST
  json circle = json::array();
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * M_PI * i / 48;
    circle.push_back(point(kCentreCircleRadius_m * std::cos(a), kCentreCircleRadius_m * std::sin(a)));
  }
  e["lines"].push_back(line(1, std::move(circle), white, 0.05));  // LINE_LOOP
  return e;
}

json role_color(msg::TeamRole role) {
  switch (role) {
    case msg::TEAM_ROLE_GOALKEEPER:
      return color(1.0, 0.85, 0.1);
    case msg::TEAM_ROLE_DEFENDER:
      return color(0.2, 0.4, 1.0);
    case msg::TEAM_ROLE_LEADER:
      return color(1.0, 0.2, 0.2);
    case msg::TEAM_ROLE_LEADER2:
      return color(1.0, 0.5, 0.5);
    case msg::TEAM_ROLE_SUPPORTER:
      return color(0.6, 0.3, 1.0);
    case msg::TEAM_ROLE_PALANG:
      return color(0.1, 0.9, 0.9);
    default:
      return color(0.6, 0.6, 0.6);
  }
}

}  // namespace

FieldScene::Robot* FieldScene::robot(const std::string& robot_id) {
  auto it = robots_.find(robot_id);
  if (it != robots_.end()) return &it->second;
  if (robots_.size() >= kMaxRobots) return nullptr;
  return &robots_[robot_id];
}

void FieldScene::update(const msg::TeamState& state) {
  Robot* r = robot(state.robot_id());
  if (r == nullptr) return;
  r->player = state.player();
  r->x_m = state.pose().x_m();
  r->y_m = state.pose().y_m();
  r->theta_rad = state.pose().theta_rad();
  r->role = state.intention();
  r->fallen = state.fallen();
  r->penalised = state.penalised();
  if (state.ball_seen() && state.stamp_ns() >= ball_stamp_ns_) {
    ball_known_ = true;
    ball_x_m_ = state.ball_x_m();
    ball_y_m_ = state.ball_y_m();
    ball_stamp_ns_ = state.stamp_ns();
  }
}

void FieldScene::update(const msg::TeamDecision& decision) {
  Robot* r = robot(decision.robot_id());
  if (r == nullptr) return;
  const int player = decision.player();
  if (player < 1 || player > 5) return;
  r->player = player;
  r->role = decision.role_of_player()[player];
  r->has_target = true;
  r->target_x_m = decision.target_of_player()[player].x_m();
  r->target_y_m = decision.target_of_player()[player].y_m();
}

std::string FieldScene::scene_json(std::uint64_t stamp_ns) const {
  const json timestamp = json_time(stamp_ns);
  json entities = json::array({field_entity(timestamp)});
  for (const auto& [id, r] : robots_) {
    const json c = role_color(r.role);
    json e = entity("robot/" + id, timestamp);
    e["arrows"].push_back({{"pose", pose(r.x_m, r.y_m, 0.05, r.theta_rad)},
                           {"shaft_length", 0.25},
                           {"shaft_diameter", 0.05},
                           {"head_length", 0.12},
                           {"head_diameter", 0.12},
                           {"color", c}});
    std::string label = id + " #" + std::to_string(r.player) + " " + dds::team_role_name(r.role);
    if (r.fallen) label += " fallen";
    if (r.penalised) label += " penalised";
    e["texts"].push_back({{"pose", pose(r.x_m, r.y_m, 0.5, 0)},
                          {"billboard", true},
                          {"font_size", 14.0},
                          {"scale_invariant", true},
                          {"color", c},
                          {"text", label}});
    e["metadata"].push_back({{"key", "role"}, {"value", dds::team_role_name(r.role)}});
    entities.push_back(std::move(e));
    if (!r.has_target) continue;
    json t = entity("target/" + id, timestamp);
    json dim = c;
    dim["a"] = 0.5;
    t["spheres"].push_back({{"pose", pose(r.target_x_m, r.target_y_m, 0.05, 0)},
                            {"size", point(0.15, 0.15, 0.15)},
                            {"color", dim}});
    t["lines"].push_back(line(
        0, json::array({point(r.x_m, r.y_m, 0.02), point(r.target_x_m, r.target_y_m, 0.02)}), dim, 0.02));
    entities.push_back(std::move(t));
  }
  if (ball_known_) {
    json b = entity("ball", timestamp);
    b["spheres"].push_back({{"pose", pose(ball_x_m_, ball_y_m_, 0.05, 0)},
                            {"size", point(0.1, 0.1, 0.1)},
                            {"color", color(1, 0.4, 0)}});
    entities.push_back(std::move(b));
  }
  return json_text(json{{"deletions", json::array()}, {"entities", std::move(entities)}});
}

}  // namespace naoloop::foxglove
