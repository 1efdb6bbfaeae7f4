// The ZMP reference of a footstep plan (zmp_reference.h) and the CoM that follows it on both axes
// (com_preview.h): a forward walk of eight steps keeps the model's ZMP on the support foot and
// ends with the CoM at rest between the feet.
#include "motion/preview_walk/com_preview.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace naoloop::preview_walk {
namespace {

constexpr double kStepS = 0.4;
constexpr double kStepLengthM = 0.06;
constexpr double kFootYM = 0.05;

// Eight steps forward from a stand; right foot first; the walk starts at 1 s.
FootstepPlan forward_walk(int steps = 8) {
  FootstepPlan plan;
  for (int i = 0; i < steps; ++i) {
    const double side = i % 2 == 0 ? -kFootYM : kFootYM;
    plan.supports.push_back({Eigen::Vector2d(kStepLengthM * i, side), 1.0 + kStepS * i});
  }
  plan.end_s = plan.supports.back().start_s + kStepS;
  plan.end_m = Eigen::Vector2d(kStepLengthM * (steps - 1), 0.0);
  return plan;
}

TEST(ZmpReference, TheZmpRestsOnTheSupportFootAndCrossesInTheDoubleSupport) {
  const ZmpReference ref(forward_walk());
  EXPECT_TRUE(ref.at(0.5).isApprox(Eigen::Vector2d(0.0, 0.0)));       // standing
  EXPECT_NEAR(ref.at(1.0 - 0.04).y(), -kFootYM / 2.0, 1e-12);         // half way to the right foot
  EXPECT_TRUE(ref.at(1.2).isApprox(Eigen::Vector2d(0.0, -kFootYM)));  // on it
  EXPECT_EQ(ref.support_at(1.2), 0);
  EXPECT_FALSE(ref.double_support_at(1.2));
  EXPECT_TRUE(ref.double_support_at(1.4 - 0.04));
  const Eigen::Vector2d crossing = ref.at(1.4 - 0.04);  // half way to the left foot
  EXPECT_NEAR(crossing.x(), kStepLengthM / 2.0, 1e-12);
  EXPECT_NEAR(crossing.y(), 0.0, 1e-12);
  EXPECT_EQ(ref.support_at(1.5), 1);
  EXPECT_EQ(ref.support_at(10.0), -1);
  EXPECT_TRUE(ref.at(10.0).isApprox(Eigen::Vector2d(kStepLengthM * 7, 0.0)));  // between the feet again
}

TEST(ZmpReference, ABadPlanIsRefusedNamingWhatIsWrong) {
  const auto refusal = [](FootstepPlan plan) -> std::string {
    try {
      ZmpReference ref(std::move(plan));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  FootstepPlan plan = forward_walk();
  plan.supports[3].start_s = plan.supports[2].start_s;
  EXPECT_NE(refusal(plan).find("support 3 starts less than one double support"), std::string::npos);
  plan = forward_walk();
  plan.supports[2].foot_m.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(plan).find("support 2's foot_m"), std::string::npos);
  plan = forward_walk();
  plan.end_s = plan.supports.back().start_s;
  EXPECT_NE(refusal(plan).find("end_s"), std::string::npos);
  plan = forward_walk();
  plan.double_support_s = 0.0;
  EXPECT_NE(refusal(plan).find("double_support_s"), std::string::npos);
}

TEST(ComPreview, AForwardWalkKeepsTheZmpOnTheSupportFootAndEndsAtRest) {
  const PreviewSettings settings;
  ComPreview walk(settings, ZmpReference(forward_walk()), Eigen::Vector2d::Zero());
  int single_support = 0;
  int on_the_foot = 0;
  double com_at_first_step_m = 0.0;
  double com_at_last_step_m = 0.0;
  while (walk.time_s() < 7.0) {
    const int support = walk.reference().support_at(walk.time_s());
    if (support >= 0 && !walk.reference().double_support_at(walk.time_s())) {
      ++single_support;
      const Eigen::Vector2d foot = walk.reference().at(walk.time_s());
      if ((walk.zmp_m() - foot).cwiseAbs().maxCoeff() <= 0.010) ++on_the_foot;
    }
    // Steady walking: from the third support's start to the seventh's (1.8 s to 3.4 s).
    if (walk.time_s() < 1.8) com_at_first_step_m = walk.com_m().x();
    if (walk.time_s() < 3.4) com_at_last_step_m = walk.com_m().x();
    walk.step();
  }
  ASSERT_GT(single_support, 200);
  EXPECT_GE(static_cast<double>(on_the_foot) / single_support, 0.99)
      << on_the_foot << " of " << single_support;
  const double mean_speed_mps = (com_at_last_step_m - com_at_first_step_m) / 1.6;
  EXPECT_NEAR(mean_speed_mps, kStepLengthM / kStepS, 0.05 * kStepLengthM / kStepS);
  EXPECT_NEAR(walk.com_m().x(), kStepLengthM * 7, 0.005);
  EXPECT_NEAR(walk.com_m().y(), 0.0, 0.005);
  EXPECT_LT(walk.com_velocity_mps().norm(), 0.001);
  std::cout << "ZMP within 10 mm of the support foot in " << on_the_foot << " of " << single_support
            << " single-support cycles; CoM speed " << mean_speed_mps << " m/s\n";
}

}  // namespace
}  // namespace naoloop::preview_walk
