// Calibration samples: what the robot measured when it saw the marker, and the file format.
//
// Samples file (JSON, all angles in radians, pixels in the image's own resolution):
// {
//   "format": "naoloop-calibration-samples",        // required
//   "version": 1,                                    // required
//   "robot_id": "nao-23",                            // required, free text
//   "samples": [                                     // required, one per image
//     {
//       "id": "s00",                                 // optional, default "s<index>"
//       "camera": "bottom",                          // required: "top" | "bottom"
//       "joint_angles_rad": {"HeadYaw": 0.1, "HeadPitch": 0.2, "LHipYawPitch": -0.05, ...},
//                                                    // required: HeadYaw, HeadPitch, LHipYawPitch,
//                                                    // L/R HipRoll, HipPitch, KneePitch, AnklePitch,
//                                                    // AnkleRoll (wire names; RHipYawPitch may be
//                                                    // given only if equal to LHipYawPitch; arms
//                                                    // and hands are allowed and ignored)
//       "inertial_rad": {"roll": 0.01, "pitch": 0.2},// optional: torso angles from the inertial unit
//       "image_size_px": [640, 480],                 // optional, default: the camera's reference size
//       "image": "images/s00.png",                   // optional, not read by the solver
//       "approach_sign": 1,                          // optional: +1 every leg and head joint reached its
//                                                    // target from below, -1 from above, 0 (default)
//                                                    // not recorded; both signs: backlash is estimated
//       "corners": [{"id": 0, "u_px": 312.4, "v_px": 201.0}, ...]
//                                                    // required: marker inner corners seen, ids as in
//                                                    // config/markers/*.yaml
//     }
//   ],
//   "truth": {"offsets_deg": {"LHipRoll": 1.5, ...}} // optional: hidden offsets of synthetic data,
//                                                    // only shown next to the estimates
// }
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calibration/core/parameters.h"

namespace naoloop::calibration {

struct CornerObservation {
  int id = 0;               // marker inner-corner id
  Eigen::Vector2d uv_px{};  // OpenCV pixel coordinates
};

struct InertialAngles {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
};

struct CalibrationSample {
  std::string id;
  std::string camera;                              // "top" | "bottom"
  std::map<std::string, double> joint_angles_rad;  // measured, by wire name
  std::optional<InertialAngles> inertial;
  std::vector<CornerObservation> corners;
  int image_width_px = 0;  // 0: the camera's reference resolution
  int image_height_px = 0;
  std::string image_path;
  int approach_sign = 0;  // +1 from below, -1 from above, 0 not recorded (calibration/backlash.h)
};

struct SampleSet {
  std::string source;  // the file it was read from; empty for samples from elsewhere (DDS, synthetic)
  std::string robot_id;
  std::vector<CalibrationSample> samples;
  std::optional<ParamVector> truth_rad;  // hidden offsets (synthetic data only)
};

inline constexpr const char* kSamplesFormat = "naoloop-calibration-samples";

// Throw util::InputError naming the file, the sample and the field that is wrong; the file is
// bounded (kMaxSamplesFileBytes, kMaxSamples, kMaxCornersPerSample) and checked with
// check_sample_set() (sample_checks.h).
SampleSet read_samples_file(const std::string& path);
SampleSet parse_samples_json(const std::string& text, const std::string& source_name = "<string>");
std::string samples_to_json(const SampleSet& samples);  // pretty printed
void write_samples_file(const SampleSet& samples, const std::string& path);

}  // namespace naoloop::calibration
