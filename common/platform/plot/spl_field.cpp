#include "platform/plot/spl_field.h"

#include <opencv2/imgproc.hpp>

namespace naoloop::plot {
namespace {

void rect(cv::Mat& img, const FieldFrame& f, double x0, double y0, double x1, double y1) {
  cv::rectangle(img, f.px(x0, y0), f.px(x1, y1), kFieldLine, 2, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_spl_field(const FieldFrame& f) {
  const FieldDimensions& g = f.field;
  const cv::Size size = f.size();
  cv::Mat img(size, CV_8UC3, kGrass);
  if (f.top_px > 0) cv::rectangle(img, {0, 0}, {size.width, f.top_px}, cv::Scalar(255, 255, 255), cv::FILLED);
  const double hx = g.length_m / 2, hy = g.width_m / 2;
  rect(img, f, -hx, -hy, hx, hy);
  cv::line(img, f.px(0, -hy), f.px(0, hy), kFieldLine, 2, cv::LINE_AA);
  cv::circle(img, f.px(0, 0), f.len(g.centre_circle_diameter_m / 2), kFieldLine, 2, cv::LINE_AA);
  for (double side : {-1.0, 1.0}) {
    rect(img, f, side * hx, -g.penalty_area_width_m / 2, side * (hx - g.penalty_area_length_m),
         g.penalty_area_width_m / 2);
    rect(img, f, side * hx, -g.goal_area_width_m / 2, side * (hx - g.goal_area_length_m),
         g.goal_area_width_m / 2);
    rect(img, f, side * hx, -g.goal_width_m / 2, side * (hx + 0.5), g.goal_width_m / 2);  // the goal
    cv::drawMarker(img, f.px(side * (hx - g.penalty_mark_distance_m), 0), kFieldLine, cv::MARKER_CROSS, 10,
                   2);
  }
  cv::drawMarker(img, f.px(0, 0), kFieldLine, cv::MARKER_CROSS, 10, 2);
  return img;
}

}  // namespace naoloop::plot
