// A frame's detections (common/localization/field_features) as the wire's FieldFeatures
// (idl/localization.idl), at most the sequence's 128: the ball, the point features (intersections,
// circle, marks, posts), then the line points, so a cut loses line points first.
#pragma once

#include "localization.h"
#include "localization/field_features/field_feature_detector.h"
#include "localization/percepts/covariance_model.h"

namespace naoloop::feature_detection {

inline constexpr std::size_t kMaxWireFeatures = 128;

msg::FieldFeatureType wire_type(field::FeatureType type);
// robot_id, camera, stamps from the image; the features from the detection (each with its own
// covariance and shared Jacobian); the variances of the frame's shared angles from `model`, the one
// the detection used.
msg::FieldFeatures features_message(const msg::CameraImage& image,
                                    const field_features::FeatureDetection& detection,
                                    const percepts::GroundCovarianceModel& model);

}  // namespace naoloop::feature_detection
