// Every config/ loader: a malformed file, an unknown key, a wrong type, a non-finite number and a
// value out of range each raise util::InputError whose message names the file and the field.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "calibration/camera/checkerboard.h"
#include "calibration/camera/pinhole_camera.h"
#include "calibration/core/settings.h"
#include "calibration/offsets/robot_offsets.h"
#include "calibration/pose_planning/pose_file.h"
#include "calibration/pose_planning/pose_planner.h"
#include "calibration/rig/template_robot.h"
#include "calibration/vision/detector.h"
#include "calibration/vision/renderer.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"

namespace naoloop {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with its first `from` replaced by `to` (which must be there).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the base text";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

struct Case {
  std::string what;   // the kind of fault
  std::string text;   // the file
  std::string field;  // what the message must name
};

// Writes each case to a file, loads it, and checks the InputError names the file and the field.
void expect_input_errors(const std::string& name, const std::function<void(const std::string&)>& load,
                         const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
    std::ofstream(path) << c.text;
    try {
      load(path);
      ADD_FAILURE() << name << ", " << c.what << ": no InputError";
    } catch (const util::InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << name << ", " << c.what << ": " << message;
      EXPECT_NE(message.find(c.field), std::string::npos) << name << ", " << c.what << ": " << message;
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ", " << c.what << ": not an InputError: " << e.what();
    }
  }
}

// The cases every loader must refuse, made from a valid file by changing one line `key_value` (the
// field `key`, indented as in the file); `field` is the name the messages must give it.
std::vector<Case> common_cases(const std::string& base, const std::string& key_value, const std::string& key,
                               const std::string& out_of_range, const std::string& field) {
  const std::string indent(key_value.find_first_not_of(' '), ' ');
  return {
      {"malformed", base + "\n]: [unclosed\n", "line"},
      {"unknown key", replaced(base, key_value, key_value + "\n" + indent + "no_such_key: 1"), "no_such_key"},
      {"wrong type", replaced(base, key_value, indent + key + ": [1, 2]"), field},
      {"non-finite", replaced(base, key_value, indent + key + ": .nan"), field},
      {"out of range", replaced(base, key_value, indent + key + ": " + out_of_range), field},
  };
}

TEST(Loaders, CameraFileFaultsNameTheFileAndField) {
  const std::string base = read(camera::default_camera_path());
  auto cases = common_cases(base, "  fx_px: 598.0", "fx_px", "-5", "top.fx_px");
  cases.push_back(
      {"principal point outside the image", replaced(base, "  cx_px: 320.0", "  cx_px: 900"), "top.cx_px"});
  cases.push_back(
      {"four distortion coefficients",
       replaced(base, "distortion: [0.03, -0.06, 0.0, 0.0, 0.0]", "distortion: [0.03, -0.06, 0.0, 0.0]"),
       "top.distortion"});
  cases.push_back({"zero width", replaced(base, "reference_width_px: 640", "reference_width_px: 0"),
                   "reference_width_px"});
  cases.push_back({"huge height", replaced(base, "reference_height_px: 480", "reference_height_px: 100000"),
                   "reference_height_px"});
  expect_input_errors(
      "camera", [](const std::string& p) { camera::load_camera_config(p); }, cases);
}

TEST(Loaders, ImpossibleCameraValuesAreBadInput) {
  const std::string base = read(camera::default_camera_path());
  const std::string path = ::testing::TempDir() + "/camera_limit.yaml";
  std::ofstream(path) << replaced(base, "reference_width_px: 640", "reference_width_px: 100000");
  try {
    camera::load_camera_config(path);
    FAIL() << "no InputError";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("8192"), std::string::npos) << e.what();  // the limit is named
  }
  EXPECT_THROW(camera::load_camera(camera::default_camera_path(), "left"), util::InputError);
}

TEST(Loaders, BoardFileFaultsNameTheFileAndField) {
  const std::string base = read(camera::default_board_path());
  auto cases = common_cases(base, "square_size_mm: 100.0", "square_size_mm", "1e9", "square_size_mm");
  cases.push_back({"a million squares", replaced(base, "squares_x: 4", "squares_x: 1000000"), "squares_x"});
  cases.push_back({"fractional squares", replaced(base, "squares_x: 4", "squares_x: 4.5"), "squares_x"});
  cases.push_back({"colour above 255", replaced(base, "[245, 130, 20]", "[300, 130, 20]"), "colour_a_rgb"});
  cases.push_back({"unknown style", replaced(base, "style: colour", "style: plaid"), "style"});
  expect_input_errors(
      "board", [](const std::string& p) { camera::load_checkerboard(p); }, cases);
}

TEST(Loaders, BoardSizeLimitIsNamed) {
  const std::string path = ::testing::TempDir() + "/board_limit.yaml";
  std::ofstream(path) << replaced(read(camera::default_board_path()), "squares_y: 4", "squares_y: 100000");
  try {
    camera::load_checkerboard(path);
    FAIL() << "no InputError";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("65"), std::string::npos) << e.what();
  }
}

TEST(Loaders, CalibrationSettingsFaultsNameTheFileAndField) {
  const std::string base = read(util::config_path("calibration/default.yaml"));
  auto cases = common_cases(base, "  corner_px: 0.5", "corner_px", "-1", "sigmas.corner_px");
  cases.push_back({"iterations as text", replaced(base, "max_iterations: 200", "max_iterations: many"),
                   "solver.max_iterations"});
  cases.push_back(
      {"unknown parameter", replaced(base, "  HeadYaw: true", "  HeadYawn: true"), "parameters.HeadYawn"});
  cases.push_back(
      {"unknown residual", replaced(base, "corners: image", "corners: pixels"), "residuals.corners"});
  cases.push_back({"infinite tolerance",
                   replaced(base, "function_tolerance: 1.0e-14", "function_tolerance: .inf"),
                   "solver.function_tolerance"});
  expect_input_errors(
      "settings", [](const std::string& p) { calibration::load_settings(p); }, cases);
}

TEST(Loaders, PoseFileFaultsNameTheFileAndField) {
  const std::string base =
      "poses:\n  - {torso_roll_deg: 0, torso_pitch_deg: 10, head_yaw_deg: 0, head_pitch_deg: 5, camera: "
      "bottom}\n"
      "  - torso_roll_deg: 5\n    torso_pitch_deg: 10\n    head_yaw_deg: 0\n    head_pitch_deg: 5\n"
      "    camera: top\n";
  auto cases =
      common_cases(base, "    torso_pitch_deg: 10", "torso_pitch_deg", "720", "poses[1].torso_pitch_deg");
  cases.push_back({"unknown camera", replaced(base, "camera: top", "camera: left"), "poses[1].camera"});
  cases.push_back({"no poses", "poses: []\n", "poses"});
  expect_input_errors(
      "poses", [](const std::string& p) { pose_planning::read_pose_file(p); }, cases);
}

TEST(Loaders, PlannerSettingsFaultsNameTheFileAndField) {
  const std::string base = read(pose_planning::default_planner_settings_file());
  auto cases = common_cases(base, "  max_poses: 8", "max_poses", "0", "selection.max_poses");
  cases.push_back({"non-finite list entry",
                   replaced(base, "hip_height_mm: [190, 210, 230]", "hip_height_mm: [190, .nan]"),
                   "candidates.hip_height_mm[1]"});
  cases.push_back({"unknown criterion", replaced(base, "criterion: d-optimal", "criterion: best"),
                   "selection.criterion"});
  expect_input_errors(
      "planner", [](const std::string& p) { pose_planning::load_planner_settings(p); }, cases);
}

TEST(Loaders, RenderSettingsFaultsNameTheFileAndField) {
  const std::string base = read(vision::default_render_settings_path());
  auto cases = common_cases(base, "gamma: 2.2", "gamma", "100", "gamma");
  cases.push_back(
      {"non-finite range", replaced(base, "exposure: [0.8, 1.2]", "exposure: [.nan, 1.2]"), "exposure[0]"});
  cases.push_back(
      {"reversed range", replaced(base, "exposure: [0.8, 1.2]", "exposure: [1.2, 0.8]"), "exposure"});
  expect_input_errors(
      "render", [](const std::string& p) { vision::load_render_settings(p); }, cases);
}

TEST(Loaders, DetectorSettingsFaultsNameTheFileAndField) {
  const std::string base = read(vision::default_detector_settings_path());
  auto cases = common_cases(base, "min_snr: 6.0", "min_snr", "-3", "min_snr");
  cases.push_back({"candidates as text", replaced(base, "max_candidates: 400", "max_candidates: lots"),
                   "max_candidates"});
  expect_input_errors(
      "detector", [](const std::string& p) { vision::load_detector_settings(p); }, cases);
}

TEST(Loaders, HiddenParameterFaultsNameTheFileAndField) {
  const std::string base = "offsets_deg:\n  LHipRoll: 1.5\n  TopCameraY: -0.8\n";
  auto cases = common_cases(base, "  LHipRoll: 1.5", "LHipRoll", "45", "offsets_deg.LHipRoll");
  cases.push_back({"unknown parameter", replaced(base, "LHipRoll", "LHipRole"), "offsets_deg.LHipRole"});
  expect_input_errors(
      "hidden", [](const std::string& p) { rig::load_hidden_parameters(p); }, cases);
}

TEST(Loaders, OffsetsFileFaultsNameTheFileAndField) {
  // A complete file (every value the robot applies), LHipRoll's offset written on a line of its own.
  std::string base = "robot_id: nao-1\nversion: 2\njoints_deg:\n";
  for (const auto joint : robot::kJointNames) {
    base += "  " + std::string(joint) + ":\n    offset: " + (joint == "LHipRoll" ? "1.0" : "0.0") +
            "\n    stddev: 0.1\n";
  }
  for (const char* camera : {"camera_top_deg", "camera_bottom_deg"}) {
    base += std::string(camera) +
            ":\n  roll: {offset: 0.5, stddev: 0.05}\n  pitch: {offset: 0, stddev: 0.05}\n"
            "  yaw: {offset: 0, stddev: 0.05}\n";
  }
  base += "inertial_deg:\n  roll: {offset: 0, stddev: 0.05}\n  pitch: {offset: 0, stddev: 0.05}\n";
  auto cases = common_cases(base, "    offset: 1.0", "offset", "45", "joints_deg.LHipRoll.offset");
  cases.push_back({"negative version", replaced(base, "version: 2", "version: -2"), "version"});
  cases.push_back({"unknown joint", replaced(base, "LHipRoll", "LHipRole"), "joints_deg.LHipRole"});
  expect_input_errors(
      "offsets", [](const std::string& p) { offsets::load_offsets(p); }, cases);
}

}  // namespace
}  // namespace naoloop
