// The push a command line asks for: direction to world-frame force, impulse = force x duration.
#include <gtest/gtest.h>

#include "motion/stability_control/push_sender.h"
#include "platform/util/input_error.h"

namespace naoloop::stability_control {
namespace {

TEST(PushCommand, EachDirectionPushesFromThatSideWithTheImpulseAsked) {
  struct Case {
    const char* name;
    std::array<double, 3> unit;
  };
  // Front: a push from the front, i.e. a force towards -x (world frame, x along the initial heading).
  for (const Case& c : {Case{"front", {-1, 0, 0}}, Case{"back", {1, 0, 0}}, Case{"left", {0, -1, 0}},
                        Case{"right", {0, 1, 0}}}) {
    PushSpec spec;
    spec.robot = "nao-2";
    spec.impulse_ns = 12.0;
    spec.duration_s = 0.05;
    spec.direction = parse_push_direction(c.name, "--direction");
    spec.start_cycle = 300;
    const msg::PushCommand m = make_push_command(spec);
    for (int k = 0; k < 3; ++k)
      EXPECT_DOUBLE_EQ(m.force_n()[k], c.unit[k] * 240.0) << c.name << " axis " << k;
    EXPECT_DOUBLE_EQ(m.duration_s(), 0.05);
    EXPECT_EQ(m.start_cycle(), 300u);
    EXPECT_EQ(m.body(), "torso");
    EXPECT_EQ(m.robot_id(), "nao-2");
    EXPECT_STREQ(push_direction_name(spec.direction), c.name);
  }
}

TEST(PushCommand, BadValuesNameTheirFlag) {
  EXPECT_THROW(parse_push_direction("up", "--direction"), util::InputError);
  try {
    parse_push_direction("up", "--push-direction");
    FAIL();
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--push-direction"), std::string::npos);
  }
  PushSpec spec;
  spec.robot = "nao-1";
  for (double impulse : {0.0, -1.0, 500.0}) {
    spec.impulse_ns = impulse;
    try {
      make_push_command(spec);
      FAIL() << impulse;
    } catch (const util::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--impulse-ns"), std::string::npos) << e.what();
    }
  }
  spec.impulse_ns = 5.0;
  spec.duration_s = 0.0;
  EXPECT_THROW(make_push_command(spec), util::InputError);
}

}  // namespace
}  // namespace naoloop::stability_control
