// The errors the calibration left, learned on the field: a Kalman filter on the angles every percept
// of a frame shares (percepts/covariance_model.h: torso roll and pitch, each camera's roll, pitch and
// yaw), started from the calibration's own covariance.
//
// Model: a percept's position is its true position moved by its shared angles' error e,
//   p = p_true + J e + n,   J = d(p)/d(shared angles) (Percept::shared_jacobian),
//   n ~ N(0, S_own + J W J^T)   (S_own the percept's own covariance, W the frame's white part: the
//                               tilt estimate's error, shared by the frame's percepts),
// e the believed angles minus the true ones (a camera pitched 1 deg more than believed: e = -1 deg),
// constant but for a slow random walk (the head's play, a joint warming up):
//   prior e ~ N(0, P0), P0 = the model's persistent variance (what the calibration says it left:
//   0.1 deg for a calibrated robot, 3 deg of pitch for one never calibrated).
// learn(): at a pose the filter is sure of, each percept is associated with the nearest field
// feature of its type (a line point: only the distance across the line counts); the residuals of
// the frame, stacked, update e (their noise covariance includes the pose's own, mapped through the
// association, so a pose error is not taken for an angle error). A percept whose innovation is beyond
// gate_sigma is left out.
// corrected(): each percept moved by -J e, its covariance S_own + J (P + W + V_unlearned) J^T: far
// percepts weigh as much as what is still unknown of the angles says.
// Camera yaw is not learned: on the field it is the robot's heading in disguise (a yaw error turns
// every percept of a camera like a heading error would), so its variance stays in the covariance.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "localization/amcl/association_grid.h"
#include "localization/field/field_pose.h"
#include "localization/percepts/percept.h"

namespace naoloop::amcl {

struct SharedAngleEstimatorParameters {
  // Which shared angles are learned (torso roll, pitch; top camera roll, pitch, yaw; bottom camera
  // roll, pitch, yaw).
  std::array<bool, percepts::kSharedAngles> learned{true, true, true, true, false, true, true, false};
  double random_walk_rad_per_frame = 2e-4;
  // Learn only from poses the filter is this sure of (its position standard deviation, the larger
  // axis) and from frames with at least min_percepts associated percepts.
  double max_pose_stddev_m = 0.1;
  int min_percepts = 3;
  double gate_sigma = 3.0;
};

struct FrameAngleVariances {
  percepts::SharedAngles persistent_rad2 = percepts::SharedAngles::Zero();  // the calibration's
  percepts::SharedAngles white_rad2 = percepts::SharedAngles::Zero();       // new every frame
};

// One scalar residual of a frame: y = g e + q (pose error) + own noise.
struct ResidualRow {
  double y = 0.0;
  Eigen::Matrix<double, 1, percepts::kSharedAngles> g =
      Eigen::Matrix<double, 1, percepts::kSharedAngles>::Zero();  // d(y)/d(shared angles)
  Eigen::RowVector3d q = Eigen::RowVector3d::Zero();              // d(y)/d(pose)
  int percept = 0;                                                // which percept (its rows share noise)
  Eigen::Vector2d own_direction = Eigen::Vector2d::Zero();        // y's direction in the robot frame
};

class SharedAngleEstimator {
 public:
  explicit SharedAngleEstimator(const SharedAngleEstimatorParameters& parameters = {});

  // The prior from the model's variances; a prior different from the last one (new offsets) starts
  // the estimate again.
  void set_prior(const FrameAngleVariances& variances);
  // The frame's percepts with what is known of the shared angles taken out. Percepts without a
  // shared Jacobian are returned as they are.
  std::vector<percepts::Percept> corrected(const std::vector<percepts::Percept>& percepts) const;
  // One frame at a pose the filter is sure of (`pose_covariance`: m^2, m rad, rad^2). Returns the
  // number of percepts used (0: not learned from, the pose not sure enough or too few percepts).
  int learn(const std::vector<percepts::Percept>& percepts, const field::FieldPose& pose,
            const Eigen::Matrix3d& pose_covariance, const AssociationGrid& grid);

  const percepts::SharedAngles& mean_rad() const { return mean_; }
  percepts::SharedAngles stddev_rad() const;
  bool active() const { return active_; }

 private:
  // The frame's white angles and the angles not learned (rad^2): noise in every residual.
  percepts::SharedAngles noise_angles_rad2() const;
  // The rows of every percept associated at `pose` whose innovation passes the gate; `used` percepts.
  std::vector<ResidualRow> gated_rows(const std::vector<percepts::Percept>& percepts,
                                      const field::FieldPose& pose, const Eigen::Matrix3d& pose_covariance,
                                      const AssociationGrid& grid, int* used) const;

  using Matrix8 = Eigen::Matrix<double, percepts::kSharedAngles, percepts::kSharedAngles>;

  SharedAngleEstimatorParameters parameters_;
  FrameAngleVariances prior_;
  bool active_ = false;  // a prior with something to learn was set
  percepts::SharedAngles mean_ = percepts::SharedAngles::Zero();
  Matrix8 covariance_ = Matrix8::Zero();
};

}  // namespace naoloop::amcl
