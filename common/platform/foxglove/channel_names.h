// The native channels' topics, written once. Channels that show one robot's camera carry the
// robot id and the camera in their topic, so Foxglove's Image panel shows one stream per topic:
//   foxglove/camera/<robot>/<top|bottom>/image     foxglove.RawImage or foxglove.CompressedImage
//   foxglove/camera/<robot>/<top|bottom>/corners   foxglove.ImageAnnotations (the marker's corners)
//   foxglove/field                                 foxglove.SceneUpdate (poses, targets, roles, ball)
//   foxglove/calibration/progress                  naoloop.CalibrationProgress
//   foxglove/calibration/residuals                 naoloop.CalibrationResiduals
//   foxglove/calibration/log                       foxglove.Log (the calibration's status messages)
#pragma once

#include <string>
#include <string_view>

namespace naoloop::foxglove {

inline constexpr std::string_view kFieldTopic = "foxglove/field";
inline constexpr std::string_view kCalibrationProgressTopic = "foxglove/calibration/progress";
inline constexpr std::string_view kCalibrationResidualsTopic = "foxglove/calibration/residuals";
inline constexpr std::string_view kCalibrationLogTopic = "foxglove/calibration/log";
// The frame the field scene is drawn in (the field frame of idl/team.idl).
inline constexpr std::string_view kFieldFrame = "field";

// A robot id as one segment of a topic: letters, digits, '-', '_' and '.' kept, anything else
// '_', at most 64 characters; "_" for an empty id. Ids come off the wire and are not trusted.
std::string topic_segment(std::string_view robot_id);

// "top" or "bottom" for the IDL's camera number (anything else: "camera<N>").
std::string camera_name(int camera);

std::string camera_image_topic(std::string_view robot_id, int camera);
std::string camera_corners_topic(std::string_view robot_id, int camera);
// The frame of a camera's image and its annotations: "<robot>/<top|bottom>_camera".
std::string camera_frame_id(std::string_view robot_id, int camera);

}  // namespace naoloop::foxglove
