#include "team/team_sim/team_plots.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace naoloop::team_sim {
namespace {

using team::Role;

constexpr double kPxPerM = 80.0;
constexpr int kTitlePx = 52;
const cv::Scalar kGrass(60, 140, 40);
const cv::Scalar kLine(255, 255, 255);
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kBall(0, 120, 255);
const cv::Scalar kOpponent(150, 150, 150);

cv::Scalar role_colour(Role role) {
  switch (role) {
    case Role::kGoalKeeper:
      return {0, 215, 255};  // yellow
    case Role::kLeader:
      return {0, 0, 220};  // red
    case Role::kLeader2:
      return {255, 255, 0};  // cyan
    case Role::kSupporter:
      return {230, 120, 0};
    case Role::kDefender:
      return {160, 60, 0};
    case Role::kPalang:
      return {200, 0, 200};  // magenta
    case Role::kHalfback:
      return {0, 160, 160};
    case Role::kForward:
      return {0, 90, 160};
    case Role::kNone:
      break;
  }
  return {90, 90, 90};
}

struct FieldFrame {
  double half_x_m, half_y_m, border_m;
  cv::Point px(double x_m, double y_m) const {  // +x to the right, +y up in the image
    return {static_cast<int>(std::lround((x_m + half_x_m + border_m) * kPxPerM)),
            kTitlePx + static_cast<int>(std::lround((half_y_m + border_m - y_m) * kPxPerM))};
  }
  int len(double m) const { return static_cast<int>(std::lround(m * kPxPerM)); }
};

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

void rect(cv::Mat& img, const FieldFrame& f, double x0, double y0, double x1, double y1) {
  cv::rectangle(img, f.px(x0, y0), f.px(x1, y1), kLine, 2, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_field_snapshot(const FieldSnapshot& s, const team::FieldGeometry& g, const std::string& title) {
  const FieldFrame f{g.half_length_m(), g.half_width_m(), g.border_strip_m};
  const int w = f.len(g.length_m + 2 * g.border_strip_m);
  const int h = kTitlePx + f.len(g.width_m + 2 * g.border_strip_m);
  cv::Mat img(h, w, CV_8UC3, kGrass);
  cv::rectangle(img, {0, 0}, {w, kTitlePx}, cv::Scalar(255, 255, 255), cv::FILLED);
  text(img, title, {10, 22}, 0.6, kInk);
  const double hx = g.half_length_m(), hy = g.half_width_m();
  rect(img, f, -hx, -hy, hx, hy);
  cv::line(img, f.px(0, -hy), f.px(0, hy), kLine, 2, cv::LINE_AA);
  cv::circle(img, f.px(0, 0), f.len(g.centre_circle_diameter_m / 2), kLine, 2, cv::LINE_AA);
  for (double side : {-1.0, 1.0}) {
    rect(img, f, side * hx, -g.penalty_area_width_m / 2, side * (hx - g.penalty_area_length_m),
         g.penalty_area_width_m / 2);
    rect(img, f, side * hx, -g.goal_area_width_m / 2, side * (hx - g.goal_area_length_m),
         g.goal_area_width_m / 2);
    rect(img, f, side * hx, -g.goal_width_m / 2, side * (hx + 0.5), g.goal_width_m / 2);  // the goal
    cv::drawMarker(img, f.px(side * (hx - g.penalty_mark_distance_m), 0), kLine, cv::MARKER_CROSS, 10, 2);
  }
  cv::drawMarker(img, f.px(0, 0), kLine, cv::MARKER_CROSS, 10, 2);

  const int radius = f.len(0.15);
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const RobotTruth& r = s.truth.opponents[static_cast<std::size_t>(p)];
    if (r.pose.x_m == 0 && r.pose.y_m == 0 && r.pose.theta_rad == 0) continue;
    cv::circle(img, f.px(r.pose.x_m, r.pose.y_m), radius, kOpponent, cv::FILLED, cv::LINE_AA);
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    const RobotTruth& r = s.truth.ours[i];
    const cv::Scalar c = role_colour(s.claimed[i]);
    const cv::Point at = f.px(r.pose.x_m, r.pose.y_m);
    if (s.has_target[i] && !r.penalised) {  // where its decision sends it
      const cv::Point to = f.px(s.target[i].x_m, s.target[i].y_m);
      cv::line(img, at, to, c, 1, cv::LINE_AA);
      cv::drawMarker(img, to, c, cv::MARKER_TILTED_CROSS, 12, 2);
    }
    cv::circle(img, at, radius, c, cv::FILLED, cv::LINE_AA);
    cv::circle(img, at, radius, kInk, 1, cv::LINE_AA);
    cv::line(
        img, at,
        f.px(r.pose.x_m + 0.3 * std::cos(r.pose.theta_rad), r.pose.y_m + 0.3 * std::sin(r.pose.theta_rad)),
        kInk, 2, cv::LINE_AA);
    std::string label = std::to_string(p) + " " + team::role_name(s.claimed[i]);
    if (r.penalised) label += " (penalised)";
    if (r.fallen) label += " (fallen)";
    text(img, label, {at.x + radius + 3, at.y - radius}, 0.45, cv::Scalar(255, 255, 255));
  }
  cv::circle(img, f.px(s.truth.ball_x_m, s.truth.ball_y_m), f.len(0.05), kBall, cv::FILLED, cv::LINE_AA);
  char stamp[96];
  std::snprintf(stamp, sizeof(stamp), "%s, %s kick-off, t = %.1f s", team::game_state_name(s.game.state),
                s.game.our_kickoff ? "our" : "their", s.time_s);
  text(img, stamp, {10, 44}, 0.5, kInk);
  return img;
}

cv::Mat draw_sync_vs_loss(const TeamBenchmarkResult& result) {
  const int w = 640, h = 420, left = 70, right = 20, top = 40, bottom = 60;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double max_loss = 50.0;
  auto px = [&](double loss, double rate) {
    return cv::Point(left + static_cast<int>(std::lround(loss / max_loss * (w - left - right))),
                     top + static_cast<int>(std::lround((1.0 - rate) * (h - top - bottom))));
  };
  for (int i = 0; i <= 5; ++i) {
    const double rate = i / 5.0;
    cv::line(img, px(0, rate), px(max_loss, rate), cv::Scalar(220, 220, 220), 1);
    char label[16];
    std::snprintf(label, sizeof(label), "%.1f", rate);
    text(img, label, {left - 40, px(0, rate).y + 5}, 0.45, kInk);
  }
  for (int loss = 0; loss <= 50; loss += 10) {
    text(img, std::to_string(loss), {px(loss, 0).x - 8, h - bottom + 20}, 0.45, kInk);
  }
  cv::rectangle(img, px(0, 1), px(max_loss, 0), kInk, 1);
  text(img, "packet loss (%)", {w / 2 - 60, h - 15}, 0.5, kInk);
  text(img, "synchronisation rate against packet loss (in-process team)", {left, 25}, 0.55, kInk);
  const cv::Scalar colours[2] = {cv::Scalar(200, 80, 0), cv::Scalar(0, 0, 200)};
  int k = 0;
  for (const auto& [method, by_loss] : result.mean) {
    const cv::Scalar c = colours[k % 2];
    cv::Point previous;
    bool first = true;
    for (const auto& [loss, m] : by_loss) {
      const cv::Point at = px(loss, m.sync_rate);
      if (!first) cv::line(img, previous, at, c, 2, cv::LINE_AA);
      cv::circle(img, at, 4, c, cv::FILLED, cv::LINE_AA);
      previous = at;
      first = false;
    }
    const cv::Point legend(left + 20, h - bottom - 40 + 18 * k);
    cv::line(img, legend, {legend.x + 25, legend.y}, c, 2, cv::LINE_AA);
    text(img, team::method_name(method), {legend.x + 32, legend.y + 5}, 0.45, kInk);
    ++k;
  }
  return img;
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("cannot write " + path);
}

std::vector<std::string> write_team_figures(const std::string& directory, const InProcessConfig& config,
                                            const TeamBenchmarkResult* result) {
  std::vector<std::string> written;
  const InProcessResult run = run_in_process(config);
  const std::string method = team::method_name(config.method);
  if (run.end_of_ready) {
    written.push_back(directory + "/formation_ready.png");
    write_png(written.back(),
              draw_field_snapshot(*run.end_of_ready, config.formation.field,
                                  "READY, our kick-off: Palang near the side line (" + method + ")"));
  }
  if (run.early_playing) {
    written.push_back(directory + "/formation_playing.png");
    write_png(
        written.back(),
        draw_field_snapshot(*run.early_playing, config.formation.field,
                            "PLAYING after our kick-off: Palang in the opponent half (" + method + ")"));
  }
  if (result != nullptr) {
    written.push_back(directory + "/sync_vs_loss.png");
    write_png(written.back(), draw_sync_vs_loss(*result));
  }
  return written;
}

}  // namespace naoloop::team_sim
