#include "team/team_sim/claims_timeline.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "platform/plot/plot.h"
#include "team/team_sim/team_plots.h"

namespace naoloop::team_sim {
namespace {

constexpr int kLeft = 60, kRight = 20, kTop = 50, kRowPx = 28, kStatePx = 12, kBottom = 80, kWidth = 1200;
const cv::Scalar kInk(30, 30, 30);

cv::Scalar state_colour(team::GameState s) {
  switch (s) {
    case team::GameState::kReady:
      return {0, 200, 255};
    case team::GameState::kSet:
      return {0, 120, 255};
    case team::GameState::kPlaying:
      return {0, 170, 0};
    default:
      return {200, 200, 200};
  }
}

}  // namespace

void append_cycle(ClaimsTimeline& t, team::GameState state,
                  const std::array<std::optional<team::Assignment>, 6>& decisions) {
  std::array<team::Role, 6> claimed{};
  claimed.fill(team::Role::kNone);
  int leaders = 0;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    if (decisions[i]) claimed[i] = decisions[i]->role_of_player[i];
    leaders += claimed[i] == team::Role::kLeader ? 1 : 0;
  }
  t.state.push_back(state);
  t.claimed.push_back(claimed);
  t.leaders.push_back(leaders);
}

ClaimsTimeline record_claims_timeline(const InProcessConfig& config) {
  ClaimsTimeline t;
  t.cycle_s = config.world.cycle_s;
  InProcessTeam team(config);
  while (!team.finished()) {
    const team::GameState state = team.world().game_info().state;
    team.step();
    append_cycle(t, state, team.decisions());
  }
  return t;
}

cv::Mat draw_claims_timeline(const ClaimsTimeline& t, const std::string& title) {
  const int rows_px = team::kMaxPlayers * kRowPx;
  const int h = kTop + kStatePx + 6 + rows_px + kBottom;
  cv::Mat img(h, kWidth, CV_8UC3, plot::kWhite);
  plot::text(img, title, {kLeft, 25}, 0.55, kInk);
  const int plot_w = kWidth - kLeft - kRight;
  const std::size_t n = std::max<std::size_t>(1, t.claimed.size());
  const auto x_of = [&](std::size_t k) { return kLeft + static_cast<int>(k * plot_w / n); };
  const int rows_top = kTop + kStatePx + 6;
  for (std::size_t k = 0; k < t.claimed.size(); ++k) {
    const int x0 = x_of(k), x1 = std::max(x0 + 1, x_of(k + 1));
    cv::rectangle(img, {x0, kTop}, {x1 - 1, kTop + kStatePx}, state_colour(t.state[k]), cv::FILLED);
    for (int p = 1; p <= team::kMaxPlayers; ++p) {
      const int y0 = rows_top + (p - 1) * kRowPx;
      const team::Role r = t.claimed[k][static_cast<std::size_t>(p)];
      cv::rectangle(img, {x0, y0 + 2}, {x1 - 1, y0 + kRowPx - 3}, role_colour(r), cv::FILLED);
    }
    if (t.leaders[k] >= 2)
      cv::line(img, {x0, rows_top + rows_px + 4}, {x0, rows_top + rows_px + 12}, {0, 0, 220}, 1);
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p)
    plot::text(img, std::to_string(p), {kLeft - 20, rows_top + (p - 1) * kRowPx + kRowPx / 2 + 5}, 0.5, kInk);
  const double duration_s = static_cast<double>(t.claimed.size()) * t.cycle_s;
  for (double s = 0.0; s <= duration_s + 1e-9; s += 30.0) {
    const int x = kLeft + static_cast<int>(s / std::max(1e-9, duration_s) * plot_w);
    plot::text(img, std::to_string(static_cast<int>(s)) + " s", {x - 10, rows_top + rows_px + 28}, 0.4, kInk);
  }
  std::vector<plot::LegendEntry> legend;
  for (team::Role r : {team::Role::kGoalKeeper, team::Role::kDefender, team::Role::kLeader,
                       team::Role::kLeader2, team::Role::kSupporter, team::Role::kPalang,
                       team::Role::kHalfback, team::Role::kForward, team::Role::kNone})
    legend.push_back({team::role_name(r), role_colour(r), plot::LegendEntry::Symbol::kBox});
  legend.push_back({"two Leaders", {0, 0, 220}, plot::LegendEntry::Symbol::kLine});
  plot::draw_legend_row(img, legend, kWidth - kRight, h - 20);
  return img;
}

}  // namespace naoloop::team_sim
