// The judge's figures on runs made by hand.
#include "localization/localization_bench/localization_metrics.h"

#include <gtest/gtest.h>

namespace naoloop::localization_bench {
namespace {

FrameRecord frame(double t_s, field::FieldPose truth, field::FieldPose estimate, bool kidnapped = false) {
  FrameRecord r;
  r.t_s = t_s;
  r.truth = truth;
  r.estimate = estimate;
  r.kidnapped = kidnapped;
  r.covariance = Eigen::Vector3d(0.01 * 0.01, 0.01 * 0.01, 0.01 * 0.01).asDiagonal();
  return r;
}

TEST(LocalizationMetrics, NearestRankQuantiles) {
  EXPECT_DOUBLE_EQ(nearest_rank({5, 1, 4, 2, 3}, 0.5), 3);
  EXPECT_DOUBLE_EQ(nearest_rank({5, 1, 4, 2, 3}, 0.95), 5);
  EXPECT_DOUBLE_EQ(nearest_rank({}, 0.5), 0);
}

TEST(LocalizationMetrics, TrackingFiguresAndNees) {
  RunFrames run;
  for (int i = 0; i < 100; ++i) run.push_back(frame(0.1 * i, {0, 0, 0}, {0.01, 0.0, 0.0}));
  const TrackingFigures t = tracking_figures({&run}, 0.0);
  EXPECT_NEAR(t.position_rmse_m, 0.01, 1e-12);
  EXPECT_NEAR(t.position_p95_m, 0.01, 1e-12);
  EXPECT_NEAR(t.heading_rmse_deg, 0.0, 1e-12);
  EXPECT_NEAR(t.nees, 1.0, 1e-6);  // one sigma off in one axis
  EXPECT_EQ(t.frames, 100);
  EXPECT_EQ(tracking_figures({&run}, 5.0).frames, 50);
}

TEST(LocalizationMetrics, AKidnapCountsUntilTheEstimateIsBackForASecond) {
  RunFrames run;
  const field::FieldPose before{0, 0, 0}, after{2, 0, 0};
  for (int i = 0; i < 10; ++i) run.push_back(frame(0.1 * i, before, before));
  run.push_back(frame(1.0, after, before, true));
  for (int i = 11; i < 30; ++i) run.push_back(frame(0.1 * i, after, before));  // lost until 3 s
  run.push_back(frame(3.0, after, after));                                     // back once ...
  run.push_back(frame(3.1, after, before));                                    // ... not for long
  for (int i = 32; i < 60; ++i) run.push_back(frame(0.1 * i, after, after));   // back from 3.2 s
  const KidnapFigures k = kidnap_figures({&run}, {&run});
  EXPECT_EQ(k.kidnaps, 1);
  EXPECT_EQ(k.recovered, 1);
  EXPECT_NEAR(k.recovery_median_s, 2.2, 1e-9);
  // The jumps back and forth at 3.0 s and 3.1 s: only the one that lands far from the truth is false.
  EXPECT_EQ(k.false_jumps, 1);
}

TEST(LocalizationMetrics, AnEstimateOnTheMirrorImageIsOnTheWrongSide) {
  RunFrames run;
  const field::FieldPose truth{-2, 1, 0.3};
  for (int i = 0; i < 10; ++i) run.push_back(frame(0.1 * i, truth, i < 3 ? truth.mirrored() : truth));
  EXPECT_NEAR(side_correct_share({&run}, 0.0), 0.7, 1e-12);
}

}  // namespace
}  // namespace naoloop::localization_bench
