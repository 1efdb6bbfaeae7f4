// The marker detector: finds a checkerboard's inner corners in one image, with sub-pixel accuracy,
// each with its corner id.
//
// REQUIRES  an 8-bit image (BGR or grey) and the pattern size (inner corners: cols per row, rows);
//           optionally the board's two square colours.
// PROVIDES  found / not found, the corners in corner-id order, a quality figure in [0, 1] and, when
//           not found, the reason.
//
// Steps:
//   1. Projections. With board colours and a colour image, the image is first projected on the BGR
//      direction colour_a - colour_b: for orange / blue this separates the squares about 3.5 times
//      better than luminance, and the green carpet falls between them. Luminance is tried next (grey
//      images, black / white boards, strong colour casts).
//   2. Candidates: saddle points of the smoothed projection (negative Hessian determinant), each
//      checked on a circle around it to be an X-junction: four light / dark arcs, opposite arcs
//      alike, the crossings giving its two edge lines. A board's border (square against carpet or
//      paper) does not pass: there the opposite sectors differ. Images wider than 800 px are
//      searched at half resolution.
//   3. Lattice: from a seed candidate, neighbours are followed along the edge lines into a grid
//      (predicting each step from the last). The grid must be complete and exactly the pattern size,
//      and only one such board may be in view; one step beyond each side there must be no
//      X-junction (else the board is bigger than the pattern: ambiguous), and the board must not run
//      out of the image there. The squares must alternate light / dark.
//   4. Refinement: each corner is fitted at full resolution with the X-junction model of
//      corner_refine.h (accurate to a few hundredths of a pixel). The image is blurred a little first
//      (refine_blur_px): a symmetric blur keeps the corner where it is, and it makes sharp edges
//      (narrower than a pixel, as at 320x240) smooth enough for the model at any sub-pixel phase.
//   5. Checks: a corner whose window the model cannot follow in some sector (an occluder, the image
//      border, clutter), judged against the board's own median misfit, or whose contrast is well below
//      the others', rejects the whole board; so does a grid far from a homography of the ideal grid.
//
// Corner ids: row by row, as in config/markers/default_board.yaml. Of the lattice's orientations
// that keep the board's handedness (a real board is never seen mirrored):
//   - with board colours, the square diagonally inside corner 0 must have colour_a (the far-left
//     square's colour); on the 4x4 board this removes the quarter turns;
//   - without colours, for a pattern whose half turn swaps the square colours (cols + rows odd, e.g.
//     9x6), that square must be the darker one, so the order is the same in every image of the board
//     whatever its rotation;
//   - of what remains, the detector takes the orientation whose rows run most nearly left to right
//     and top to bottom in the image: row 0 is the top row, column 0 its left end. The robot always
//     sees the board from its feet side, so the far row is the top one. For the default board this
//     holds up to about +-85 deg of image roll. A square pattern without colours relies on image-up
//     alone (+-45 deg); where two orientations score within orientation_margin the board is reported
//     as not found rather than risk a wrong order.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/vision/board.h"
#include "calibration/vision/corner_refine.h"

namespace naoloop::vision {

struct BoardColours {
  Rgb a;  // the square diagonally inside corner 0
  Rgb b;
};

struct DetectorSettings {
  std::optional<BoardColours> colours;  // unset: luminance only, ordered by image-up alone
  bool try_luminance = true;            // also try luminance when the colour projection fails
  double min_contrast = 12.0;           // smallest light-dark difference of a corner (projection units)
  double min_snr = 6.0;                 // corner contrast / image noise sigma, at least
  // A corner's model misfit (its worst window sector, per unit of corner contrast) may reach
  // misfit_ratio times the board's median misfit, at least max_misfit, at most max_misfit_cap, plus
  // max_misfit_noise noise sigmas.
  double max_misfit = 0.045;
  double misfit_ratio = 3.0;
  double max_misfit_cap = 0.15;
  double max_misfit_noise = 2.5;
  double min_contrast_ratio = 0.6;  // each corner's contrast against the board's median
  double max_grid_error = 0.12;     // RMS distance to the best-fitting homography grid / spacing
  double orientation_margin = 0.2;  // needed lead of the chosen orientation (see detector.cpp)
  double refine_blur_px = 0.8;      // Gaussian blur before the corner fit (see below)
  int max_candidates = 400;
  int max_seeds = 60;

  void validate() const;  // throws std::invalid_argument
};

// Settings for a board file: its colours, defaults otherwise.
DetectorSettings detector_settings_for(const Checkerboard& board);

// Reads detector settings (format of config/vision/detector.yaml) over `base`.
DetectorSettings load_detector_settings(const std::string& path, DetectorSettings base = {});
std::string default_detector_settings_path();

struct Detection {
  bool found = false;
  std::vector<cv::Point2d> corners;  // corner-id order when found, empty otherwise
  double quality = 0.0;              // 0..1: the weakest corner's fit and signal-to-noise
  std::string reason;                // why not found
  std::string projection;            // which projection found it: "colour" or "luminance"
  std::vector<XCornerFit> fits;      // per corner, corner-id order (when found)
  double noise_sigma = 0.0;          // estimated image noise in the projection used
};

class MarkerDetector {
 public:
  explicit MarkerDetector(PatternSize pattern, DetectorSettings settings = {});

  const PatternSize& pattern() const { return pattern_; }
  const DetectorSettings& settings() const { return settings_; }

  // image: CV_8UC3 (BGR) or CV_8UC1. Throws std::invalid_argument for anything else or an image too
  // small to hold the pattern.
  Detection detect(const cv::Mat& image) const;

 private:
  PatternSize pattern_;
  DetectorSettings settings_;
};

}  // namespace naoloop::vision
