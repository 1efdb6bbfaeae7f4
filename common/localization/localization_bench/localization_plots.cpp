#include "localization/localization_bench/localization_plots.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "platform/plot/plot.h"
#include "platform/plot/spl_field.h"

namespace naoloop::localization_bench {
namespace {

plot::FieldFrame frame_of(const field::FieldDimensions& f) {
  plot::FieldFrame frame;
  frame.field.length_m = f.length_m;
  frame.field.width_m = f.width_m;
  frame.field.penalty_area_length_m = f.penalty_area_length_m;
  frame.field.penalty_area_width_m = f.penalty_area_width_m;
  frame.field.goal_area_length_m = f.goal_area_length_m;
  frame.field.goal_area_width_m = f.goal_area_width_m;
  frame.field.goal_width_m = f.goal_post_distance_m;
  frame.field.centre_circle_diameter_m = f.centre_circle_diameter_m;
  frame.field.penalty_mark_distance_m = f.penalty_mark_distance_m;
  frame.field.border_strip_m = f.border_strip_m;
  frame.px_per_m = 80.0;
  frame.top_px = 60;
  return frame;
}

// A path as line pieces, broken where it jumps (a kidnap, a relocalisation) by more than 0.5 m.
template <typename Pose>
void draw_path(cv::Mat& img, const plot::FieldFrame& f, const RunFrames& run, Pose pose,
               const cv::Scalar& colour, int thickness) {
  for (std::size_t i = 1; i < run.size(); ++i) {
    const field::FieldPose a = pose(run[i - 1]), b = pose(run[i]);
    if ((a.position_m() - b.position_m()).norm() > 0.5) continue;
    const cv::Point pa = f.px(a.x_m, a.y_m), pb = f.px(b.x_m, b.y_m);
    plot::line(img, pa.x, pa.y, pb.x, pb.y, colour, thickness);
  }
}

// amcl's particle clouds after each kidnap (kCloudSecondsAfterKidnap), a shade per moment: the cloud
// the kidnap leaves, the injected particles, the cloud that found the robot again.
void draw_clouds(cv::Mat& img, const plot::FieldFrame& f, const PicturedRuns& runs) {
  const auto it = runs.by_method.find("amcl");
  if (it == runs.by_method.end()) return;
  const cv::Scalar shades[] = {cv::Scalar(0, 0, 200), cv::Scalar(0, 160, 255), cv::Scalar(255, 255, 0)};
  int moment = 0;
  for (const FrameRecord& r : it->second) {
    if (r.kidnapped) moment = 0;
    if (r.cloud_m.empty()) continue;
    const cv::Scalar& shade = shades[std::min(moment++, 2)];
    for (const Eigen::Vector2d& p : r.cloud_m) cv::circle(img, f.px(p.x(), p.y()), 2, shade, cv::FILLED);
  }
}

}  // namespace

cv::Mat draw_paths(const PicturedRuns& runs, const std::vector<std::string>& methods,
                   const field::FieldDimensions& field) {
  const plot::FieldFrame f = frame_of(field);
  cv::Mat img = plot::draw_spl_field(f);
  plot::text(img,
             runs.scenario + ", " + calibration_name(runs.calibration) + ", seed 1: true path and estimates",
             {10, 22}, 0.6);
  std::vector<plot::LegendEntry> legend{{"truth", plot::kInk}};
  const auto& any = runs.by_method.begin()->second;
  draw_path(
      img, f, any, [](const FrameRecord& r) { return r.truth; }, plot::kInk, 3);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const auto it = runs.by_method.find(methods[m]);
    if (it == runs.by_method.end()) continue;
    const cv::Scalar colour = plot::palette(m + 1);
    draw_path(
        img, f, it->second, [](const FrameRecord& r) { return r.estimate; }, colour, 1);
    legend.push_back({methods[m], colour});
  }
  draw_clouds(img, f, runs);
  for (const FrameRecord& r : any) {
    if (!r.kidnapped) continue;
    const cv::Point p = f.px(r.truth.x_m, r.truth.y_m);
    plot::cross(img, p.x, p.y, 8, cv::Scalar(0, 0, 255), 2);
  }
  if (runs.scenario == "kidnap") {
    plot::text(img, "amcl's particles at a kidnap (dark red), 1 s (orange) and 3 s (cyan) after",
               {10, img.rows - 12}, 0.45);
  }
  plot::draw_legend_row(img, legend, img.cols - 10, 46);
  return img;
}

std::vector<std::string> write_path_plots(const BenchmarkResult& result, const field::FieldDimensions& field,
                                          const std::string& dir) {
  std::vector<std::string> written;
  for (const PicturedRuns& runs : result.pictured) {
    if (runs.by_method.empty()) continue;
    const std::string path =
        dir + "/paths_" + runs.scenario + "_" + calibration_name(runs.calibration) + ".png";
    plot::write_png(path, draw_paths(runs, result.methods, field));
    written.push_back(path);
  }
  return written;
}

}  // namespace naoloop::localization_bench
