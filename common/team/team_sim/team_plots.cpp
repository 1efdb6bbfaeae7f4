#include "team/team_sim/team_plots.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "platform/plot/plot.h"
#include "platform/plot/spl_field.h"
#include "platform/util/format.h"

namespace naoloop::team_sim {
namespace {

using team::Role;

constexpr double kPxPerM = 80.0;
constexpr int kTitlePx = 52;
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kBall(0, 120, 255);
const cv::Scalar kOpponent(150, 150, 150);

plot::FieldFrame field_frame(const team::FieldGeometry& g) {
  plot::FieldDimensions d;
  d.length_m = g.length_m;
  d.width_m = g.width_m;
  d.penalty_area_length_m = g.penalty_area_length_m;
  d.penalty_area_width_m = g.penalty_area_width_m;
  d.goal_area_length_m = g.goal_area_length_m;
  d.goal_area_width_m = g.goal_area_width_m;
  d.goal_width_m = g.goal_width_m;
  d.centre_circle_diameter_m = g.centre_circle_diameter_m;
  d.penalty_mark_distance_m = g.penalty_mark_distance_m;
  d.border_strip_m = g.border_strip_m;
  return plot::FieldFrame{d, kPxPerM, kTitlePx};
}

}  // namespace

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

cv::Mat draw_field_snapshot(const FieldSnapshot& s, const team::FieldGeometry& g, const std::string& title) {
  const plot::FieldFrame f = field_frame(g);
  cv::Mat img = plot::draw_spl_field(f);
  plot::text(img, title, {10, 22}, 0.6, kInk);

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
    plot::text(img, label, {at.x + radius + 3, at.y - radius}, 0.45, cv::Scalar(255, 255, 255));
  }
  cv::circle(img, f.px(s.truth.ball_x_m, s.truth.ball_y_m), f.len(0.05), kBall, cv::FILLED, cv::LINE_AA);
  char stamp[96];
  std::snprintf(stamp, sizeof(stamp), "%s, %s kick-off, t = %.1f s", team::game_state_name(s.game.state),
                s.game.our_kickoff ? "our" : "their", s.time_s);
  plot::text(img, stamp, {10, 44}, 0.5, kInk);
  return img;
}

cv::Mat draw_sync_vs_loss(const TeamBenchmarkResult& result) {
  const int w = 640, h = 420, left = 70, right = 20, top = 40, bottom = 60;
  cv::Mat img(h, w, CV_8UC3, plot::kWhite);
  plot::Frame frame = plot::make_frame({left, top, w - left - right, h - top - bottom}, 0.0, 50.0, 0.0, 1.0);
  frame.x_ticks = {0, 10, 20, 30, 40, 50};
  frame.x_format = [](double loss) { return std::to_string(static_cast<int>(std::lround(loss))); };
  frame.y_format = [](double rate) { return util::format_fixed(rate, 1); };
  frame.label_scale = 0.45;
  plot::draw_frame(img, frame);
  plot::text(img, "packet loss (%)", {w / 2 - 60, h - 15}, 0.5, kInk);
  plot::text(img, "view sync (thick) and valid claims (thin) against packet loss", {left, 25}, 0.55, kInk);
  const cv::Scalar colours[3] = {cv::Scalar(200, 80, 0), cv::Scalar(0, 0, 200), cv::Scalar(0, 150, 0)};
  std::vector<plot::LegendEntry> legend;
  for (const auto& [method, by_loss] : result.mean) {
    const cv::Scalar c = colours[legend.size() % 3];
    std::vector<cv::Point> sync, valid;
    for (const auto& [loss, m] : by_loss) {
      sync.emplace_back(frame.x.to_px_int(loss), frame.y.to_px_int(m.sync_rate));
      valid.emplace_back(frame.x.to_px_int(loss), frame.y.to_px_int(m.validity.valid_claims_rate));
    }
    if (sync.size() >= 2) cv::polylines(img, sync, false, c, 2, cv::LINE_AA);
    if (valid.size() >= 2) cv::polylines(img, valid, false, c, 1, cv::LINE_AA);
    for (const cv::Point& at : sync) cv::circle(img, at, 4, c, cv::FILLED, cv::LINE_AA);
    for (const cv::Point& at : valid)
      cv::rectangle(img, at - cv::Point(3, 3), at + cv::Point(3, 3), c, cv::FILLED);
    legend.push_back({team::method_name(method), c});
  }
  constexpr int kLegendRowPx = 18;  // plot::draw_legend's default
  const int legend_top = h - bottom - 12 - kLegendRowPx * static_cast<int>(legend.size());
  plot::draw_legend(img, legend, {left + 20, legend_top});
  return img;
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
