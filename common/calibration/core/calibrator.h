// The calibration solver: samples in, estimates with uncertainties and a verdict out. No files,
// no DDS: the `naoloop solve` command, the solver service and the benchmarks all call calibrate().
//
// Problem: one parameter block of kNumParams values (parameters.h); disabled parameters and the
// parameters a stage keeps fixed are held constant with a SubsetManifold. Residual blocks, each
// divided by its measurement sigma (settings.h):
//   per observed corner   ReprojectionError (px, Huber loss)  or  GroundPlaneError (m, Huber loss)
//   per sample            ClosedLoopError (right sole in the template), InertialError (if measured)
// Solved with Levenberg-Marquardt (dense QR), automatic derivatives by default, central numeric
// differences on request. Strategy: the configured stages release parameter groups one after the
// other (default: one stage, everything free from zero offsets); if the result is not accepted the
// whole sequence restarts from random offsets (seeded, +-start_range) up to max_starts times, and
// the result reports how many starts were needed.
// Joint readings: the error of a joint reading (encoder noise, quantisation, residual backlash;
// settings.joint_sigma_rad) is shared by every residual of its sample. After the robust solve, the
// corners within settings.outlier_sigmas are solved again by generalised least squares: one
// residual block per sample, whitened with W = L^-1 (S = L L^T = I + sigma_q^2 J_q J_q^T, J_q: derivatives
// by the sample's 13 joint readings), taken at the robust solution and once more at the new one.
// This is the maximum-likelihood estimate for that noise model, and the covariance (ceres::Covariance,
// dense SVD, always from exact derivatives, at the solution with all enabled parameters free) of
// the whitened problem is then honest about the joints.
// Verdict: converged; corner RMS and right-foot loop error; covariance computable, condition number;
// task-oriented precision (top camera ground projection and torso orientation in the working
// stance, calibration/task_accuracy.h); and no single parameter beyond settings.max_std_rad.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibration/core/backlash.h"
#include "calibration/core/measurement_model.h"
#include "calibration/core/samples.h"
#include "calibration/core/settings.h"

namespace naoloop::calibration {

struct StageReport {
  std::string name;
  int start = 0;            // which start (0: from zero offsets)
  std::string termination;  // Ceres termination type ("CONVERGENCE", "NO_CONVERGENCE", ...)
  bool usable = false;
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double time_s = 0.0;
  std::string brief_report;  // ceres::Solver::Summary::BriefReport()
};

struct CornerStats {
  int sample = 0;  // index into the sample set
  int corner_id = 0;
  Eigen::Vector2d reprojection_px{};  // predicted - detected
  Eigen::Vector2d ground_m{};         // ground intersection - known place (NaN if the ray misses)
};

struct SampleStats {
  std::string id;
  std::string camera;
  int corners = 0;
  double rms_px = 0.0;  // sqrt(mean |predicted - detected|^2)
  double max_px = 0.0;
  double ground_rms_m = 0.0;
  double loop_position_m = 0.0;    // |t_pred - t_template| of the right sole
  double loop_rotation_rad = 0.0;  // angle of R_template^T R_pred
  double inertial_roll_rad = 0.0;  // predicted + offset - measured (0 without inertial data)
  double inertial_pitch_rad = 0.0;
};

struct Verdict {
  bool accepted = false;
  std::vector<std::string>
      reasons;  // why not: "not converged: ...", "residual too high: ...", "ill-conditioned: ..."
};

// One sigma of what a user of the calibration needs (calibration/task_accuracy.h): where the top
// camera's pixels land on the ground and the torso's orientation, in the working stance.
struct TaskStd {
  bool available = false;
  double ground_1m_m = 0.0;
  double ground_3m_m = 0.0;
  double torso_roll_rad = 0.0;
  double torso_pitch_rad = 0.0;
};

struct CalibrationResult {
  std::string robot_id;
  ParamVector estimate_rad{};
  ParamMask enabled{};
  ParamVector std_rad{};               // NaN for disabled parameters or without a covariance
  Eigen::MatrixXd covariance_rad2;     // enabled parameters only, in index order
  std::vector<int> covariance_params;  // the parameter index of each covariance row
  bool covariance_ok = false;
  double std_scale = 1.0;                // max(1, sqrt(reduced chi^2)) applied to the std
  std::optional<ParamVector> truth_rad;  // copied from the samples (synthetic data)

  bool converged = false;
  std::string termination;  // of the final stage of the chosen start
  int starts_tried = 0;
  int chosen_start = 0;
  std::vector<StageReport> stages;  // every stage of every start, in order

  int residuals = 0;  // scalar residuals in the problem
  int free_parameters = 0;
  double final_cost = 0.0;    // Ceres cost, 0.5 * sum of squared (robustified) residuals
  double reduced_chi2 = 0.0;  // 2 cost / (residuals - free parameters)
  double rms_px = 0.0;        // all corners
  double max_px = 0.0;
  double ground_rms_m = 0.0;
  double max_loop_position_m = 0.0;
  double max_loop_rotation_rad = 0.0;
  double condition_number = 0.0;  // of the weighted Jacobian, enabled columns
  double joint_sigma_rad = 0.0;   // joint reading error whitened in (0: robust solve only)
  TaskStd task_std;
  std::vector<SampleStats> samples;
  std::vector<CornerStats> corners;

  Verdict verdict;
  std::vector<std::string> notes;  // e.g. parameters fixed for lack of data
  std::string hip_yaw_pitch_model;
  DiffMode diff = DiffMode::kAutomatic;
  CornerResidual corner_residual = CornerResidual::kImage;
  double solve_time_s = 0.0;  // all starts and stages, plus covariance
  // Set by calibrate_with_backlash() (backlash_solve.h) for samples from both approach directions.
  BacklashReport backlash;
};

// Throws util::InputError when the samples or the settings cannot be used (the message names the
// source, the sample, the field and the problem: the checks of sample_checks.h, missing joints,
// unknown camera, corner ids not on the marker, corners far outside the image, too few corners or
// residuals, no parameter enabled).
CalibrationResult calibrate(const CalibrationSetup& setup, const SampleSet& samples,
                            const CalibrationSettings& settings);

// The verdict calibrate() gives `result` (its converged flag, residuals, covariance, task figures and
// the standard deviation of each enabled parameter), for a result refined after calibrate().
Verdict judge_calibration(const CalibrationResult& result, const CalibrationSettings& settings);

// Only the input checks of calibrate(); throws as calibrate() does. The station applies them to
// samples arriving over DDS and `naoloop solve` to a samples file, through calibrate().
void validate_samples(const CalibrationSetup& setup, const SampleSet& samples,
                      const CalibrationSettings& settings);

// The cost calibrate() minimises in its final step, at `params`, on all corners: Ceres' cost
// (0.5 sum of squares) of the residuals whitened for the joint readings at `params` when
// settings.joint_sigma_rad > 0, of the robust (Huber) residuals otherwise. For comparing an
// estimate with another point, e.g. the truth of synthetic samples.
double objective(const CalibrationSetup& setup, const SampleSet& samples, const CalibrationSettings& settings,
                 const ParamVector& params);

// The Jacobian of all residuals (sigma-scaled, without loss function, exact derivatives) with
// respect to all kNumParams parameters at `params`, for observability analysis. Residual rows in
// the order of row_labels ("s00/c3/u", "s00/loop/x", "s00/imu/roll", ...).
struct ResidualJacobian {
  Eigen::MatrixXd jacobian;  // rows: residuals, columns: kNumParams parameters (rad)
  Eigen::VectorXd residuals;
  std::vector<std::string> row_labels;
};
ResidualJacobian residual_jacobian(const CalibrationSetup& setup, const SampleSet& samples,
                                   const CalibrationSettings& settings, const ParamVector& params);

// The joint angles of a sample in the measurement model's order; throws util::InputError (source
// `where`) for a missing, unknown or non-finite joint.
SampleKinematics sample_kinematics(const CalibrationSample& sample, const std::string& where);

}  // namespace naoloop::calibration
