// Shared by the recording tests: deterministic samples of every project type, comparisons of what
// the Node checker decoded with what was published, scratch directories, and running the checker.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "platform/dds/messages.h"
#include "platform/recording/cdr_decode.h"
#include "support/process_helpers.h"

namespace naoloop::test {

namespace fs = std::filesystem;
using nlohmann::json;

// A fresh directory under the system's temporary directory, removed with its contents.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) : path_(fresh_dir("recording-" + name)) {}
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// Runs a command to its end (bounded); its exit status and its stdout (stderr discarded).
inline CommandResult run_for_stdout(const std::vector<std::string>& argv,
                                    std::chrono::milliseconds timeout = std::chrono::milliseconds(20000)) {
  return run_command(argv, timeout, Stderr::kDiscarded);
}

// --- deterministic samples: sample i of each type differs in every field that is set ---

inline double value(int i, int k, double scale = 1.0) { return scale * (0.001 * i + 0.0137 * k - 0.25); }

inline msg::JointState joint_state(int i) {
  msg::JointState m;
  m.robot_id("nao-" + std::to_string(3 + i % 2));
  m.stamp_ns(1'700'000'000'000'000'000ull + 10'000'000ull * static_cast<unsigned>(i));
  m.sequence_number(1000 + static_cast<unsigned>(i));
  for (int k = 0; k < 25; ++k) {
    m.position_rad()[k] = value(i, k);
    m.commanded_rad()[k] = value(i, k, -0.5);
    m.current_a()[k] = static_cast<float>(value(i, k, 0.1));
  }
  m.offsets_version(7);
  m.moving(i % 3 == 0);
  return m;
}

inline msg::InertialState inertial_state(int i) {
  msg::InertialState m;
  m.robot_id("nao-3");
  m.stamp_ns(1'700'000'000'000'000'000ull + 10'000'000ull * static_cast<unsigned>(i));
  m.sequence_number(500 + static_cast<unsigned>(i));
  m.torso_roll_rad(value(i, 1));
  m.torso_pitch_rad(value(i, 2));
  for (int k = 0; k < 3; ++k) {
    m.gyro_rad_s()[k] = value(i, k, 0.3);
    m.accel_m_s2()[k] = 9.81 * value(i, k);
  }
  return m;
}

inline msg::CameraImage camera_image(int i, unsigned width = 64, unsigned height = 48) {
  msg::CameraImage m;
  m.robot_id("nao-3");
  m.camera(i % 2 == 0 ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM);
  m.stamp_ns(1'700'000'000'000'000'000ull + 33'000'000ull * static_cast<unsigned>(i));
  m.sequence_number(static_cast<unsigned>(i));
  m.width_px(width);
  m.height_px(height);
  m.format(msg::PIXEL_YUV422);
  std::vector<std::uint8_t> data(static_cast<std::size_t>(width) * height * 2);
  std::uint32_t state = 12345u + static_cast<std::uint32_t>(i);
  for (std::size_t p = 0; p < data.size(); ++p) {
    state = state * 1664525u + 1013904223u;  // a seeded pattern: gradient plus noise
    data[p] = static_cast<std::uint8_t>((p / 2) % 200 + (state >> 28));
  }
  m.data(std::move(data));
  return m;
}

inline msg::MarkerDetection marker_detection(int i) {
  msg::MarkerDetection m;
  m.robot_id("nao-3");
  m.camera(msg::CAMERA_BOTTOM);
  m.image_stamp_ns(1'700'000'000'000'000'000ull + static_cast<unsigned>(i));
  m.image_sequence_number(static_cast<unsigned>(i));
  m.width_px(640);
  m.height_px(480);
  m.found(i % 4 != 0);
  m.quality(0.5 + 0.01 * i);
  for (int k = 0; k < (i % 4 == 0 ? 0 : 9); ++k) {
    msg::MarkerCorner c;
    c.id(static_cast<unsigned>(k));
    c.u_px(100.25 + 10 * k + 0.5 * i);
    c.v_px(200.75 - 3 * k + 0.25 * i);
    m.corners().push_back(c);
  }
  return m;
}

inline msg::CalibrationPose pose(int i) {
  msg::CalibrationPose p;
  p.torso_roll_rad(value(i, 1));
  p.torso_pitch_rad(value(i, 2));
  p.torso_yaw_rad(value(i, 3));
  p.head_yaw_rad(value(i, 4));
  p.head_pitch_rad(value(i, 5));
  p.camera(i % 2 == 0 ? msg::CAMERA_BOTTOM : msg::CAMERA_TOP);
  return p;
}

inline msg::CalibrationCommand calibration_command(int i) {
  msg::CalibrationCommand m;
  m.robot_id("nao-3");
  m.session_id("session-" + std::to_string(i / 5));
  m.command_id(static_cast<unsigned>(i));
  m.action(static_cast<msg::CalibrationAction>(i % 4));
  m.pose(pose(i));
  for (int k = 0; k < 25; ++k) m.joint_target_rad()[k] = value(i, k, 2.0);
  for (int k = 0; k < 25; ++k) m.joint_approach_rad()[k] = value(i, k, 0.5);
  m.stamp_ns(1'700'000'000'000'000'000ull + static_cast<unsigned>(i));
  return m;
}

inline msg::CalibrationSample calibration_sample(int i) {
  msg::CalibrationSample m;
  m.robot_id("nao-3");
  m.session_id("session-a");
  m.sample_index(static_cast<unsigned>(i));
  m.stamp_ns(1'700'000'000'000'000'000ull + static_cast<unsigned>(i));
  m.pose(pose(i));
  for (int k = 0; k < 25; ++k) m.joint_position_rad()[k] = value(i, k, 3.0);
  m.torso_roll_rad(value(i, 6));
  m.torso_pitch_rad(value(i, 7));
  m.detection(marker_detection(i + 1));
  return m;
}

inline msg::CalibrationStatus calibration_status(int i) {
  msg::CalibrationStatus m;
  m.robot_id("nao-3");
  m.session_id("session-a");
  m.source(i % 2 == 0 ? "robot" : "solver");
  m.state(static_cast<msg::CalibrationState>(i % 8));
  m.command_id(static_cast<unsigned>(i));
  m.samples_done(static_cast<unsigned>(i % 7));
  m.samples_total(7);
  m.message("step " + std::to_string(i) + ", with \"quotes\", commas");
  m.stamp_ns(1'700'000'000'000'000'000ull + static_cast<unsigned>(i));
  return m;
}

inline msg::CalibrationOffsets calibration_offsets(int i) {
  msg::CalibrationOffsets m;
  m.robot_id("nao-" + std::to_string(i));
  m.version(static_cast<unsigned>(i + 1));
  m.session_id("session-a");
  m.station_id("station-1");
  m.stamp_ns(1'700'000'000'000'000'000ull + static_cast<unsigned>(i));
  for (int k = 0; k < 25; ++k) {
    m.joint_offset_rad()[k] = value(i, k, 0.01);
    m.joint_stddev_rad()[k] = value(i, k, 0.001);
  }
  for (int k = 0; k < 3; ++k) m.camera_top_rpy_rad()[k] = value(i, k, 0.02);
  m.inertial_offset_rad()[1] = value(i, 9);
  for (int k = 0; k < 3; ++k) {
    msg::ParameterEstimate p;
    p.name("param-" + std::to_string(k));
    p.value_rad(value(i, k, 0.05));
    p.stddev_rad(value(i, k, 0.005));
    m.parameters().push_back(p);
  }
  m.rms_reprojection_px(0.3 + i);
  m.samples(7);
  m.accepted(i % 2 == 0);
  m.verdict(i % 2 == 0 ? "accepted" : "rms too high");
  return m;
}

// The payload a reader receives for `m`: its CDR and the zero bytes that pad the RTPS
// submessage to a multiple of 4.
template <typename Message>
std::vector<std::uint8_t> wire_bytes(const Message& m) {
  auto bytes = recording::encode_cdr(m);
  bytes.resize((bytes.size() + 3) / 4 * 4, 0);
  return bytes;
}

// --- what @foxglove/omgidl-serialization decoded, against what was published ---
// 64-bit integers arrive as strings, enums as numbers, arrays as arrays.

inline std::string u64_text(std::uint64_t v) { return std::to_string(v); }

template <typename Array>
void expect_array(const json& decoded, const Array& expected, const std::string& what) {
  ASSERT_TRUE(decoded.is_array()) << what;
  ASSERT_EQ(decoded.size(), expected.size()) << what;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(decoded[k].get<double>(), static_cast<double>(expected[k])) << what << "[" << k << "]";
  }
}

inline void expect_decoded(const json& d, const msg::JointState& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["stamp_ns"], u64_text(m.stamp_ns()));
  EXPECT_EQ(d["sequence_number"], u64_text(m.sequence_number()));
  expect_array(d["position_rad"], m.position_rad(), "position_rad");
  expect_array(d["commanded_rad"], m.commanded_rad(), "commanded_rad");
  expect_array(d["current_a"], m.current_a(), "current_a");
  EXPECT_EQ(d["offsets_version"], m.offsets_version());
  EXPECT_EQ(d["moving"], m.moving());
}

inline void expect_decoded(const json& d, const msg::InertialState& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["stamp_ns"], u64_text(m.stamp_ns()));
  EXPECT_EQ(d["sequence_number"], u64_text(m.sequence_number()));
  EXPECT_EQ(d["torso_roll_rad"].get<double>(), m.torso_roll_rad());
  EXPECT_EQ(d["torso_pitch_rad"].get<double>(), m.torso_pitch_rad());
  expect_array(d["gyro_rad_s"], m.gyro_rad_s(), "gyro_rad_s");
  expect_array(d["accel_m_s2"], m.accel_m_s2(), "accel_m_s2");
}

inline void expect_decoded(const json& d, const msg::CameraImage& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["camera"], static_cast<int>(m.camera()));
  EXPECT_EQ(d["stamp_ns"], u64_text(m.stamp_ns()));
  EXPECT_EQ(d["width_px"], m.width_px());
  EXPECT_EQ(d["height_px"], m.height_px());
  EXPECT_EQ(d["format"], static_cast<int>(m.format()));
  ASSERT_TRUE(d["data"].is_object()) << d["data"];
  EXPECT_EQ(d["data"]["length"], m.data().size());
  const auto crc = ::crc32(0, m.data().data(), static_cast<uInt>(m.data().size()));
  EXPECT_EQ(d["data"]["crc32"].get<std::uint64_t>(), crc);
}

inline void expect_decoded(const json& d, const msg::MarkerDetection& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["camera"], static_cast<int>(m.camera()));
  EXPECT_EQ(d["image_stamp_ns"], u64_text(m.image_stamp_ns()));
  EXPECT_EQ(d["found"], m.found());
  EXPECT_EQ(d["quality"].get<double>(), m.quality());
  ASSERT_EQ(d["corners"].size(), m.corners().size());
  for (std::size_t k = 0; k < m.corners().size(); ++k) {
    EXPECT_EQ(d["corners"][k]["id"], m.corners()[k].id());
    EXPECT_EQ(d["corners"][k]["u_px"].get<double>(), m.corners()[k].u_px());
    EXPECT_EQ(d["corners"][k]["v_px"].get<double>(), m.corners()[k].v_px());
  }
}

inline void expect_decoded(const json& d, const msg::CalibrationPose& m) {
  EXPECT_EQ(d["torso_roll_rad"].get<double>(), m.torso_roll_rad());
  EXPECT_EQ(d["head_pitch_rad"].get<double>(), m.head_pitch_rad());
  EXPECT_EQ(d["camera"], static_cast<int>(m.camera()));
}

inline void expect_decoded(const json& d, const msg::CalibrationCommand& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["session_id"], m.session_id());
  EXPECT_EQ(d["command_id"], m.command_id());
  EXPECT_EQ(d["action"], static_cast<int>(m.action()));
  expect_decoded(d["pose"], m.pose());
  expect_array(d["joint_target_rad"], m.joint_target_rad(), "joint_target_rad");
  expect_array(d["joint_approach_rad"], m.joint_approach_rad(), "joint_approach_rad");
}

inline void expect_decoded(const json& d, const msg::CalibrationSample& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["sample_index"], m.sample_index());
  expect_decoded(d["pose"], m.pose());
  expect_array(d["joint_position_rad"], m.joint_position_rad(), "joint_position_rad");
  EXPECT_EQ(d["torso_pitch_rad"].get<double>(), m.torso_pitch_rad());
  expect_decoded(d["detection"], m.detection());
}

inline void expect_decoded(const json& d, const msg::CalibrationStatus& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["source"], m.source());
  EXPECT_EQ(d["state"], static_cast<int>(m.state()));
  EXPECT_EQ(d["samples_done"], m.samples_done());
  EXPECT_EQ(d["message"], m.message());
  EXPECT_EQ(d["stamp_ns"], u64_text(m.stamp_ns()));
}

inline void expect_decoded(const json& d, const msg::CalibrationOffsets& m) {
  EXPECT_EQ(d["robot_id"], m.robot_id());
  EXPECT_EQ(d["version"], m.version());
  expect_array(d["joint_offset_rad"], m.joint_offset_rad(), "joint_offset_rad");
  expect_array(d["camera_top_rpy_rad"], m.camera_top_rpy_rad(), "camera_top_rpy_rad");
  expect_array(d["inertial_offset_rad"], m.inertial_offset_rad(), "inertial_offset_rad");
  ASSERT_EQ(d["parameters"].size(), m.parameters().size());
  for (std::size_t k = 0; k < m.parameters().size(); ++k) {
    EXPECT_EQ(d["parameters"][k]["name"], m.parameters()[k].name());
    EXPECT_EQ(d["parameters"][k]["value_rad"].get<double>(), m.parameters()[k].value_rad());
  }
  EXPECT_EQ(d["rms_reprojection_px"].get<double>(), m.rms_reprojection_px());
  EXPECT_EQ(d["accepted"], m.accepted());
  EXPECT_EQ(d["verdict"], m.verdict());
}

// --- the Node checker ---

// `name` found in $PATH, or nullopt.
inline std::optional<std::string> find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return std::nullopt;
}

// Why the checker cannot run here (empty if it can): no node on PATH, or the npm packages that
// deploy/setup.sh installs are missing.
inline std::string node_checker_missing() {
  if (!find_in_path("node")) return "no `node` on PATH (deploy/setup.sh installs Debian's nodejs)";
  const fs::path modules = fs::path(NAOLOOP_RECORDING_JS_DIR) / "node_modules";
  for (const char* package : {"@mcap/core", "@foxglove/omgidl-serialization", "@foxglove/omgidl-parser",
                              "fzstd", "@foxglove/crc"}) {
    if (!fs::exists(modules / package / "package.json")) {
      return std::string("npm package ") + package + " missing in " + modules.string() +
             " (deploy/setup.sh runs `npm ci` there)";
    }
  }
  return {};
}

// Runs check_mcap.mjs on `file` (with `extra_args`, e.g. {"--max-decoded", "3"}) and returns its
// JSON report; gives up after `timeout`.
inline json run_node_checker(const std::string& file, const std::vector<std::string>& extra_args = {},
                             std::chrono::seconds timeout = std::chrono::seconds(40)) {
  std::vector<std::string> argv = {*find_in_path("node"),
                                   std::string(NAOLOOP_RECORDING_JS_DIR) + "/check_mcap.mjs", file};
  argv.insert(argv.end(), extra_args.begin(), extra_args.end());
  const auto [status, out] = run_command(argv, timeout, Stderr::kInherited);
  EXPECT_NE(status, -1) << "the Node checker did not finish";
  if (out.empty()) return json{{"ok", false}, {"errors", {"the Node checker printed nothing"}}};
  return json::parse(out);
}

}  // namespace naoloop::test
