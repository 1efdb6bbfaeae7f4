// KLD-sampling's bound: Fox's formula by hand, growing with the occupied bins.
#include "localization/amcl/kld_sampling.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::amcl {
namespace {

TEST(KldSampling, TheBoundIsFoxsFormula) {
  // k = 100, epsilon 0.05, z 2.33: 99 / 0.1 * (1 - 2/891 + sqrt(2/891) 2.33)^3.
  const double a = 2.0 / 891.0;
  const double expected = 990.0 * std::pow(1 - a + std::sqrt(a) * 2.33, 3);
  EXPECT_NEAR(kld_particle_bound(100, 0.05, 2.33), expected, 1e-9);
  EXPECT_NEAR(expected, 1347.3, 0.5);
  EXPECT_DOUBLE_EQ(kld_particle_bound(1, 0.05, 2.33), 1.0);
}

TEST(KldSampling, MoreBinsNeedMoreParticles) {
  double previous = 0.0;
  for (int k = 2; k < 500; k += 7) {
    const double n = kld_particle_bound(k, 0.05, 2.33);
    EXPECT_GT(n, previous);
    previous = n;
  }
  EXPECT_GT(kld_particle_bound(50, 0.02, 2.33), kld_particle_bound(50, 0.05, 2.33));
}

TEST(KldSampling, NearbyPosesShareABinAndDistantOnesDoNot) {
  EXPECT_EQ(kld_bin({1.01, 2.01, 0.01}, 0.2, 0.17), kld_bin({1.05, 2.05, 0.05}, 0.2, 0.17));
  EXPECT_NE(kld_bin({1.01, 2.01, 0.01}, 0.2, 0.17), kld_bin({1.31, 2.01, 0.01}, 0.2, 0.17));
  EXPECT_NE(kld_bin({1.01, 2.01, 0.01}, 0.2, 0.17), kld_bin({1.01, -2.01, 0.01}, 0.2, 0.17));
  EXPECT_NE(kld_bin({1.01, 2.01, 0.01}, 0.2, 0.17), kld_bin({1.01, 2.01, 1.01}, 0.2, 0.17));
}

}  // namespace
}  // namespace naoloop::amcl
