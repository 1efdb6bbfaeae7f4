// Which of a pose and its mirror image an injected particle takes (side_choice.h).
#include "localization/amcl/side_choice.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::amcl {
namespace {

using field::FieldPose;
using field::kPi;

void expect_pose(const FieldPose& a, const FieldPose& b) {
  EXPECT_NEAR(a.x_m, b.x_m, 1e-12);
  EXPECT_NEAR(a.y_m, b.y_m, 1e-12);
  EXPECT_NEAR(field::wrap_angle_rad(a.theta_rad - b.theta_rad), 0.0, 1e-12);
}

TEST(SideChoice, TheDistanceAddsTheHeadingInMetres) {
  const FieldPose reference{1.0, 2.0, 0.5};
  EXPECT_NEAR(side_distance2_m2({4.0, 6.0, 0.5}, reference, 1.0), 25.0, 1e-12);
  EXPECT_NEAR(side_distance2_m2({1.0, 2.0, 1.5}, reference, 2.0), 4.0, 1e-12);
  // Headings are compared across the wrap: 3.1 and -3.1 are 0.083 rad apart.
  EXPECT_NEAR(side_distance2_m2({0.0, 0.0, 3.1}, {0.0, 0.0, -3.1}, 1.0), std::pow(2 * kPi - 6.2, 2), 1e-12);
}

TEST(SideChoice, NearTheCentreMarkTheHeadingDecides) {
  // The estimate 0.3 m from the centre mark facing the opponent goal; a candidate 0.22 m from it
  // (its mirror image 0.41 m) is nearer in position, but turned round.
  const FieldPose estimate{0.3, 0.1, 0.0};
  const FieldPose candidate{0.1, 0.0, kPi - 0.1};
  expect_pose(nearer_of_pose_and_mirror(candidate, estimate, 1.0), candidate.mirrored());
  // By position alone the turned candidate would stay.
  expect_pose(nearer_of_pose_and_mirror(candidate, estimate, 0.0), candidate);
}

TEST(SideChoice, FarFromTheCentreMarkThePositionDecides) {
  // 3 m into our half: the mirror image lies 6 m away, which no heading outweighs at 1 m/rad.
  const FieldPose estimate{-3.0, 1.0, 0.0};
  const FieldPose candidate{-2.5, 1.5, kPi};  // carried and turned round on our half
  expect_pose(nearer_of_pose_and_mirror(candidate, estimate, 1.0), candidate);
  expect_pose(nearer_of_pose_and_mirror(candidate.mirrored(), estimate, 1.0), candidate);
}

}  // namespace
}  // namespace naoloop::amcl
