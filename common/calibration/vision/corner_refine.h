// Sub-pixel position of one checkerboard corner by fitting a model of a blurred X-junction.
//
// Model, with d = p - c for a pixel centre p and the corner c:
//   I(p) = m + g . d + A * erf(n1 . d / s1) * erf(n2 . d / s2)
// n1, n2 are the unit normals of the two edge lines through the corner (angles phi1, phi2 of the line
// directions), s1, s2 their blur widths, m the mean, g a linear illumination gradient and A half the
// light-dark difference. Both the model and a symmetric window are point-symmetric about c, and so is
// any image of two straight edges crossing (whatever the perspective skew, lens blur, pixel area or
// gamma); the fitted c is therefore unbiased even where the erf product is not the exact profile.
// The fit is Levenberg-Marquardt with analytic derivatives over a disc window (flat, tapered at the
// rim), re-centred on the estimate until it stops moving.
#pragma once

#include <opencv2/core.hpp>

namespace naoloop::vision {

struct XCornerFit {
  bool ok = false;
  cv::Point2d position_px;  // refined corner, OpenCV pixel convention
  double phi1_rad = 0.0;    // edge line directions
  double phi2_rad = 0.0;
  double blur1_px = 0.0;  // s1, s2
  double blur2_px = 0.0;
  double contrast = 0.0;        // 2 |A|, in the image's units
  double residual_rms = 0.0;    // weighted RMS misfit, image units
  double max_sector_rms = 0.0;  // the largest RMS misfit of eight angular sectors of the window
  int pixels = 0;               // pixels in the window
  int iterations = 0;
};

// image: single-channel CV_32F. `init` is the start position, phi1/phi2 the approximate edge-line
// directions, radius_px the window radius (the window must hold this corner's edges only).
// Returns ok = false when the window leaves the image, the fit diverges or moves far from `init`.
XCornerFit fit_x_corner(const cv::Mat& image, const cv::Point2d& init, double phi1_rad, double phi2_rad,
                        double radius_px);

}  // namespace naoloop::vision
