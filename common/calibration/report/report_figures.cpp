// Predicted corners and residuals for the report (calibration_report.h).
#include <cmath>
#include <stdexcept>

#include "calibration/core/ground_projection.h"
#include "calibration/core/measurement_model.h"
#include "calibration/report/calibration_report.h"

namespace naoloop::report {
namespace {

using calibration::ParamVector;

Eigen::Vector2d project_or_nan(const camera::CameraIntrinsics& intrinsics,
                               const kinematics::Transformd& optical_in_feet,
                               const Eigen::Vector3d& point_in_feet) {
  const Eigen::Vector3d p = optical_in_feet.inverse() * point_in_feet;
  Eigen::Vector2d uv;
  if (!intrinsics.project(p.data(), uv.data())) uv.setConstant(std::nan(""));
  return uv;
}

double ground_error_or_nan(const calibration::MeasurementModel& model,
                           const camera::CameraIntrinsics& intrinsics,
                           const calibration::SampleKinematics& joints, const ParamVector& p,
                           const Eigen::Vector2d& uv_px, const Eigen::Vector3d& known_in_feet) {
  try {
    const auto ground = calibration::pixel_to_ground(model, intrinsics, joints, p, uv_px);
    return ground ? (*ground - known_in_feet).norm() : std::nan("");
  } catch (const std::invalid_argument&) {  // the pixel is outside the invertible distortion
    return std::nan("");
  }
}

// sqrt(sum / n) over the finite values; NaN if there are none.
struct RmsAccumulator {
  double sum2 = 0.0;
  int n = 0;
  void add(double value) {
    if (!std::isfinite(value)) return;
    sum2 += value * value;
    ++n;
  }
  double rms() const { return n > 0 ? std::sqrt(sum2 / n) : std::nan(""); }
};

}  // namespace

ReportFigures compute_report_figures(const calibration::CalibrationSetup& setup,
                                     const calibration::SampleSet& samples, const ParamVector& before_rad,
                                     const ParamVector& after_rad, const kinematics::FeetPlacement& feet) {
  const calibration::MeasurementModel model(setup.model, feet);
  ReportFigures out;
  RmsAccumulator all_before, all_after;
  for (std::size_t i = 0; i < samples.samples.size(); ++i) {
    const calibration::CalibrationSample& s = samples.samples[i];
    const std::string where = "sample " + std::to_string(i) + " ('" + s.id + "')";
    const auto camera = setup.cameras.find(s.camera);
    if (camera == setup.cameras.end() || (s.camera != "top" && s.camera != "bottom")) {
      throw std::invalid_argument(where + ": unknown camera '" + s.camera + "'");
    }
    camera::CameraIntrinsics intrinsics = camera->second;
    if (s.image_width_px > 0 && s.image_height_px > 0) {
      intrinsics = camera->second.scaled_to(s.image_width_px, s.image_height_px);
    }
    calibration::SampleKinematics joints = calibration::sample_kinematics(s, where);
    joints.camera = kinematics::camera_from_name(s.camera);
    const kinematics::Transformd before_optical = model.optical_in_feet(before_rad.data(), joints);
    const kinematics::Transformd after_optical = model.optical_in_feet(after_rad.data(), joints);

    SampleFigure f;
    f.id = s.id.empty() ? "s" + std::to_string(i) : s.id;
    f.camera = s.camera;
    f.width_px = intrinsics.width_px;
    f.height_px = intrinsics.height_px;
    RmsAccumulator before, after, ground_before, ground_after;
    for (const calibration::CornerObservation& c : s.corners) {
      if (c.id < 0 || c.id >= setup.board.num_corners()) {
        throw std::invalid_argument(where + ": corner id " + std::to_string(c.id) + " not on the marker");
      }
      const Eigen::Vector3d known = setup.board.corner_in_feet(c.id);
      CornerFigure cf;
      cf.id = c.id;
      cf.detected_px = c.uv_px;
      cf.before_px = project_or_nan(intrinsics, before_optical, known);
      cf.after_px = project_or_nan(intrinsics, after_optical, known);
      cf.ground_before_m = ground_error_or_nan(model, intrinsics, joints, before_rad, c.uv_px, known);
      cf.ground_after_m = ground_error_or_nan(model, intrinsics, joints, after_rad, c.uv_px, known);
      const double e_before = (cf.before_px - cf.detected_px).norm();
      const double e_after = (cf.after_px - cf.detected_px).norm();
      before.add(e_before);
      after.add(e_after);
      all_before.add(e_before);
      all_after.add(e_after);
      ground_before.add(cf.ground_before_m);
      ground_after.add(cf.ground_after_m);
      if (std::isfinite(e_after)) {
        f.max_after_px = std::max(f.max_after_px, e_after);
        out.max_after_px = std::max(out.max_after_px, e_after);
      }
      f.corners.push_back(cf);
    }
    f.rms_before_px = before.rms();
    f.rms_after_px = after.rms();
    f.ground_rms_before_m = ground_before.rms();
    f.ground_rms_after_m = ground_after.rms();
    out.samples.push_back(std::move(f));
  }
  out.rms_before_px = all_before.rms();
  out.rms_after_px = all_after.rms();
  return out;
}

}  // namespace naoloop::report
