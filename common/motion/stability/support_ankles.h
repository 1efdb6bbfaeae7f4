// Which ankles a support-foot feedback goes to, as the UNSW walk does it: the support foot's ankle
// while walking or kicking, both ankles when standing (or when the engine reports double support).
#pragma once

#include "motion/stability/balance_controller.h"

namespace naoloop::stability {

struct AnkleSelection {
  bool left = false;
  bool right = false;
};

inline AnkleSelection support_ankles(MotionMode mode, SupportFoot support) {
  if (mode == MotionMode::kStand || support == SupportFoot::kBoth) return {true, true};
  return {support == SupportFoot::kLeft, support == SupportFoot::kRight};
}

inline double crop(double value, double low, double high) {
  return value < low ? low : (value > high ? high : value);
}

}  // namespace naoloop::stability
