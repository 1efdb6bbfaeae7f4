// What a set of calibration samples must satisfy before the solver sees it, and the limits on its
// size. The samples file reader, `naoloop solve`, the station (samples arriving over DDS) and
// calibrate() all apply these same checks, so no source of samples can fool the solver into a
// confident answer or make it take gigabytes.
//
// Bad input raises util::InputError naming the source (the samples file, or the robot's session),
// the sample ("sample 3 ('s03')") and the field ("joint_angles_rad.LKneePitch", "corners[2].u_px").
//
// Checks of one sample that need no set-up (check_sample):
//   - every joint reading finite; the joints the calibration uses known and within the joint's
//     mechanical range (common/platform/robot) widened by kJointRangeToleranceRad, the largest zero-point
//     shift a measured reading may carry;
//   - inertial angles finite and within +-kMaxInertialAngleRad;
//   - an image size, if given, positive and at most kMaxImageSidePx on each side;
//   - at most kMaxCornersPerSample corners, ids non-negative and unique, pixels finite and, when
//     the image size is known, inside the image widened by kCornerOutsideImageFraction of its size.
// Checks of a whole set (check_sample_set): at most kMaxSamples samples, sample ids unique, and no
// sample repeated under another id (same camera, identical joint readings and corners): a repeated
// sample counts its information twice and shrinks every standard deviation.
// The checks that need the set-up (the camera's reference resolution, the marker's corner ids,
// enough residuals for the parameters) are in validate_samples() (calibrator.h), which calls these.
#pragma once

#include <cstddef>
#include <string>

#include "calibration/core/samples.h"
#include "platform/util/angles.h"

namespace naoloop::calibration {

inline constexpr std::size_t kMaxSamples = 1000;                // a station session takes about 20
inline constexpr std::size_t kMaxCornersPerSample = 100;        // the marker has 9 inner corners
inline constexpr int kMaxImageSidePx = 8192;                    // the NAO's native 1280 x 960
inline constexpr std::size_t kMaxSamplesFileBytes = 32u << 20;  // kMaxSamples full samples fit
inline constexpr double kJointRangeToleranceRad = util::deg_to_rad(20.0);
inline constexpr double kMaxInertialAngleRad = util::deg_to_rad(90.0);
inline constexpr double kCornerOutsideImageFraction = 0.5;

// "sample 3 ('s03')": how messages name a sample.
std::string sample_label(std::size_t index, const std::string& id);

// The source a set's messages name: its file, or the robot's samples when it came from elsewhere.
std::string samples_source(const SampleSet& set);

// Throws util::InputError (source, "<sample label>: <field>", problem).
void check_sample(const CalibrationSample& sample, std::size_t index, const std::string& source);
void check_sample_set(const SampleSet& set);  // check_sample() of each, then the set's own rules
// A corner far outside a width x height image (beyond kCornerOutsideImageFraction of its size).
void check_corner_in_image(const CornerObservation& corner, std::size_t corner_index, int width_px,
                           int height_px, const std::string& source, const std::string& label);

}  // namespace naoloop::calibration
