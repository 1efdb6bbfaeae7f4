// The field renderer: lines where the geometry puts them, the truth on what the image shows,
// occlusion, determinism.
#include "localization/field_render/field_renderer.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "field_render_test_helpers.h"
#include "localization/field/field_pose.h"
#include "localization/percepts/ground_camera.h"

namespace naoloop::field_render {
namespace {

using testing::look;
using testing::spl_field;
using testing::top_camera;

FieldRenderSettings ideal() {
  FieldRenderSettings s;
  static_cast<vision::SensorSettings&>(s) = vision::SensorSettings::ideal();
  return s;
}

// Mean grey level of a 3x3 patch around a pixel.
double grey_at(const cv::Mat& bgr, const Eigen::Vector2d& uv) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  return cv::mean(grey(cv::Rect(u - 1, v - 1, 3, 3)))[0];
}

const TrueFeature* find(const FieldTruth& truth, field::FeatureType type) {
  for (const TrueFeature& f : truth.points) {
    if (f.type == type) return &f;
  }
  return nullptr;
}

TEST(FieldRenderer, TheHalfwayLineIsWhereTheGroundCameraProjectsIt) {
  const FieldRenderer renderer(spl_field(), top_camera(), 2);
  const kinematics::Transformd pose = look(-1.0, 0.3, 0.5, 0.0, 0.45);
  const FieldFrame frame = renderer.render(pose, FieldScene{}, ideal(), 1);
  const percepts::GroundCamera camera{pose, top_camera()};
  for (const double y : {-0.2, 0.3, 0.8}) {
    const std::optional<Eigen::Vector2d> on = camera.pixel_of_ground({0.0, y});
    ASSERT_TRUE(on) << y;
    // 25 mm either side of the line's centre is still the line's 50 mm; 15 cm away is carpet.
    const std::optional<Eigen::Vector2d> before = camera.pixel_of_ground({-0.15, y});
    const std::optional<Eigen::Vector2d> after = camera.pixel_of_ground({0.15, y});
    ASSERT_TRUE(before && after);
    EXPECT_GT(grey_at(frame.bgr, *on), 200.0) << y;
    EXPECT_LT(grey_at(frame.bgr, *before), 120.0) << y;
    EXPECT_LT(grey_at(frame.bgr, *after), 120.0) << y;
  }
}

TEST(FieldRenderer, TruePixelsAreTheGroundCamerasAndLieOnWhite) {
  const FieldRenderer renderer(spl_field(), top_camera(), 2);
  // Looking from the penalty area at the own goal: penalty mark, goal-area corners, posts.
  const kinematics::Transformd pose = look(-2.0, 0.2, 0.5, field::kPi, 0.3);
  const FieldFrame frame = renderer.render(pose, FieldScene{}, ideal(), 1);
  const percepts::GroundCamera camera{pose, top_camera()};
  const TrueFeature* mark = find(frame.truth, field::FeatureType::kPenaltyMark);
  const TrueFeature* corner = find(frame.truth, field::FeatureType::kLCorner);
  const TrueFeature* post = find(frame.truth, field::FeatureType::kGoalPost);
  ASSERT_TRUE(mark && corner && post);
  for (const TrueFeature* f : {mark, corner}) {
    const std::optional<Eigen::Vector2d> uv = camera.pixel_of_ground(f->field_m);
    ASSERT_TRUE(uv);
    EXPECT_LT((*uv - f->uv_px).norm(), 1e-9);
    EXPECT_GT(grey_at(frame.bgr, f->uv_px), 200.0) << field::feature_name(f->type);
  }
  EXPECT_FALSE(frame.truth.line_points.empty());
  for (const TrueFeature& p : frame.truth.line_points) {
    EXPECT_GT(grey_at(frame.bgr, p.uv_px), 150.0) << p.field_m.transpose();
  }
}

TEST(FieldRenderer, TheBallIsSeenAndARobotHidesWhatIsBehindIt) {
  const FieldRenderer renderer(spl_field(), top_camera(), 2);
  const kinematics::Transformd pose = look(-2.0, 0.2, 0.5, field::kPi, 0.3);
  FieldScene scene;
  scene.ball_m = Eigen::Vector2d(-3.4, 0.5);
  const FieldFrame free = renderer.render(pose, scene, ideal(), 1);
  ASSERT_TRUE(free.truth.ball);
  EXPECT_LT((free.truth.ball->field_m - *scene.ball_m).norm(), 1e-12);
  ASSERT_TRUE(find(free.truth, field::FeatureType::kPenaltyMark));
  cv::Mat hsv;
  cv::cvtColor(free.bgr, hsv, cv::COLOR_BGR2HSV);
  const cv::Point ball_px(static_cast<int>(free.truth.ball->uv_px.x()),
                          static_cast<int>(free.truth.ball->uv_px.y()));
  EXPECT_LT(hsv.at<cv::Vec3b>(ball_px)[1], 60) << "the ball is not green";

  scene.robots.push_back({Eigen::Vector2d(-2.6, 0.1), 0.12, 0.57});  // between camera and penalty mark
  const FieldFrame hidden = renderer.render(pose, scene, ideal(), 1);
  EXPECT_FALSE(find(hidden.truth, field::FeatureType::kPenaltyMark));
}

TEST(FieldRenderer, OneSeedOneImageAnotherSeedAnotherNoise) {
  const FieldRenderer renderer(spl_field(), top_camera(), 1);
  FieldRenderSettings s;
  s.samples_per_axis = 1;
  const kinematics::Transformd pose = look(1.0, -1.0, 0.5, 0.5, 0.4);
  const FieldFrame a = renderer.render(pose, FieldScene{}, s, 7);
  const FieldFrame b = renderer.render(pose, FieldScene{}, s, 7);
  const FieldFrame c = renderer.render(pose, FieldScene{}, s, 8);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.bgr, c.bgr, cv::NORM_L1), 0.0);
  const cv::Mat yuyv = a.yuyv();
  EXPECT_EQ(yuyv.type(), CV_8UC2);
  EXPECT_EQ(yuyv.cols, a.bgr.cols);
}

TEST(FieldRenderer, RejectsACameraBelowTheGroundAndBadSettings) {
  const FieldRenderer renderer(spl_field(), top_camera(), 1);
  FieldRenderSettings s;
  s.samples_per_axis = 1;
  EXPECT_THROW(renderer.render(look(0, 0, -0.1, 0, 0.3), FieldScene{}, s, 1), std::invalid_argument);
  s.samples_per_axis = 2;
  EXPECT_THROW(renderer.render(look(0, 0, 0.5, 0, 0.3), FieldScene{}, s, 1), std::invalid_argument);
  EXPECT_THROW(FieldRenderer(spl_field(), top_camera(), 5), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::field_render
