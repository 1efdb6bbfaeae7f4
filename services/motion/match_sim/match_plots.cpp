#include "motion/match_sim/match_plots.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "platform/plot/plot.h"
#include "platform/plot/spl_field.h"

namespace naoloop::match_sim {

std::string write_path_plot(const MatchVerdict& verdict, const std::string& dir) {
  plot::FieldFrame frame;
  frame.top_px = 30;
  cv::Mat img = plot::draw_spl_field(frame);
  plot::text(img, "true paths (lines) and estimates (dots); robot k in colour k", {10, 20});
  for (std::size_t k = 0; k < verdict.robots.size(); ++k) {
    const RobotVerdict& r = verdict.robots[k];
    const cv::Scalar colour = plot::palette(k);
    for (std::size_t i = 1; i < r.truth.size(); ++i) {
      const cv::Point a = frame.px(r.truth[i - 1].x_m, r.truth[i - 1].y_m);
      const cv::Point b = frame.px(r.truth[i].x_m, r.truth[i].y_m);
      plot::line(img, a.x, a.y, b.x, b.y, colour, 2);
    }
    if (!r.truth.empty()) {
      const cv::Point s = frame.px(r.truth.front().x_m, r.truth.front().y_m);
      plot::circle(img, s.x, s.y, 8, colour, 2);
    }
    for (const PathPoint& e : r.estimate) {
      const cv::Point p = frame.px(e.x_m, e.y_m);
      plot::disc(img, p.x, p.y, 2.5, colour);
    }
  }
  const std::string path = dir + "/paths.png";
  plot::write_png(path, img);
  return path;
}

std::string write_pose_table(const MatchVerdict& verdict, const std::string& dir) {
  const std::string path = dir + "/poses.csv";
  std::ofstream out(path);
  out << "robot,time_s,x_m,y_m,heading_rad,true_x_m,true_y_m,true_heading_rad,error_m\n";
  for (std::size_t k = 0; k < verdict.robots.size(); ++k) {
    const RobotVerdict& r = verdict.robots[k];
    for (std::size_t i = 0; i < r.estimate.size() && i < r.truth_at_estimate.size(); ++i) {
      const PathPoint& e = r.estimate[i];
      const PathPoint& t = r.truth_at_estimate[i];
      out << k + 1 << ',' << e.time_s << ',' << e.x_m << ',' << e.y_m << ',' << e.heading_rad << ',' << t.x_m
          << ',' << t.y_m << ',' << t.heading_rad << ',' << std::hypot(e.x_m - t.x_m, e.y_m - t.y_m) << '\n';
    }
  }
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

std::vector<std::string> write_roles(const team_sim::ClaimsTimeline& roles, int robots,
                                     const std::string& dir) {
  const std::string picture = dir + "/roles.png";
  plot::write_png(picture, team_sim::draw_claims_timeline(roles, "roles claimed over the match"));
  const std::string table = dir + "/roles.csv";
  std::ofstream out(table);
  out << "time_s,state";
  for (int k = 1; k <= robots; ++k) out << ",role_" << k;
  out << '\n';
  for (std::size_t c = 0; c < roles.state.size(); ++c) {
    out << static_cast<double>(c) * roles.cycle_s << ',' << team::game_state_name(roles.state[c]);
    for (int k = 1; k <= robots; ++k)
      out << ',' << team::role_name(roles.claimed[c][static_cast<std::size_t>(k)]);
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + table);
  return {picture, table};
}

}  // namespace naoloop::match_sim
