// Camera views of the board as a NAO sees it while calibrating, for tests, benchmarks and simulation.
//
// A view is given as a camera placement in the feet frame (position, heading, depression, roll
// about the optical axis) and turned into a BoardPose. The sampler draws placements like the
// calibration poses of the MRL procedure: camera 0.45-0.50 m above the ground, board centre 0.5-0.7 m
// ahead, roll from torso roll within +-25 deg, heading and depression spread by head yaw / pitch and
// torso pitch around the direction of the board, and keeps only views that show every inner corner.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <random>

#include "calibration/vision/board.h"
#include "calibration/vision/camera_model.h"

namespace naoloop::vision {

struct CameraPlacement {
  cv::Point3d position_m{0.0, 0.0, 0.48};  // camera centre in the feet frame
  double yaw_rad = 0.0;                    // heading about z; 0 looks along +x
  double pitch_rad = 0.0;                  // depression below the horizon; positive looks down
  double roll_rad = 0.0;                   // about the optical axis; positive turns the image content
                                           // counter-clockwise (the camera's right side goes down)
};

BoardPose pose_from_placement(const CameraPlacement& placement);

// A placement looking from `position_m` straight at `target_m` (feet frame), rolled by `roll_rad`.
CameraPlacement look_at(const cv::Point3d& position_m, const cv::Point3d& target_m, double roll_rad);

struct ViewRanges {
  double height_min_m = 0.45, height_max_m = 0.50;
  double distance_min_m = 0.50, distance_max_m = 0.70;  // board centre ahead of the camera (along x)
  double lateral_max_m = 0.05;                          // camera sideways offset
  double yaw_spread_rad = 0.35;                         // heading off the board direction, +-
  double pitch_spread_rad = 0.21;                       // depression off the board direction, +-
  double roll_max_rad = 0.44;                           // +-25 deg
  double margin_fraction = 0.03;                        // points at least this share of the width inside
  bool full_board = true;  // the whole board in view (its outer corners too), not only the inner corners
};

// Draws placements until every inner corner (with full_board: every corner of every square) projects
// inside the image with the margin (at most 1000 tries); nullopt if none did.
std::optional<BoardPose> sample_calibration_view(std::mt19937_64& rng, const Checkerboard& board,
                                                 const CameraIntrinsics& camera,
                                                 const ViewRanges& ranges = {},
                                                 CameraPlacement* placement = nullptr);

}  // namespace naoloop::vision
