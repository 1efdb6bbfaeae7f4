#include "localization/percepts/percept_models_file.h"

#include "platform/config/yaml_fields.h"
#include "platform/util/config_dir.h"

namespace naoloop::percepts {
namespace {

using config::Fields;
using config::Range;

const Range kAngle = Range::closed(0.0, 1.0);

template <std::size_t N>
std::array<double, N> angles(const Fields& f, const std::string& key) {
  const std::vector<double> v = f.numbers(key, N, N, kAngle);
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

PerceptModels read(const config::YamlFile& file) {
  const Fields root = file.root();
  root.allow_only({"calibration_aware", "fixed", "intersection_orientation_stddev_rad"});
  PerceptModels m;
  const Fields aware = root.map("calibration_aware");
  aware.allow_only({"pixel_stddev_px", "tilt_estimate_stddev_rad", "min_stddev_m", "uncalibrated"});
  m.calibration_aware.pixel_stddev_px = aware.number("pixel_stddev_px", Range::closed(0.0, 100.0));
  m.calibration_aware.tilt_estimate_stddev_rad = angles<2>(aware, "tilt_estimate_stddev_rad");
  m.calibration_aware.min_stddev_m = aware.number("min_stddev_m", Range::closed(0.0, 1.0));
  const Fields u = aware.map("uncalibrated");
  u.allow_only({"camera_top_stddev_rad", "camera_bottom_stddev_rad", "inertial_stddev_rad"});
  m.calibration_aware.uncalibrated.camera_top_stddev_rad = angles<3>(u, "camera_top_stddev_rad");
  m.calibration_aware.uncalibrated.camera_bottom_stddev_rad = angles<3>(u, "camera_bottom_stddev_rad");
  m.calibration_aware.uncalibrated.inertial_stddev_rad = angles<2>(u, "inertial_stddev_rad");
  const Fields fixed = root.map("fixed");
  fixed.allow_only({"pixel_stddev_px", "torso_rotation_stddev_rad", "min_stddev_m"});
  m.fixed.pixel_stddev_px = fixed.number("pixel_stddev_px", Range::closed(0.0, 100.0));
  m.fixed.torso_rotation_stddev_rad = angles<2>(fixed, "torso_rotation_stddev_rad");
  m.fixed.min_stddev_m = fixed.number("min_stddev_m", Range::closed(0.0, 1.0));
  m.intersection_orientation_stddev_rad =
      root.number("intersection_orientation_stddev_rad", Range::positive(1.0));
  return m;
}

}  // namespace

PerceptModels load_percept_models(const std::string& path) {
  return read(config::YamlFile::load(path.empty() ? default_percept_models_path() : path));
}

PerceptModels parse_percept_models(const std::string& text, const std::string& source) {
  return read(config::YamlFile::parse(text, source));
}

std::string default_percept_models_path() { return util::config_path("localization/percept_models.yaml"); }

}  // namespace naoloop::percepts
