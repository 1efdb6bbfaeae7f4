// The field feature detector on rendered images of known views: what it finds is where the truth
// is, each percept with the covariance model's covariance; bare carpet gives nothing.
#include "localization/field_features/field_feature_detector.h"

#include <gtest/gtest.h>

#include "field_render_test_helpers.h"
#include "localization/field/field_pose.h"
#include "localization/field_render/field_renderer.h"

namespace naoloop::field_features {
namespace {

using field::FeatureType;
using field_render::testing::look;
using field_render::testing::spl_field;
using field_render::testing::top_camera;

struct Seen {
  field_render::FieldFrame frame;
  FeatureDetection detection;
};

// The view rendered with the default sensor (blur, noise, YUV422) and detected through the same
// camera, the field frame taken as the robot frame.
Seen render_and_detect(const kinematics::Transformd& pose, const field_render::FieldScene& scene) {
  const field_render::FieldRenderer renderer(spl_field(), top_camera(), 2);
  Seen s;
  s.frame = renderer.render(pose, scene, field_render::FieldRenderSettings{}, 11);
  const FieldFeatureDetector detector(spl_field(), DetectorSettings{});
  const percepts::FixedCovarianceModel model(percepts::FixedCovarianceParameters{});
  s.detection = detector.detect(s.frame.bgr, percepts::GroundCamera{pose, top_camera()},
                                kinematics::CameraId::kTop, model);
  return s;
}

// The detected percept of `type` nearest `field_m`, or nullptr.
const DetectedFeature* nearest(const FeatureDetection& d, FeatureType type, const Eigen::Vector2d& field_m) {
  const DetectedFeature* best = nullptr;
  for (const DetectedFeature& f : d.features) {
    if (f.percept.type != type) continue;
    if (!best || (f.percept.position_m - field_m).norm() < (best->percept.position_m - field_m).norm())
      best = &f;
  }
  return best;
}

int count(const FeatureDetection& d, FeatureType type) {
  return static_cast<int>(std::count_if(d.features.begin(), d.features.end(),
                                        [type](const DetectedFeature& f) { return f.percept.type == type; }));
}

TEST(FieldFeatureDetector, FindsTheGoalAreaCornerJunctionMarkPostsAndBallWhereTheTruthIs) {
  field_render::FieldScene scene;
  scene.ball_m = Eigen::Vector2d(-3.4, 0.5);
  const Seen s = render_and_detect(look(-2.0, 0.2, 0.5, field::kPi, 0.3), scene);
  int checked = 0;
  for (const field_render::TrueFeature& t : s.frame.truth.points) {
    if (t.uv_px.x() < 40 || t.uv_px.x() > 600) continue;  // an arm out of the image: L or T unknown
    const DetectedFeature* f = nearest(s.detection, t.type, t.field_m);
    ASSERT_NE(f, nullptr) << field::feature_name(t.type) << " at " << t.field_m.transpose();
    EXPECT_LT((f->percept.position_m - t.field_m).norm(), 0.05) << field::feature_name(t.type);
    if (field::has_orientation(t.type)) {
      EXPECT_NEAR(std::remainder(f->percept.orientation_rad - t.orientation_rad, 2 * field::kPi), 0.0, 0.1);
    }
    ++checked;
  }
  EXPECT_GE(checked, 5);  // L, T, penalty mark, two posts
  EXPECT_EQ(count(s.detection, FeatureType::kPenaltyMark), 1);
  EXPECT_EQ(count(s.detection, FeatureType::kGoalPost), 2);
  EXPECT_EQ(count(s.detection, FeatureType::kCentreCircle), 0);
  ASSERT_EQ(s.detection.balls.size(), 1u);
  EXPECT_LT((s.detection.balls[0].position_m - *scene.ball_m).norm(), 0.05);
}

TEST(FieldFeatureDetector, FindsTheCentreCircleAndTheHalfwayLinesCrossings) {
  const Seen s = render_and_detect(look(-1.6, 0.0, 0.5, 0.0, 0.45), field_render::FieldScene{});
  ASSERT_TRUE(s.detection.lines.circle);
  EXPECT_LT(s.detection.lines.circle->centre_m.norm(), 0.05);
  const DetectedFeature* centre = nearest(s.detection, FeatureType::kCentreCircle, Eigen::Vector2d::Zero());
  ASSERT_NE(centre, nullptr);
  EXPECT_LT(centre->percept.position_m.norm(), 0.05);
  for (const double y : {-0.75, 0.75}) {
    const DetectedFeature* x = nearest(s.detection, FeatureType::kXCross, {0.0, y});
    ASSERT_NE(x, nullptr) << y;
    EXPECT_LT((x->percept.position_m - Eigen::Vector2d(0.0, y)).norm(), 0.05) << y;
  }
  // Every line percept lies on a field line.
  for (const DetectedFeature& f : s.detection.features) {
    if (f.percept.type != FeatureType::kLine) continue;
    EXPECT_LT((spl_field().nearest_line_point(f.percept.position_m) - f.percept.position_m).norm(), 0.05);
  }
}

TEST(FieldFeatureDetector, EachPerceptCarriesTheCovarianceModelsCovariance) {
  const kinematics::Transformd pose = look(-1.6, 0.0, 0.5, 0.0, 0.45);
  const Seen s = render_and_detect(pose, field_render::FieldScene{});
  ASSERT_FALSE(s.detection.features.empty());
  const percepts::FixedCovarianceModel model(percepts::FixedCovarianceParameters{});
  for (const DetectedFeature& f : s.detection.features) {
    percepts::PixelFeature pixel;
    pixel.type = FeatureType::kLine;
    pixel.uv_px = f.uv_px;
    const auto p = percepts::percept_from_pixel(pixel, percepts::GroundCamera{pose, top_camera()},
                                                kinematics::CameraId::kTop, model, 0.0);
    ASSERT_TRUE(p);
    EXPECT_LT((p->covariance_m2 - f.percept.covariance_m2).norm(), 1e-12);
    EXPECT_LT((p->position_m - f.percept.position_m).norm(), 1e-9);
  }
}

TEST(FieldFeatureDetector, BareCarpetAndTheHallShowNothing) {
  // Beyond the side line, looking out over the border strip at the hall.
  const Seen s = render_and_detect(look(0.5, 3.3, 0.5, field::kPi / 2, 0.3), field_render::FieldScene{});
  EXPECT_TRUE(s.frame.truth.points.empty());
  EXPECT_TRUE(s.detection.features.empty());
  EXPECT_TRUE(s.detection.balls.empty());
}

TEST(FieldFeatureDetector, RefusesAnImageOfAnotherSize) {
  const FieldFeatureDetector detector(spl_field(), DetectorSettings{});
  const percepts::FixedCovarianceModel model(percepts::FixedCovarianceParameters{});
  const cv::Mat small(240, 320, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(detector.detect(small, percepts::GroundCamera{look(0, 0, 0.5, 0, 0.3), top_camera()},
                               kinematics::CameraId::kTop, model),
               std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::field_features
