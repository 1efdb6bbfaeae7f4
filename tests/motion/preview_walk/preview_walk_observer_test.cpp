// The preview walk's state observer and capture step in the loop, on an ideal robot: the joints follow
// the targets and the FSRs press at the model's ZMP on the support sole (no reading in double support);
// its readings are of now (delay_cycles 0).
// The observer's estimate stays on the commanded CoM; fed back in full it leaves the walk as planned;
// a push (the measured legs leaning the body forward at 0.5 m/s for 0.2 s) moves the next landing
// forward, within max_step_shift_m; the undisturbed walk's landings are not moved.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "motion/preview_walk/preview_walk_engine.h"
#include "motion/preview_walk/preview_walk_parameters.h"

namespace naoloop::preview_walk {
namespace {

using stability::MotionMode;
using stability::SupportFoot;

constexpr double kDt = 0.01;
constexpr double kRobotKg = 5.3;

walk::WalkRequest walking(double forward) {
  walk::WalkRequest r;
  r.mode = MotionMode::kWalk;
  r.forward_mps = forward;
  return r;
}

PreviewWalkParameters ideal_robot_parameters() {
  PreviewWalkParameters p = load_preview_walk_parameters();
  p.observer.delay_cycles = 0;  // the ideal robot's readings are of now
  return p;
}

// The FSRs of one sole pressing with kRobotKg at `zmp` (ground frame): bilinear weights between the
// front and rear, the inner and outer sensors (the sensors nearly form a rectangle). Not clamped to the
// sensors' hull: the inward ZMP target lies on its edge, and the ideal robot's reading is exact.
void press(const std::array<double, 3>& sole, bool left, const std::array<double, 2>& zmp,
           const PreviewWalkParameters& p, std::array<double, 8>& fsr_kg) {
  const Eigen::Vector2d local =
      Eigen::Rotation2Dd(-sole[2]) * Eigen::Vector2d(zmp[0] - sole[0], zmp[1] - sole[1]);
  const auto& f = p.fsr_left_m;  // front-left, front-right, rear-left, rear-right
  const double front = 0.5 * (f[0][0] + f[1][0]), rear = 0.5 * (f[2][0] + f[3][0]);
  const double y_left = 0.5 * (f[0][1] + f[2][1]), y_right = 0.5 * (f[1][1] + f[3][1]);
  const double y = left ? local.y() : -local.y();
  const double ax = (local.x() - rear) / (front - rear);
  const double ay = (y - y_right) / (y_left - y_right);
  const std::size_t base = left ? 0 : 4;
  fsr_kg[base + 0] = kRobotKg * ax * ay;
  fsr_kg[base + 1] = kRobotKg * ax * (1 - ay);
  fsr_kg[base + 2] = kRobotKg * (1 - ax) * ay;
  fsr_kg[base + 3] = kRobotKg * (1 - ax) * (1 - ay);
}

class Rig {
 public:
  explicit Rig(PreviewWalkParameters p) : model_(kinematics::NaoModel::load_default()), engine_(model_, p) {
    sensors_.dt_s = kDt;
    sensors_.joint_position_rad = engine_.stand_pose_rad();
  }
  PreviewWalkEngine& engine() { return engine_; }
  // Leans the measured legs' ankles by `ankle_rad` more (both), as a push would.
  walk::WalkOutput cycle(double ankle_rad = 0.0) {
    const walk::WalkOutput out = engine_.step(sensors_, nullptr);
    sensors_.joint_position_rad = out.position_rad;
    sensors_.joint_position_rad[robot::index(robot::Joint::kLAnklePitch)] += ankle_rad;
    sensors_.joint_position_rad[robot::index(robot::Joint::kRAnklePitch)] += ankle_rad;
    sensors_.fsr_kg.fill(0.0);
    if (out.support == SupportFoot::kLeft)
      press(out.zmp.left_foot, true, out.zmp.model_m, engine_.parameters(), sensors_.fsr_kg);
    if (out.support == SupportFoot::kRight)
      press(out.zmp.right_foot, false, out.zmp.model_m, engine_.parameters(), sensors_.fsr_kg);
    return out;
  }
  walk::WalkOutput run(double seconds) {
    walk::WalkOutput out;
    for (long i = 0; i < std::lround(seconds / kDt); ++i) out = cycle();
    return out;
  }

 private:
  kinematics::NaoModel model_;
  PreviewWalkEngine engine_;
  walk::WalkSensors sensors_;
};

TEST(PreviewWalkObserver, TheEstimateStaysOnTheCommandedCoMOfAnIdealRobot) {
  Rig rig(ideal_robot_parameters());
  rig.run(1.2);
  rig.engine().request(walking(0.25));
  double max_error_m = 0.0;
  for (int i = 0; i < 400; ++i) {
    const walk::WalkOutput out = rig.cycle();
    const Eigen::Vector2d e(out.zmp.observed_com_m[0] - out.zmp.com_m[0],
                            out.zmp.observed_com_m[1] - out.zmp.com_m[1]);
    // The estimate is of now, the commanded CoM of the next cycle: at most a cycle's motion apart.
    if (i > 100) max_error_m = std::max(max_error_m, e.norm());
    const Eigen::Vector2d k(out.zmp.kinematic_com_m[0] - out.zmp.observed_com_m[0],
                            out.zmp.kinematic_com_m[1] - out.zmp.observed_com_m[1]);
    if (i > 100) {
      EXPECT_LT(k.norm(), 0.004) << "cycle " << i;
    }
  }
  EXPECT_LT(max_error_m, 0.005);
  EXPECT_GT(max_error_m, 0.0);
}

TEST(PreviewWalkObserver, FedBackInFullTheIdealRobotWalksAsPlanned) {
  PreviewWalkParameters p = ideal_robot_parameters();
  p.observer.feedback = 1.0;
  Rig rig(p);
  rig.run(1.2);
  rig.engine().request(walking(0.25));
  walk::WalkOutput out = rig.run(3.0);
  const double x0 = out.odometry.x_m;
  double error_sq = 0;
  for (int i = 0; i < 300; ++i) {
    out = rig.cycle();
    const double ex = out.zmp.model_m[0] - out.zmp.reference_m[0];
    const double ey = out.zmp.model_m[1] - out.zmp.reference_m[1];
    error_sq += ex * ex + ey * ey;
  }
  EXPECT_NEAR((out.odometry.x_m - x0) / 3.0, 0.25, 0.015);
  EXPECT_LT(std::sqrt(error_sq / 300), 0.015);
}

// The feet's ground places over 1.5 s of a walk whose measured legs lean forward from its start.
struct Landings {
  std::vector<std::array<double, 2>> left, right;
  std::vector<std::uint64_t> capture_steps;  // landings moved so far
};

Landings walk_with_push(double max_shift_m, bool push) {
  PreviewWalkParameters p = ideal_robot_parameters();
  p.max_step_shift_m = max_shift_m;
  Rig rig(p);
  rig.run(1.2);
  rig.engine().request(walking(0.15));
  rig.run(2.0);
  Landings l;
  const double rate_rad_s = -0.5 / p.com_height_m;  // negative ankle pitch leans the body forward
  double ankle = 0.0;
  for (int i = 0; i < 150; ++i) {
    if (push && i < 20) ankle += rate_rad_s * kDt;
    const walk::WalkOutput out = rig.cycle(ankle);
    l.left.push_back({out.zmp.left_foot[0], out.zmp.left_foot[1]});
    l.right.push_back({out.zmp.right_foot[0], out.zmp.right_foot[1]});
    l.capture_steps.push_back(out.zmp.capture_steps);
  }
  return l;
}

// Over the cycles of `a` before its second moved landing (the tilt stays: each support moves another).
double largest_forward_move_m(const Landings& a, const Landings& b) {
  double most = 0.0;
  for (std::size_t i = 0; i < a.left.size() && a.capture_steps[i] < 2; ++i) {
    most = std::max({most, a.left[i][0] - b.left[i][0], a.right[i][0] - b.right[i][0]});
  }
  return most;
}

double largest_move_m(const Landings& a, const Landings& b) {
  double most = 0.0;
  for (std::size_t i = 0; i < a.left.size() && a.capture_steps[i] < 2; ++i) {
    most = std::max({most, std::hypot(a.left[i][0] - b.left[i][0], a.left[i][1] - b.left[i][1]),
                     std::hypot(a.right[i][0] - b.right[i][0], a.right[i][1] - b.right[i][1])});
  }
  return most;
}

TEST(PreviewWalkObserver, APushMovesTheNextLandingTowardsTheCapturePointWithinTheLimit) {
  const double shift_m = 0.05;
  const Landings pushed = walk_with_push(shift_m, true);
  const Landings fixed = walk_with_push(0.0, true);
  ASSERT_GE(pushed.capture_steps.back(), 1u);
  EXPECT_EQ(fixed.capture_steps.back(), 0u);
  const double forward_m = largest_forward_move_m(pushed, fixed);
  EXPECT_GT(forward_m, 0.01);
  EXPECT_LE(largest_move_m(pushed, fixed), shift_m + 1e-9);
}

TEST(PreviewWalkObserver, TheUndisturbedWalksLandingsAreNotMoved) {
  const Landings on = walk_with_push(0.05, false);
  EXPECT_EQ(on.capture_steps.back(), 0u);
  EXPECT_LT(largest_move_m(on, walk_with_push(0.0, false)), 1e-9);
}

}  // namespace
}  // namespace naoloop::preview_walk
