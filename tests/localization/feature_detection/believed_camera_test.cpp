// Which foot carries the robot, and the sensor samples an image is placed with.
#include "localization/feature_detection/believed_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/feature_detection/stamped_history.h"

namespace naoloop::feature_detection {
namespace {

msg::FootPressure feet(double left_kg, double right_kg) {
  msg::FootPressure m;
  m.left_total_kg(left_kg);
  m.right_total_kg(right_kg);
  return m;
}

TEST(BelievedCamera, TheFootWithMoreWeightCarriesTheRobot) {
  EXPECT_EQ(support_leg(feet(3.5, 1.0)), kinematics::Leg::kLeft);
  EXPECT_EQ(support_leg(feet(0.2, 4.0)), kinematics::Leg::kRight);
  EXPECT_FALSE(support_leg(feet(0.1, 0.2)).has_value());  // lifted
  EXPECT_FALSE(support_leg(feet(NAN, 2.0)).has_value());
}

TEST(StampedHistory, AnImageGetsTheSampleNearestItsExposure) {
  StampedHistory<int> h(3);
  EXPECT_FALSE(h.nearest(5).has_value());
  h.add(10, 1);
  h.add(20, 2);
  h.add(30, 3);
  EXPECT_EQ(h.nearest(12), 1);
  EXPECT_EQ(h.nearest(25), 3);  // a tie: the newer
  EXPECT_EQ(h.nearest(100), 3);
  h.add(40, 4);  // the oldest goes
  EXPECT_EQ(h.nearest(0), 2);
  h.add(5, 9);  // a clock that went back starts again
  EXPECT_EQ(h.nearest(40), 9);
}

}  // namespace
}  // namespace naoloop::feature_detection
