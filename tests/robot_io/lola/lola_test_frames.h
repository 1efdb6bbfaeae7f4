// A NAO V6 sensor frame written by hand: the 13 keys in the robot's order with distinct values.
#pragma once

#include <functional>
#include <string>

#include "hand_msgpack.h"

namespace naoloop::lola::test {

// `replace(key, out)` may write its own value for a key (returning true); with `drop`, a key it
// returns true for is left out (with its name) and the map is one key shorter.
inline HandMsgpack robot_sensor_frame(
    const std::function<bool(const std::string&, HandMsgpack&)>& replace = {}, bool drop = false) {
  const std::vector<std::string> keys = {"RobotConfig", "Accelerometer", "Angles",   "Battery", "Current",
                                         "FSR",         "Gyroscope",     "Position", "Sonar",   "Stiffness",
                                         "Temperature", "Touch",         "Status"};
  HandMsgpack h;
  std::size_t count = keys.size();
  if (drop && replace) {
    HandMsgpack scratch;
    for (const auto& k : keys) count -= replace(k, scratch) ? 1 : 0;
  }
  h.map(count);
  for (const auto& key : keys) {
    HandMsgpack value;
    if (replace && replace(key, value)) {
      if (drop) continue;
      h.str(key);
      for (auto b : value.bytes()) h.byte(b);
      continue;
    }
    h.str(key);
    if (key == "RobotConfig") {
      h.array(4).str("P0000074A07S94700017").str("6.0.0").str("P0000073A07S92900126").str("6.0.0");
    } else if (key == "Accelerometer") {
      h.floats({0.25f, -0.5f, -9.75f});
    } else if (key == "Angles") {
      h.floats({0.03125f, -0.0625f});
    } else if (key == "Battery") {
      h.floats({0.75f, 3.0f, -1.5f, 31.0f});
    } else if (key == "Current") {
      h.floats(ramp(25, 1.0f, 0.25f));
    } else if (key == "FSR") {
      h.floats(ramp(8, 0.5f, 0.25f));
    } else if (key == "Gyroscope") {
      h.floats({0.125f, 0.25f, -0.375f});
    } else if (key == "Position") {
      h.floats(ramp(25, -2.0f, 0.125f));
    } else if (key == "Sonar") {
      h.floats({1.25f, 2.5f});
    } else if (key == "Stiffness") {
      h.floats(ramp(25, 0.0f, 0.03125f));
    } else if (key == "Temperature") {
      h.floats(ramp(25, 30.0f, 0.5f));
    } else if (key == "Touch") {
      std::vector<float> touch(14, 0.0f);
      touch[0] = touch[13] = 1.0f;
      h.floats(touch);
    } else if (key == "Status") {
      std::vector<float> status(25);
      for (int k = 0; k < 25; ++k) status[k] = static_cast<float>(k % 3);
      h.floats(status);
    }
  }
  return h;
}

}  // namespace naoloop::lola::test
