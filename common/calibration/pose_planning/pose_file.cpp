#include "calibration/pose_planning/pose_file.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"
#include "platform/util/config_dir.h"

namespace naoloop::pose_planning {
namespace {

constexpr double kDeg = util::kRadPerDeg;
// The most poses a pose file may list (a session takes one sample per pose).
constexpr std::size_t kMaxPoses = 1000;

}  // namespace

std::vector<CalibrationPose> parse_poses_yaml(const std::string& text, const std::string& source) {
  using config::Range;
  const config::Fields root = config::YamlFile::parse(text, source).root();
  root.allow_only({"approach", "poses"});
  const Range angle_deg = Range::closed(-180.0, 180.0);
  std::vector<CalibrationPose> poses;
  for (const config::Fields& p : root.maps("poses", 1, kMaxPoses)) {
    p.allow_only({"torso_roll_deg", "torso_pitch_deg", "torso_yaw_deg", "head_yaw_deg", "head_pitch_deg",
                  "camera", "hip_height_mm"});
    CalibrationPose pose;
    pose.stance.torso_roll_rad = p.number("torso_roll_deg", angle_deg) * kDeg;
    pose.stance.torso_pitch_rad = p.number("torso_pitch_deg", angle_deg) * kDeg;
    pose.stance.torso_yaw_rad = p.number_or("torso_yaw_deg", 0, angle_deg) * kDeg;
    pose.stance.head_yaw_rad = p.number("head_yaw_deg", angle_deg) * kDeg;
    pose.stance.head_pitch_rad = p.number("head_pitch_deg", angle_deg) * kDeg;
    pose.stance.hip_height_m = p.number_or("hip_height_mm", 200.0, Range::positive(1000.0)) * 1e-3;
    pose.camera = p.choice("camera", {"top", "bottom"});
    poses.push_back(pose);
  }
  return poses;
}

std::vector<CalibrationPose> read_pose_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw util::InputError(path, "", "cannot read the pose file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_poses_yaml(text.str(), path);
}

std::string poses_to_yaml(const std::vector<CalibrationPose>& poses) {
  std::ostringstream out;
  out << "poses:\n";
  auto deg = [](double rad) {
    std::ostringstream s;
    s << std::round(rad / kDeg * 1e6) / 1e6;
    return s.str();
  };
  for (const auto& p : poses) {
    out << "  - {torso_roll_deg: " << deg(p.stance.torso_roll_rad)
        << ", torso_pitch_deg: " << deg(p.stance.torso_pitch_rad)
        << ", torso_yaw_deg: " << deg(p.stance.torso_yaw_rad)
        << ", head_yaw_deg: " << deg(p.stance.head_yaw_rad)
        << ", head_pitch_deg: " << deg(p.stance.head_pitch_rad) << ", camera: " << p.camera
        << ", hip_height_mm: " << std::round(p.stance.hip_height_m * 1e4) / 10 << "}\n";
  }
  return out.str();
}

std::string default_pose_file() { return util::config_path("calibration/poses.yaml"); }

PlannedPose plan_pose(const calibration::CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                      const CalibrationPose& pose, double margin_px) {
  PlannedPose out;
  out.pose = pose;
  out.targets_rad = robot::standing_pose_rad();
  try {
    out.stance = kinematics::solve_stance(setup.model, feet, pose.stance);
  } catch (const std::exception& e) {
    out.problems.push_back(std::string("out of reach: ") + e.what());
    return out;
  }
  for (const auto& v : out.stance.limit_violations) out.problems.push_back("joint limit: " + v);
  for (const auto& [name, angle] : out.stance.joint_angles_rad()) {
    if (auto i = robot::joint_index(name)) out.targets_rad[*i] = angle;
  }
  // Marker visibility through the nominal model.
  const auto camera = kinematics::camera_from_name(pose.camera);
  const double head[2] = {out.stance.head_rad[0], out.stance.head_rad[1]};
  const kinematics::Transformd feet_to_optical =
      (out.stance.torso_in_feet *
       setup.model.optical_in_torso(camera, head, static_cast<const double*>(nullptr)))
          .inverse();
  const auto& intrinsics = setup.cameras.at(pose.camera);
  auto in_image = [&](const Eigen::Vector3d& point_in_feet) {
    const Eigen::Vector3d p = feet_to_optical * point_in_feet;
    return p.z() > 0.05 && intrinsics.inside_image(intrinsics.project(p), margin_px);
  };
  const auto corners = setup.board.corners_in_feet();
  for (const auto& corner : corners) out.corners_visible += in_image(corner) ? 1 : 0;
  if (out.corners_visible < static_cast<int>(corners.size())) {
    out.problems.push_back("marker not fully visible to the " + pose.camera +
                           " camera: " + std::to_string(out.corners_visible) + " of " +
                           std::to_string(corners.size()) + " corners in the image");
    return out;
  }
  // The detector needs the whole board with its outer edge (to know it is not a larger board).
  const auto& b = setup.board;
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(b.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  int edge_points = 0;
  int edge_visible = 0;
  for (int i = 0; i <= b.squares_x; ++i) {
    for (int j = 0; j <= b.squares_y; ++j) {
      if (i != 0 && i != b.squares_x && j != 0 && j != b.squares_y) continue;
      const Eigen::Vector3d local((i - 0.5 * b.squares_x) * b.square_size_m,
                                  (j - 0.5 * b.squares_y) * b.square_size_m, 0);
      ++edge_points;
      edge_visible += in_image(b.center_in_feet_m + yaw * local) ? 1 : 0;
    }
  }
  if (edge_visible < edge_points) {
    out.problems.push_back("the board's outer edge leaves the " + pose.camera + " camera's image (" +
                           std::to_string(edge_points - edge_visible) + " of " + std::to_string(edge_points) +
                           " edge points outside)");
  }
  return out;
}

}  // namespace naoloop::pose_planning
