// Observability of the calibration parameters for a set of poses.
//
// The residuals of all samples (calibration/calibrator.h: residual_jacobian(), each row divided by
// its measurement sigma, exact derivatives) are differentiated with respect to the enabled
// parameters at the nominal model (all offsets 0, noise-free synthetic samples of the poses). The
// singular values s_1 >= ... >= s_L of that Jacobian J decide:
//   rank        #{ s_i > rank_tolerance * s_1 }; full rank = L, the number of enabled parameters
//   condition   s_1 / s_L (infinite when rank deficient)
//   O1 = (s_1 ... s_L)^(1/L) / sqrt(m)   m = number of poses      (Borm and Menq)
//   O2 = s_L / s_1,  O3 = s_L,  O4 = s_L^2 / s_1,  O5 = 1 / sum(1 / s_i)   (Nahvi and Hollerbach)
//   log det(J^T J) = 2 sum log s_i      (the D-optimality criterion)
//   bound_i = sqrt((J^T J)^-1)_ii       the Cramer-Rao bound of parameter i for noise at the sigmas
// Directions in parameter space that no residual sees (the right singular vectors of the singular
// values at or below the tolerance) are written as parameter combinations by name: the null-space
// basis is brought to reduced row echelon form (pivots in parameter order, so a single unobservable
// parameter reads as its own name) and each vector is scaled to a largest coefficient of 1, e.g.
// "LHipRoll + RHipRoll".
//
// Formulations: kClosedLoop is the project's (left leg as support chain, the right leg through the
// closed-loop residual); kLeftLegOnly drops the closed-loop residual as the MRL-SPL report's
// published code does, so the right leg never enters the problem.
// Encoder noise (joint_noise_rad > 0) enters the information as correlated noise of one sample's
// residuals: per sample the rows are whitened with (I + sigma_q^2 J_q J_q^T)^(-1/2), J_q being the
// derivatives with respect to the measured joint angles (equal to those with respect to the joint
// offsets, since the model sees q + dq only).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibration/core/calibrator.h"
#include "calibration/core/synthetic.h"
#include "calibration/pose_planning/pose_file.h"

namespace naoloop::pose_planning {

enum class Formulation { kClosedLoop, kLeftLegOnly };
Formulation formulation_from_name(const std::string& name);  // "closed-loop" | "left-leg"; throws
const char* name_of(Formulation formulation);

// The settings with the formulation applied (kLeftLegOnly: no closed-loop residual).
calibration::CalibrationSettings with_formulation(calibration::CalibrationSettings settings,
                                                  Formulation formulation);

// Indices of the enabled parameters, in parameter order.
std::vector<int> enabled_params(const calibration::ParamMask& enabled);

std::vector<calibration::SyntheticPose> synthetic_poses(const std::vector<CalibrationPose>& poses);

// One noise-free sample per pose, seen through the model with `offsets` (joint limits not checked:
// that is plan_pose()'s job). Throws std::invalid_argument for a pose out of reach or one whose
// camera sees fewer corners than settings.min_corners_per_sample.
calibration::SampleSet nominal_samples(const calibration::CalibrationSetup& setup,
                                       const calibration::CalibrationSettings& settings,
                                       const std::vector<CalibrationPose>& poses,
                                       const calibration::ParamVector& offsets = {});

// The Jacobian of `jacobian` restricted to the columns `params`, each sample's rows whitened for
// encoder noise of standard deviation joint_noise_rad (see the file comment; 0: unchanged).
// With `residuals`, the residual vector is whitened the same way and written there.
Eigen::MatrixXd whitened_jacobian(const calibration::ResidualJacobian& jacobian,
                                  const std::vector<int>& params, double joint_noise_rad,
                                  Eigen::VectorXd* residuals = nullptr);

struct ParameterTerm {
  int param = 0;
  double coefficient = 0.0;
};

struct Direction {
  std::vector<ParameterTerm> terms;  // largest |coefficient| = 1, terms below 0.005 dropped
  std::string text;                  // "LHipRoll + RHipRoll - 0.25 ImuRoll"
};

struct ObservabilityReport {
  std::vector<int> params;  // the analysed (enabled) parameters, the columns of the Jacobian
  int poses = 0;
  int residuals = 0;
  Eigen::VectorXd singular_values;  // descending
  int rank = 0;
  double rank_tolerance = 0.0;    // relative to s_1
  double condition_number = 0.0;  // infinite when rank deficient
  double o1 = 0, o2 = 0, o3 = 0, o4 = 0, o5 = 0;
  double log_det = 0.0;                 // log det(J^T J); -infinity when rank deficient
  std::vector<Direction> unobservable;  // one per missing rank
  Direction weakest;                    // right singular vector of s_L (scaled like the others)
  std::vector<double> bound_rad;        // per analysed parameter; infinite when rank deficient
  Eigen::MatrixXd covariance_rad2;      // (J^T J)^-1 over the analysed parameters; empty when deficient

  bool full_rank() const { return rank == static_cast<int>(params.size()); }
};

ObservabilityReport analyse_jacobian(const Eigen::MatrixXd& jacobian, const std::vector<int>& params,
                                     int poses, double rank_tolerance = 1e-9);

struct ObserveOptions {
  Formulation formulation = Formulation::kClosedLoop;
  double rank_tolerance = 1e-9;
  double joint_noise_rad = 0.0;
};

// The analysis of a pose set at the nominal model with the settings' enabled parameters.
ObservabilityReport observe_poses(const calibration::CalibrationSetup& setup,
                                  const calibration::CalibrationSettings& settings,
                                  const std::vector<CalibrationPose>& poses,
                                  const ObserveOptions& options = {});

// A direction as parameter names with coefficients (`vector` indexed like `params`).
Direction describe_direction(const Eigen::VectorXd& vector, const std::vector<int>& params);

}  // namespace naoloop::pose_planning
