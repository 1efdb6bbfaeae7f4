#include "calibration/vision/view_sampler.h"

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace naoloop::vision {

BoardPose pose_from_placement(const CameraPlacement& pl) {
  const double cy = std::cos(pl.yaw_rad), sy = std::sin(pl.yaw_rad);
  const double cp = std::cos(pl.pitch_rad), sp = std::sin(pl.pitch_rad);
  const double cr = std::cos(pl.roll_rad), sr = std::sin(pl.roll_rad);
  const cv::Matx33d rz(cy, -sy, 0, sy, cy, 0, 0, 0, 1);
  const cv::Matx33d ry(cp, 0, sp, 0, 1, 0, -sp, 0, cp);  // turns +x down towards -z
  const cv::Matx33d rx(1, 0, 0, 0, cr, -sr, 0, sr, cr);  // about the viewing direction
  // Optical axes in the feet frame for a level camera looking along +x: x_opt = -y, y_opt = -z, z_opt = +x.
  const cv::Matx33d base(0, 0, 1, -1, 0, 0, 0, -1, 0);
  const cv::Matx33d feet_from_camera = rz * ry * rx * base;
  const cv::Matx33d camera_from_feet = feet_from_camera.t();
  BoardPose pose;
  cv::Rodrigues(camera_from_feet, pose.rvec);
  const cv::Vec3d c(pl.position_m.x, pl.position_m.y, pl.position_m.z);
  pose.tvec = -(camera_from_feet * c);
  return pose;
}

CameraPlacement look_at(const cv::Point3d& position_m, const cv::Point3d& target_m, double roll_rad) {
  const cv::Point3d d = target_m - position_m;
  CameraPlacement pl;
  pl.position_m = position_m;
  pl.yaw_rad = std::atan2(d.y, d.x);
  pl.pitch_rad = std::atan2(-d.z, std::hypot(d.x, d.y));
  pl.roll_rad = roll_rad;
  return pl;
}

std::optional<BoardPose> sample_calibration_view(std::mt19937_64& rng, const Checkerboard& board,
                                                 const CameraIntrinsics& camera, const ViewRanges& r,
                                                 CameraPlacement* placement) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const cv::Point3d centre(board.center_in_feet_m.x(), board.center_in_feet_m.y(), 0.0);
  std::vector<cv::Point3d> corners;
  if (r.full_board) {
    for (int a = 0; a <= board.squares_x; ++a) {
      for (int b = 0; b <= board.squares_y; ++b) corners.push_back(cell_to_feet_m(board, a, b));
    }
  } else {
    corners = inner_corners_m(board);
  }
  const double margin = r.margin_fraction * camera.width_px;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double distance = uniform(r.distance_min_m, r.distance_max_m);
    const cv::Point3d pos(centre.x - distance, centre.y + uniform(-r.lateral_max_m, r.lateral_max_m),
                          uniform(r.height_min_m, r.height_max_m));
    CameraPlacement pl = look_at(pos, centre, uniform(-r.roll_max_rad, r.roll_max_rad));
    pl.yaw_rad += uniform(-r.yaw_spread_rad, r.yaw_spread_rad);
    pl.pitch_rad += uniform(-r.pitch_spread_rad, r.pitch_spread_rad);
    const BoardPose pose = pose_from_placement(pl);
    bool ok = true;
    for (const auto& p : corners) {
      const cv::Point3d q = pose.to_camera(p);
      if (q.z < 0.05) {
        ok = false;
        break;
      }
      const cv::Point2d px = project(camera, q);
      if (!(px.x >= margin && px.y >= margin && px.x <= camera.width_px - 1 - margin &&
            px.y <= camera.height_px - 1 - margin)) {
        ok = false;
        break;
      }
    }
    if (ok) {
      if (placement != nullptr) *placement = pl;
      return pose;
    }
  }
  return std::nullopt;
}

}  // namespace naoloop::vision
