// The marker detection service: finds the calibration board's corners in camera images.
//
// READS   naoloop/camera_image      (CameraImage; every robot, or one with --robot)
// WRITES  naoloop/marker_detection  (MarkerDetection, reliable: found + corners with ids, or not found)
// PARAMETERS
//   board          the marker board file (config/markers/default_board.yaml): pattern and colours
//   robot_id       only this robot's images (empty: all)
// Frames are processed newest first: while the detector works on one image, later images of the
// same robot and camera replace each other, so a slow detector never falls behind the stream.
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "calibration/vision/detector.h"
#include "platform/dds/messages.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"

namespace naoloop::marker_detection {

struct MarkerDetectionConfig {
  std::string board_file;  // empty: the default board
  std::string robot_id;    // empty: every robot
  double duration_s = 0.0;
};

class MarkerDetectionApp final : public util::Application {
 public:
  MarkerDetectionApp(const dds::DdsOptions& dds_options, const MarkerDetectionConfig& config);
  ~MarkerDetectionApp() override;

  // Detects until stop() (or duration_s); says on stderr how many images it processed.
  void run() override;
  void stop() override;

 private:
  void on_image(const msg::CameraImage& image);
  std::uint64_t detect_until_stopped();  // returns the images processed

  util::StopSignal stop_;

  MarkerDetectionConfig config_;
  vision::MarkerDetector detector_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::pair<std::string, int>, msg::CameraImage> pending_;  // newest per robot and camera

  dds::Participant participant_;
  dds::MarkerDetectionWriter writer_;
  dds::CameraImageReader reader_;  // last: its callback uses the members above
};

}  // namespace naoloop::marker_detection
