// The preview walk is portable: the long-legged biped of config/robots/long_legs (the NAO's URDF with
// thighs and shins 1.2x, every link 1.5x heavier, its own preview_walk.yaml) walks forward 10 s on
// the physics without falling, after a change of configuration only; its speed over the ground is
// printed. The engine's figures of it come from its URDF (leg lengths, hip width, joint limits) and
// its walk configuration (heights, sole, FSRs); the physics' from its URDF and mass table.
#include <gtest/gtest.h>

#include <cstdio>

#include "motion/stability_experiments/experiments.h"
#include "platform/util/config_dir.h"

namespace naoloop::stability_experiments {
namespace {

TEST(RobotModel, TheLongLeggedBipedWalksForwardTenSecondsWithoutFalling) {
  RunSettings settings;
  settings.engine = "preview";
  settings.urdf_path = util::config_path("robots/long_legs/nao.urdf");
  settings.masses_path = util::config_path("robots/long_legs/nao_masses.yaml");
  settings.engines.preview =
      preview_walk::load_preview_walk_parameters(util::config_path("robots/long_legs/preview_walk.yaml"));
  ExperimentPlan plan;
  plan.speed_seconds = 10.0;
  const RunMetrics m = run_scenario(forward_walk(plan, 0.25), named_controller("ours"), settings);
  EXPECT_FALSE(m.fell) << "fell at " << m.fell_at_s << " s";
  std::printf("long-legged biped: %.3f m in 10 s at 0.25 m/s commanded: %.3f m/s over the ground\n",
              m.distance_m, m.distance_m / plan.speed_seconds);
  EXPECT_GT(m.distance_m / plan.speed_seconds, 0.1);
  // The same walk on the NAO's model, for scale: the long legs' robot is another one.
  RunSettings nao = settings;
  nao.urdf_path.clear();
  nao.masses_path.clear();
  nao.engines.preview = preview_walk::load_preview_walk_parameters();
  const RunMetrics n = run_scenario(forward_walk(plan, 0.25), named_controller("ours"), nao);
  std::printf("NAO: %.3f m/s over the ground\n", n.distance_m / plan.speed_seconds);
  EXPECT_NE(m.distance_m, n.distance_m);
}

}  // namespace
}  // namespace naoloop::stability_experiments
