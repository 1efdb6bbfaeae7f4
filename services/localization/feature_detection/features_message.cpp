#include "localization/feature_detection/features_message.h"

namespace naoloop::feature_detection {
namespace {

msg::FieldFeature wire_feature(msg::FieldFeatureType type, const Eigen::Vector2d& position_m,
                               const Eigen::Matrix2d& covariance_m2, const Eigen::Vector2d& uv_px) {
  msg::FieldFeature f;
  f.type(type);
  f.x_m(position_m.x());
  f.y_m(position_m.y());
  f.covariance_m2({covariance_m2(0, 0), covariance_m2(0, 1), covariance_m2(1, 0), covariance_m2(1, 1)});
  f.u_px(static_cast<float>(uv_px.x()));
  f.v_px(static_cast<float>(uv_px.y()));
  return f;
}

}  // namespace

msg::FieldFeatureType wire_type(field::FeatureType type) {
  switch (type) {
    case field::FeatureType::kLine:
      return msg::FEATURE_LINE;
    case field::FeatureType::kLCorner:
      return msg::FEATURE_L_CORNER;
    case field::FeatureType::kTJunction:
      return msg::FEATURE_T_JUNCTION;
    case field::FeatureType::kXCross:
      return msg::FEATURE_X_CROSS;
    case field::FeatureType::kCentreCircle:
      return msg::FEATURE_CENTRE_CIRCLE;
    case field::FeatureType::kPenaltyMark:
      return msg::FEATURE_PENALTY_MARK;
    case field::FeatureType::kGoalPost:
      return msg::FEATURE_GOAL_POST;
  }
  return msg::FEATURE_LINE;
}

msg::FieldFeatures features_message(const msg::CameraImage& image, const field_features::FeatureDetection& d,
                                    const percepts::GroundCovarianceModel& model) {
  msg::FieldFeatures out;
  const percepts::SharedAngles persistent = model.persistent_variance_rad2();
  const percepts::SharedAngles white = model.shared_variance_rad2() - persistent;
  for (int k = 0; k < percepts::kSharedAngles; ++k) {
    out.persistent_variance_rad2()[static_cast<std::size_t>(k)] = persistent[k];
    out.white_variance_rad2()[static_cast<std::size_t>(k)] = white[k];
  }
  out.robot_id(image.robot_id());
  out.camera(image.camera());
  out.stamp_ns(image.stamp_ns());
  out.image_sequence_number(image.sequence_number());
  std::vector<msg::FieldFeature> features;
  for (const field_features::BallPercept& b : d.balls) {
    features.push_back(wire_feature(msg::FEATURE_BALL, b.position_m, b.covariance_m2, b.uv_px));
  }
  for (const bool lines : {false, true}) {
    for (const field_features::DetectedFeature& f : d.features) {
      if ((f.percept.type == field::FeatureType::kLine) != lines || features.size() >= kMaxWireFeatures)
        continue;
      msg::FieldFeature w =
          wire_feature(wire_type(f.percept.type), f.percept.position_m, f.percept.covariance_m2, f.uv_px);
      const Eigen::Matrix2d& own = f.percept.independent_covariance_m2;
      w.own_covariance_m2({own(0, 0), own(0, 1), own(1, 0), own(1, 1)});
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < percepts::kSharedAngles; ++c)
          w.shared_jacobian()[static_cast<std::size_t>(r * percepts::kSharedAngles + c)] =
              f.percept.shared_jacobian(r, c);
      }
      w.orientation_rad(f.percept.orientation_rad);
      w.orientation_stddev_rad(f.percept.orientation_stddev_rad);
      features.push_back(w);
    }
  }
  if (features.size() > kMaxWireFeatures) features.resize(kMaxWireFeatures);
  out.features(features);
  return out;
}

}  // namespace naoloop::feature_detection
