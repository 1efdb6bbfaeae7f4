// The calibration report: one self-contained HTML page with PNG figures that shows how a
// calibration fits its samples. A plain library: no DDS; `naoloop calibrate --report DIR` and
// `naoloop demo --report DIR` call it with the station's stored session.
//
// REQUIRES  the set-up (robot model, cameras, marker), the samples (measured joint angles, detected
//           corners), each sample's camera image (an empty cv::Mat when there is none), the
//           parameters the robot ran with before the session ("before"; zero if it had no offsets),
//           the solver's result ("after", its estimate, sigmas and verdict), the feet placement the
//           solver used.
// PROVIDES  in DIR (created if needed):
//   index.html              verdict with its reasons, rms before and after, parameter table
//                           (name, before, estimate, sigma in deg), ground-projection figures, the
//                           per-sample table and, per sample, its corner residuals; no scripts, no
//                           external assets
//   sample_<id>.png         the sample's image (grey canvas of the image size if it is missing) with
//                           the detected corners (green cross), the corners predicted with the
//                           "before" parameters (red circle) and with the estimate (blue circle)
//   rms_per_sample.png      bar chart of each sample's rms reprojection error, before and after (log)
//   corner_residuals.png    scatter of every corner's residual (predicted - detected) after calibration
// Each file is written atomically (temporary file, then rename) and index.html last, so a
// complete index.html only ever refers to complete figures.
//
// Predictions use the solver's measurement model: corner c of sample s is projected through
// T_F_optical(q_s, p) (measurement_model.h) with the sample camera's intrinsics at the sample's
// image size, for p = before and p = the estimate.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/core/calibrator.h"
#include "calibration/core/samples.h"
#include "calibration/core/settings.h"

namespace naoloop::report {

struct CornerFigure {
  int id = 0;
  Eigen::Vector2d detected_px{};
  Eigen::Vector2d before_px{};  // predicted with the before parameters; NaN if behind the camera
  Eigen::Vector2d after_px{};   // predicted with the estimate; NaN if behind the camera
  // |where the detected pixel's ray meets the ground - the corner's known place|; NaN if it misses.
  double ground_before_m = 0.0;
  double ground_after_m = 0.0;
};

struct SampleFigure {
  std::string id;
  std::string camera;
  int width_px = 0;  // the image size the corners are in
  int height_px = 0;
  std::vector<CornerFigure> corners;
  double rms_before_px = 0.0;  // sqrt(mean |predicted - detected|^2) over the corners
  double rms_after_px = 0.0;
  double max_after_px = 0.0;
  double ground_rms_before_m = 0.0;  // NaN if no ray meets the ground
  double ground_rms_after_m = 0.0;
  bool image_missing = true;  // set by write_calibration_report
  std::string image_file;     // set by write_calibration_report, relative to the report directory
};

struct ReportFigures {
  std::vector<SampleFigure> samples;  // in the order of the sample set
  double rms_before_px = 0.0;         // all corners of all samples
  double rms_after_px = 0.0;
  double max_after_px = 0.0;
  std::string index_html;          // set by write_calibration_report: the page's path
  std::vector<std::string> files;  // set by write_calibration_report: every file written
};

// The ground projection of a camera against a known truth (simulation only): where a ground
// point straight ahead lands when seen with the true parameters and projected back with the
// before or the estimated ones (ground_projection.h).
struct GroundAccuracy {
  std::string camera;
  double distance_m = 0.0;
  double before_error_m = 0.0;
  double after_error_m = 0.0;
};

struct ReportOptions {
  std::string title = "Calibration report";
  std::string robot_id;  // shown in the header (default: the sample set's robot id)
  std::string session_id;
  std::string before_label = "zero offsets";          // where the before parameters come from
  kinematics::FeetPlacement feet;                     // as the solver used them
  std::vector<GroundAccuracy> ground;                 // empty: not available (no truth)
  std::optional<calibration::ParamVector> truth_rad;  // simulation: a "true" column in the table
  std::vector<std::string> notes;                     // extra lines shown under the header
  // Simulation: each joint's true backlash half-width (a "true" column in the joint play table).
  std::optional<calibration::BacklashVector> backlash_truth_rad;
};

// The predicted corners and residuals of every sample for the before and after parameters.
// Throws std::invalid_argument for samples the solver would not take (unknown camera, corner id).
ReportFigures compute_report_figures(const calibration::CalibrationSetup& setup,
                                     const calibration::SampleSet& samples,
                                     const calibration::ParamVector& before_rad,
                                     const calibration::ParamVector& after_rad,
                                     const kinematics::FeetPlacement& feet);

// Writes the report into `dir` and returns its figures. `images[i]` is sample i's image (BGR or
// grey); images may be shorter than the sample set or hold empty matrices: those samples are drawn
// on a grey canvas and the page says that their image is missing. Throws std::runtime_error when a
// file cannot be written, std::invalid_argument as compute_report_figures().
ReportFigures write_calibration_report(const std::string& dir, const calibration::CalibrationSetup& setup,
                                       const calibration::SampleSet& samples,
                                       const std::vector<cv::Mat>& images,
                                       const calibration::ParamVector& before_rad,
                                       const calibration::CalibrationResult& result,
                                       const ReportOptions& options = {});

// Each sample's image from its `image` field (samples.h), relative to `base_dir`; an empty
// matrix where the field is empty or names no file. Throws util::InputError naming the file for one
// that is there but damaged or not a PNG or JPEG (vision::read_image_file): never half an image.
std::vector<cv::Mat> load_sample_images(const calibration::SampleSet& samples, const std::string& base_dir);

}  // namespace naoloop::report
