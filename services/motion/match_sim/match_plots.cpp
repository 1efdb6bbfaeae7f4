#include "motion/match_sim/match_plots.h"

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

}  // namespace naoloop::match_sim
