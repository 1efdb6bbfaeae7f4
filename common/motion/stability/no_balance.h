// The "none" controller: no feedback, every offset 0 (the open-loop gait as it is).
#pragma once

#include "motion/stability/balance_controller.h"

namespace naoloop::stability {

class NoBalance final : public BalanceController {
 public:
  std::string name() const override { return "none"; }
  BalanceAdjustment update(const BalanceInput&) override { return {}; }
  void reset() override {}
};

}  // namespace naoloop::stability
