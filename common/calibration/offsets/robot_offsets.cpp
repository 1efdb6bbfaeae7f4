#include "calibration/offsets/robot_offsets.h"

#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "platform/config/yaml_fields.h"
#include "platform/util/angles.h"
#include "platform/util/safe_name.h"

namespace naoloop::offsets {
namespace {

constexpr double kRadToDeg = 180.0 / util::kPi;
constexpr double kMaxOffsetDeg = 30.0;
constexpr double kMaxOffsetRad = kMaxOffsetDeg / kRadToDeg;
constexpr double kMaxStddevDeg = 180.0;       // a standard deviation an offsets file may state
constexpr std::size_t kMaxParameters = 1000;  // entries of parameters_deg
constexpr std::array<const char*, 3> kRpy = {"roll", "pitch", "yaw"};
constexpr std::array<const char*, 2> kTorso = {"roll", "pitch"};

void check_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + " is not a finite number");
}

void check_angle(double value_rad, double stddev_rad, const std::string& what) {
  check_finite(value_rad, what);
  check_finite(stddev_rad, what + " standard deviation");
  if (std::abs(value_rad) > kMaxOffsetRad) {
    throw std::invalid_argument(what + " offset of " + std::to_string(value_rad * kRadToDeg) +
                                " deg is beyond 30 deg");
  }
  if (stddev_rad < 0.0) throw std::invalid_argument(what + " has a negative standard deviation");
}

// The array value a named estimate restates (nullptr for a parameter with no array field, such as
// RHipYawPitchDelta), and its sign there: the names are the calibration's (common/calibration/core/
// parameters.h); its IMU parameters are the negated inertial offsets.
const double* restated_value(const RobotOffsets& o, const std::string& name, double& sign) {
  sign = 1.0;
  if (name == "HipYawPitch") return &o.joint_offset_rad[robot::index(robot::Joint::kLHipYawPitch)];
  if (name == "RHipYawPitchDelta") return nullptr;
  // A joint's backlash half-width ("Backlash/LKneePitch"): measured, not applied.
  if (name.rfind("Backlash/", 0) == 0) {
    const std::string joint = name.substr(9);
    if (joint == "HipYawPitch" || robot::joint_index(joint)) return nullptr;
  }
  if (const auto joint = robot::joint_index(name)) return &o.joint_offset_rad[*joint];
  static const char* const kAxes[] = {"X", "Y", "Z"};
  for (std::size_t k = 0; k < 3; ++k) {
    if (name == std::string("TopCamera") + kAxes[k]) return &o.camera_top_rpy_rad[k];
    if (name == std::string("BottomCamera") + kAxes[k]) return &o.camera_bottom_rpy_rad[k];
  }
  sign = -1.0;
  if (name == "ImuRoll") return &o.inertial_offset_rad[0];
  if (name == "ImuPitch") return &o.inertial_offset_rad[1];
  throw std::invalid_argument("parameter '" + name + "' is not a calibration parameter");
}

// The named estimates agree with the arrays the robot applies, and none is named twice.
void check_parameters(const RobotOffsets& o) {
  constexpr double kToleranceRad = 1e-9;
  for (std::size_t i = 0; i < o.parameters.size(); ++i) {
    const auto& p = o.parameters[i];
    check_finite(p.value_rad, "parameter " + p.name);
    check_finite(p.stddev_rad, "parameter " + p.name + " standard deviation");
    if (p.stddev_rad < 0.0)
      throw std::invalid_argument("parameter " + p.name + " has a negative standard deviation");
    for (std::size_t j = 0; j < i; ++j) {
      if (o.parameters[j].name == p.name)
        throw std::invalid_argument("parameter " + p.name + " is named twice");
    }
    double sign = 1.0;
    const double* value = restated_value(o, p.name, sign);
    if (value != nullptr && std::abs(sign * *value - p.value_rad) > kToleranceRad) {
      throw std::invalid_argument("parameter " + p.name + " (" + std::to_string(p.value_rad * kRadToDeg) +
                                  " deg) disagrees with the offset applied for it (" +
                                  std::to_string(sign * *value * kRadToDeg) + " deg)");
    }
  }
}

}  // namespace

void validate(const RobotOffsets& o) {
  // The id names the robot's folder in the station's archive.
  util::require_safe_name(o.robot_id, "offsets", "robot_id");
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    check_angle(o.joint_offset_rad[i], o.joint_stddev_rad[i], "joint " + std::string(robot::kJointNames[i]));
  }
  for (std::size_t k = 0; k < 3; ++k) {
    check_angle(o.camera_top_rpy_rad[k], o.camera_top_stddev_rad[k], std::string("top camera ") + kRpy[k]);
    check_angle(o.camera_bottom_rpy_rad[k], o.camera_bottom_stddev_rad[k],
                std::string("bottom camera ") + kRpy[k]);
  }
  for (std::size_t k = 0; k < 2; ++k) {
    check_angle(o.inertial_offset_rad[k], o.inertial_stddev_rad[k], std::string("inertial ") + kTorso[k]);
  }
  check_parameters(o);
  check_finite(o.rms_reprojection_px, "rms_reprojection_px");
  check_finite(o.max_reprojection_px, "max_reprojection_px");
}

std::string to_yaml(const RobotOffsets& o) {
  validate(o);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment("naoloop robot offsets: true angle = measured angle + offset") << YAML::BeginMap;
  out << YAML::Key << "robot_id" << YAML::Value << o.robot_id;
  out << YAML::Key << "version" << YAML::Value << o.version;
  out << YAML::Key << "session_id" << YAML::Value << o.session_id;
  out << YAML::Key << "station_id" << YAML::Value << o.station_id;
  out << YAML::Key << "stamp_ns" << YAML::Value << o.stamp_ns;
  out << YAML::Key << "accepted" << YAML::Value << o.accepted;
  out << YAML::Key << "verdict" << YAML::Value << o.verdict;
  out << YAML::Key << "samples" << YAML::Value << o.samples;
  out << YAML::Key << "rms_reprojection_px" << YAML::Value << o.rms_reprojection_px;
  out << YAML::Key << "max_reprojection_px" << YAML::Value << o.max_reprojection_px;
  out << YAML::Key << "joints_deg" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    out << YAML::Key << std::string(robot::kJointNames[i]) << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "offset" << YAML::Value << o.joint_offset_rad[i] * kRadToDeg << YAML::Key << "stddev"
        << YAML::Value << o.joint_stddev_rad[i] * kRadToDeg << YAML::EndMap;
  }
  out << YAML::EndMap;
  auto camera = [&](const char* key, const std::array<double, 3>& rpy, const std::array<double, 3>& sd) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    for (std::size_t k = 0; k < 3; ++k) {
      out << YAML::Key << kRpy[k] << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "offset"
          << YAML::Value << rpy[k] * kRadToDeg << YAML::Key << "stddev" << YAML::Value << sd[k] * kRadToDeg
          << YAML::EndMap;
    }
    out << YAML::EndMap;
  };
  camera("camera_top_deg", o.camera_top_rpy_rad, o.camera_top_stddev_rad);
  camera("camera_bottom_deg", o.camera_bottom_rpy_rad, o.camera_bottom_stddev_rad);
  out << YAML::Key << "inertial_deg" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < 2; ++k) {
    out << YAML::Key << kTorso[k] << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "offset"
        << YAML::Value << o.inertial_offset_rad[k] * kRadToDeg << YAML::Key << "stddev" << YAML::Value
        << o.inertial_stddev_rad[k] * kRadToDeg << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "parameters_deg" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : o.parameters) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name << YAML::Key
        << "value" << YAML::Value << p.value_rad * kRadToDeg << YAML::Key << "stddev" << YAML::Value
        << p.stddev_rad * kRadToDeg << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

RobotOffsets from_yaml(const std::string& text, const std::string& source) {
  const config::Fields root = config::YamlFile::parse(text, source).root();
  root.allow_only({"robot_id", "version", "session_id", "station_id", "stamp_ns", "accepted", "verdict",
                   "samples", "rms_reprojection_px", "max_reprojection_px", "joints_deg", "camera_top_deg",
                   "camera_bottom_deg", "inertial_deg", "parameters_deg"});
  const config::Range angle_deg = config::Range::closed(-kMaxOffsetDeg, kMaxOffsetDeg);
  const config::Range stddev_deg = config::Range::closed(0.0, kMaxStddevDeg);
  constexpr std::uint64_t kMaxU32 = 0xFFFFFFFFu;
  RobotOffsets o;
  o.robot_id = root.text("robot_id");
  o.version = static_cast<std::uint32_t>(root.natural("version", kMaxU32));
  o.session_id = root.text_or("session_id", "");
  o.station_id = root.text_or("station_id", "");
  o.stamp_ns = root.natural_or("stamp_ns", 0, UINT64_MAX);
  o.accepted = root.flag_or("accepted", false);
  o.verdict = root.text_or("verdict", "");
  o.samples = static_cast<std::uint32_t>(root.natural_or("samples", 0, kMaxU32));
  o.rms_reprojection_px = root.number_or("rms_reprojection_px", 0.0, config::Range::at_least(0.0));
  o.max_reprojection_px = root.number_or("max_reprojection_px", 0.0, config::Range::at_least(0.0));
  // One {offset, stddev} entry in degrees, both required. Every value the robot applies must be
  // there: a file cut short is refused, never read as zero offsets.
  const auto estimate = [&](const config::Fields& e, double* value_rad, double* stddev_rad) {
    e.allow_only({"offset", "stddev"});
    *value_rad = e.number("offset", angle_deg) / kRadToDeg;
    *stddev_rad = e.number("stddev", stddev_deg) / kRadToDeg;
  };
  const config::Fields joints = root.map("joints_deg");
  for (const std::string& name : joints.keys()) {
    if (!robot::joint_index(name)) throw joints.error(name, "unknown joint");
  }
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const std::string name(robot::kJointNames[i]);
    if (!joints.has(name)) throw joints.error(name, "missing (every one of the 25 joints must be given)");
    estimate(joints.map(name), &o.joint_offset_rad[i], &o.joint_stddev_rad[i]);
  }
  const auto angles = [&](const char* key, const auto& axes, auto& value, auto& stddev) {
    const config::Fields node = root.map(key);
    node.allow_only({axes.begin(), axes.end()});
    for (std::size_t k = 0; k < axes.size(); ++k) {
      if (!node.has(axes[k])) throw node.error(axes[k], "missing");
      estimate(node.map(axes[k]), &value[k], &stddev[k]);
    }
  };
  angles("camera_top_deg", kRpy, o.camera_top_rpy_rad, o.camera_top_stddev_rad);
  angles("camera_bottom_deg", kRpy, o.camera_bottom_rpy_rad, o.camera_bottom_stddev_rad);
  angles("inertial_deg", kTorso, o.inertial_offset_rad, o.inertial_stddev_rad);
  if (root.has("parameters_deg") && !root.node()["parameters_deg"].IsNull()) {
    for (const config::Fields& p : root.maps("parameters_deg", 0, kMaxParameters)) {
      p.allow_only({"name", "value", "stddev"});
      NamedEstimate e;
      e.name = p.text("name");
      e.value_rad = p.number("value", config::Range::finite()) / kRadToDeg;
      e.stddev_rad = p.number("stddev", stddev_deg) / kRadToDeg;
      o.parameters.push_back(e);
    }
  }
  try {
    validate(o);
  } catch (const std::invalid_argument& e) {
    throw util::InputError(source, "", e.what());
  }
  return o;
}

void write_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  fs::create_directories(dir);
  std::string tmp_template = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(tmp_template.data());
  if (fd < 0)
    throw std::runtime_error("cannot create a temporary file in " + dir.string() + ": " +
                             std::strerror(errno));
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string error = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp_template.c_str());
      throw std::runtime_error("cannot write " + tmp_template + ": " + error);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmp_template.c_str());
    throw std::runtime_error("cannot flush " + tmp_template + " to disk");
  }
  if (::rename(tmp_template.c_str(), target.c_str()) != 0) {
    const std::string error = std::strerror(errno);
    ::unlink(tmp_template.c_str());
    throw std::runtime_error("cannot rename " + tmp_template + " to " + path + ": " + error);
  }
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

RobotOffsets load_offsets(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw util::InputError(path, "", "cannot read the offsets file");
  std::stringstream text;
  text << in.rdbuf();
  return from_yaml(text.str(), path);
}

void save_offsets(const std::string& path, const RobotOffsets& offsets) {
  write_atomically(path, to_yaml(offsets));
}

}  // namespace naoloop::offsets
