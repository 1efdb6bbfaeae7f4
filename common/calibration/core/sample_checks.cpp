#include "calibration/core/sample_checks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "platform/kinematics/nao_model.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"

namespace naoloop::calibration {
namespace {

[[noreturn]] void bad(const std::string& source, const std::string& label, const std::string& field,
                      const std::string& problem) {
  throw util::InputError(source, label + (field.empty() ? "" : ": " + field), problem);
}

std::string fmt_deg(double rad) {
  const double deg = std::round(util::rad_to_deg(rad) * 100.0) / 100.0;
  std::string text = std::to_string(deg);
  text.erase(text.find_last_not_of('0') + 1);
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text + " deg";
}

// The joints the calibration reads, with the range a reading of each may take.
bool used_by_calibration(const std::string& name) {
  for (const char* n : kinematics::kLeftLegJointNames)
    if (name == n) return true;
  for (const char* n : kinematics::kRightLegJointNames)
    if (name == n) return true;
  for (const char* n : kinematics::kHeadJointNames)
    if (name == n) return true;
  return false;
}

void check_joints(const CalibrationSample& s, const std::string& source, const std::string& label) {
  for (const auto& [name, value] : s.joint_angles_rad) {
    const std::string field = "joint_angles_rad." + name;
    // The URDF's RHipYawPitch has no encoder of its own: it reads as LHipYawPitch.
    const std::string reading = name == robot::kHipYawPitchMirror ? "LHipYawPitch" : name;
    const auto index = robot::joint_index(reading);
    if (!index) bad(source, label, field, "unknown joint '" + name + "'");
    if (!std::isfinite(value)) bad(source, label, field, "joint '" + name + "' is NaN or infinite");
    if (!used_by_calibration(name)) continue;
    const robot::JointLimits limits = robot::joint_limits(static_cast<robot::Joint>(*index));
    if (value < limits.lower_rad - kJointRangeToleranceRad ||
        value > limits.upper_rad + kJointRangeToleranceRad) {
      bad(source, label, field,
          "joint '" + name + "' reads " + fmt_deg(value) + ", outside its range " +
              fmt_deg(limits.lower_rad) + " .. " + fmt_deg(limits.upper_rad) + " by more than the " +
              fmt_deg(kJointRangeToleranceRad) + " an offset may explain");
    }
  }
}

void check_corners(const CalibrationSample& s, const std::string& source, const std::string& label) {
  if (s.corners.size() > kMaxCornersPerSample) {
    bad(source, label, "corners",
        std::to_string(s.corners.size()) + " corners, more than the limit of " +
            std::to_string(kMaxCornersPerSample));
  }
  std::set<int> seen;
  for (std::size_t k = 0; k < s.corners.size(); ++k) {
    const CornerObservation& c = s.corners[k];
    const std::string field = "corners[" + std::to_string(k) + "]";
    if (c.id < 0) bad(source, label, field + ".id", "corner id " + std::to_string(c.id) + " is negative");
    if (!seen.insert(c.id).second) {
      bad(source, label, field + ".id", "corner id " + std::to_string(c.id) + " appears twice");
    }
    for (int axis = 0; axis < 2; ++axis) {
      if (!std::isfinite(c.uv_px[axis])) {
        bad(source, label, field + (axis == 0 ? ".u_px" : ".v_px"),
            "corner " + std::to_string(c.id) + " has a NaN or infinite pixel");
      }
    }
  }
}

}  // namespace

std::string sample_label(std::size_t index, const std::string& id) {
  return "sample " + std::to_string(index) + " ('" + id + "')";
}

std::string samples_source(const SampleSet& set) {
  if (!set.source.empty()) return set.source;
  return "samples of robot '" + set.robot_id + "'";
}

void check_corner_in_image(const CornerObservation& c, std::size_t k, int width_px, int height_px,
                           const std::string& source, const std::string& label) {
  const double margin_u = kCornerOutsideImageFraction * width_px;
  const double margin_v = kCornerOutsideImageFraction * height_px;
  const bool inside = c.uv_px.x() >= -margin_u && c.uv_px.x() <= width_px - 1 + margin_u &&
                      c.uv_px.y() >= -margin_v && c.uv_px.y() <= height_px - 1 + margin_v;
  if (!inside) {
    bad(source, label, "corners[" + std::to_string(k) + "]",
        "corner " + std::to_string(c.id) + " at (" + std::to_string(c.uv_px.x()) + ", " +
            std::to_string(c.uv_px.y()) + ") px is far outside the " + std::to_string(width_px) + " x " +
            std::to_string(height_px) + " image");
  }
}

void check_sample(const CalibrationSample& s, std::size_t index, const std::string& source) {
  const std::string label = sample_label(index, s.id);
  if (s.id.empty()) bad(source, label, "id", "is empty");
  check_joints(s, source, label);
  if (s.inertial) {
    for (const double angle : {s.inertial->roll_rad, s.inertial->pitch_rad}) {
      if (!std::isfinite(angle)) bad(source, label, "inertial_rad", "inertial angle is NaN or infinite");
      if (std::abs(angle) > kMaxInertialAngleRad) {
        bad(source, label, "inertial_rad",
            "inertial angle " + fmt_deg(angle) + " beyond +-" + fmt_deg(kMaxInertialAngleRad));
      }
    }
  }
  if (s.image_width_px != 0 || s.image_height_px != 0) {
    if (s.image_width_px <= 0 || s.image_height_px <= 0 || s.image_width_px > kMaxImageSidePx ||
        s.image_height_px > kMaxImageSidePx) {
      bad(source, label, "image_size_px",
          "bad image size " + std::to_string(s.image_width_px) + " x " + std::to_string(s.image_height_px) +
              " (each side 1 .. " + std::to_string(kMaxImageSidePx) + " px)");
    }
  }
  check_corners(s, source, label);
  if (s.image_width_px > 0 && s.image_height_px > 0) {
    for (std::size_t k = 0; k < s.corners.size(); ++k) {
      check_corner_in_image(s.corners[k], k, s.image_width_px, s.image_height_px, source, label);
    }
  }
}

void check_sample_set(const SampleSet& set) {
  const std::string source = samples_source(set);
  if (set.samples.size() > kMaxSamples) {
    throw util::InputError(source, "samples",
                           std::to_string(set.samples.size()) + " samples, more than the limit of " +
                               std::to_string(kMaxSamples));
  }
  for (std::size_t i = 0; i < set.samples.size(); ++i) check_sample(set.samples[i], i, source);

  // A repeated sample: the same id, or the same measurement (camera, every joint reading and every
  // corner, in any order) under another id.
  using Corner = std::tuple<int, double, double>;
  using Content = std::tuple<std::string, std::map<std::string, double>, std::vector<Corner>>;
  std::map<std::string, std::size_t> by_id;
  std::map<Content, std::size_t> by_content;
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const CalibrationSample& s = set.samples[i];
    const std::string label = sample_label(i, s.id);
    const auto [id_at, new_id] = by_id.emplace(s.id, i);
    if (!new_id) {
      bad(source, label, "id",
          "sample id '" + s.id + "' already used by sample " + std::to_string(id_at->second));
    }
    std::vector<Corner> corners;
    for (const CornerObservation& c : s.corners) corners.emplace_back(c.id, c.uv_px.x(), c.uv_px.y());
    std::sort(corners.begin(), corners.end());
    const auto [content_at, new_content] =
        by_content.emplace(Content{s.camera, s.joint_angles_rad, std::move(corners)}, i);
    if (!new_content) {
      const std::size_t first = content_at->second;
      bad(source, label, "",
          "repeats " + sample_label(first, set.samples[first].id) +
              " (identical joint readings and corners): a repeated sample counts twice and makes the "
              "standard deviations too small");
    }
  }
}

}  // namespace naoloop::calibration
