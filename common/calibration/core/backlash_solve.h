// Offsets and joint backlash estimated together (the model of backlash.h).
//
// calibrate_with_backlash() runs calibrate(); when the samples hold both approach directions it
// refines the result by generalised least squares over two parameter blocks, the kNumParams
// calibration parameters x and the 13 half-widths b:
//   per sample i  r_i = W_i * [corner, loop, inertial residuals at p_i(x, b)],
//                 p_i = x with p_i[j] = x[j] - side_ij * b_j         (the sample's effective offsets)
// with the residual functors of calibrate() (exact derivatives; d r / d b_j = -side_ij d r / d x_j)
// and W_i the joint-reading whitening of calibrate() taken at p_i. Corners calibrate() found beyond
// settings.outlier_sigmas stay out. Joints whose side does not vary over the samples keep b = 0
// (observable_backlash()). The covariance of (x, b) is dense SVD at the solution, scaled by
// max(1, sqrt(reduced chi^2)) as calibrate() does.
// The result then carries the offsets of the working stance's backlash state
//   x_pub[j] = x[j] - side_j(working) * b_j,   C_pub = A C A^T,  A = [I, -diag(side(working))]
// (task figures and verdict from C_pub), the play per joint with its standard deviation
// (result.backlash), how far the top camera's ground projection moves when every joint is in the
// opposite state, and a verdict reason per joint above the wear threshold.
#pragma once

#include "calibration/core/backlash.h"
#include "calibration/core/calibrator.h"

namespace naoloop::calibration {

CalibrationResult calibrate_with_backlash(const CalibrationSetup& setup, const SampleSet& samples,
                                          const CalibrationSettings& settings,
                                          const BacklashSettings& backlash_settings);

// The refinement alone, on a result of calibrate() for `samples` (unchanged when the samples hold
// one approach direction only, or when the result did not converge: a note says why).
void refine_with_backlash(const CalibrationSetup& setup, const SampleSet& samples,
                          const CalibrationSettings& settings, const BacklashSettings& backlash_settings,
                          CalibrationResult& result);

}  // namespace naoloop::calibration
