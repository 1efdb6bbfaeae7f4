// The camera simulation: without hidden errors and noise its pixels lead back to the field's features
// where they are; a hidden pitch error biases distances the way an uncalibrated camera does.
#include "localization/percept_sim/camera_sim.h"

#include <gtest/gtest.h>

#include <limits>

namespace naoloop::percept_sim {
namespace {

const kinematics::NaoModel& nao() {
  static const kinematics::NaoModel model = kinematics::NaoModel::load_default();
  return model;
}

CameraSimParameters exact() {
  CameraSimParameters p;
  p.pixel_noise_px = 0.0;
  p.tilt_estimate_noise_rad = {0.0, 0.0};
  p.detection_probability = 1.0;
  return p;
}

double distance_to_nearest(const field::FieldModel& field, field::FeatureType type,
                           const Eigen::Vector2d& p) {
  if (type == field::FeatureType::kLine) return (field.nearest_line_point(p) - p).norm();
  double best = std::numeric_limits<double>::infinity();
  for (const field::FieldPoint& q : field.points_of(type)) best = std::min(best, (q.position_m - p).norm());
  return best;
}

TEST(CameraSim, WithoutErrorsThePixelsLeadBackToTheFeatures) {
  const field::FieldModel field{field::FieldDimensions{}};
  CameraSimulator sim(field, nao(), camera::load_default_cameras(), exact(), {}, 1);
  const field::FieldPose truth{-2.0, -1.0, 0.4};
  int features = 0;
  for (double t = 0.0; t < 3.0; t += 0.5) {
    for (const CameraView& v : sim.views(truth, t)) {
      for (const percepts::PixelFeature& f : v.features) {
        const auto ground = v.believed.ground_of_pixel(f.uv_px);
        ASSERT_TRUE(ground.has_value());
        EXPECT_LT(distance_to_nearest(field, f.type, truth.to_field(*ground)), 1e-6)
            << field::feature_name(f.type);
        ++features;
      }
    }
  }
  EXPECT_GT(features, 30);
}

TEST(CameraSim, AHiddenPitchErrorMakesFarFeaturesSeemFarther) {
  const field::FieldModel field{field::FieldDimensions{}};
  HiddenCameraErrors hidden;
  hidden.top_rpy_rad = {0.0, 1.0 * field::kPi / 180, 0.0};  // pitched down 1 deg more than believed
  CameraSimulator sim(field, nao(), camera::load_default_cameras(), exact(), hidden, 1);
  const field::FieldPose truth{-3.0, 0.0, 0.0};
  int far = 0;
  for (const CameraView& v : sim.views(truth, 0.0)) {
    if (v.id != kinematics::CameraId::kTop) continue;
    for (const percepts::PixelFeature& f : v.features) {
      if (f.type == field::FeatureType::kLine) continue;
      const Eigen::Vector2d believed = *v.believed.ground_of_pixel(f.uv_px);
      // The nearest feature of the type to the true one: the one actually seen.
      double true_distance = 0.0, best = std::numeric_limits<double>::infinity();
      for (const field::FieldPoint& q : field.points_of(f.type)) {
        const Eigen::Vector2d r = truth.to_robot(q.position_m);
        const double e = std::abs(std::atan2(r.y(), r.x()) - std::atan2(believed.y(), believed.x()));
        if (e < best && r.x() > 0) {
          best = e;
          true_distance = r.norm();
        }
      }
      if (true_distance > 2.0) {
        ++far;
        EXPECT_GT(believed.norm(), true_distance + 0.02) << field::feature_name(f.type);
      }
    }
  }
  EXPECT_GT(far, 1);
}

TEST(CameraSim, TheSameSeedSeesTheSame) {
  const field::FieldModel field{field::FieldDimensions{}};
  CameraSimulator a(field, nao(), camera::load_default_cameras(), {}, {}, 5);
  CameraSimulator b(field, nao(), camera::load_default_cameras(), {}, {}, 5);
  const auto va = a.views({0.0, 0.0, 1.0}, 0.3);
  const auto vb = b.views({0.0, 0.0, 1.0}, 0.3);
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i) {
    ASSERT_EQ(va[i].features.size(), vb[i].features.size());
    for (std::size_t k = 0; k < va[i].features.size(); ++k) {
      EXPECT_EQ(va[i].features[k].uv_px, vb[i].features[k].uv_px);
    }
  }
}

}  // namespace
}  // namespace naoloop::percept_sim

namespace naoloop::percept_sim {
namespace {

// The head looks at a ball ahead for the last half of each head cycle, the ball's pixel leads back to
// the ground under it, a ball behind the robot is not seen, and the field features are those of a
// world without a ball whenever the head points the same way.
TEST(CameraSim, SeesABallAheadWhereItIsAndNotOneBehind) {
  const field::FieldModel field{field::FieldDimensions{}};
  const field::FieldPose truth{-2.0, -1.0, 0.4};
  const Eigen::Vector2d ahead = truth.to_field({1.5, 0.6}), behind = truth.to_field({-1.5, 0.0});
  CameraSimulator with_ball(field, nao(), camera::load_default_cameras(), exact(), {}, 1);
  CameraSimulator without(field, nao(), camera::load_default_cameras(), exact(), {}, 1);
  int seen_ahead = 0, seen_behind = 0;
  for (double t = 0.0; t < 8.0; t += 0.1) {
    const bool looking = std::fmod(t, 4.0) >= 2.0;
    const std::vector<CameraView> a = with_ball.views(truth, t, looking ? ahead : behind);
    const std::vector<CameraView> b = without.views(truth, t);
    for (std::size_t c = 0; c < a.size(); ++c) {
      if (!a[c].ball_uv_px) continue;
      (looking ? seen_ahead : seen_behind)++;
      const std::optional<Eigen::Vector2d> g = a[c].believed.ground_of_pixel(*a[c].ball_uv_px);
      ASSERT_TRUE(g);
      EXPECT_LT((*g - Eigen::Vector2d(1.5, 0.6)).norm(), 1e-6);
    }
    if (!looking) {
      ASSERT_EQ(a[0].features.size(), b[0].features.size()) << "t = " << t;
      EXPECT_FALSE(a[0].ball_uv_px || a[1].ball_uv_px);
    }
  }
  EXPECT_GE(seen_ahead, 20);
  EXPECT_EQ(seen_behind, 0);
}

}  // namespace
}  // namespace naoloop::percept_sim
