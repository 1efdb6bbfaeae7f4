#include "calibration/core/samples.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "calibration/core/sample_checks.h"
#include "platform/config/json_integer.h"
#include "platform/util/angles.h"
#include "platform/util/input_error.h"

namespace naoloop::calibration {
namespace {

using nlohmann::json;

// `where` is the file, then the sample and the field when known ("a.json: sample 2 ('s02') corner 4").
[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw util::InputError(where, "", what);
}

void check_count(std::size_t count, std::size_t limit, const std::string& where, const std::string& what) {
  if (count > limit) {
    fail(where, std::to_string(count) + " " + what + ", more than the limit of " + std::to_string(limit));
  }
}

double number(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) fail(where, "missing '" + key + "'");
  if (!j[key].is_number()) fail(where, "'" + key + "' is not a number");
  return j[key].get<double>();
}

// The document, or an InputError naming the place and the problem.
json parse_document(const std::string& text, const std::string& source_name) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    // nlohmann's text without its "[json.exception.parse_error.101] " tag: the place and the problem.
    const std::string what = e.what();
    const auto tag_end = what.rfind("[json.exception", 0) == 0 ? what.find("] ") : std::string::npos;
    fail(source_name, "not valid JSON: " + (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
  }
}

// Joint readings by name; a null (NaN is not JSON) reads as NaN so validation names it.
void parse_joint_angles(const json& js, const std::string& where, CalibrationSample& s) {
  if (!js.contains("joint_angles_rad") || !js["joint_angles_rad"].is_object())
    fail(where, "missing 'joint_angles_rad'");
  for (const auto& [name, value] : js["joint_angles_rad"].items()) {
    if (value.is_null()) {
      s.joint_angles_rad[name] = std::nan("");
    } else if (!value.is_number()) {
      fail(where, "joint '" + name + "' is not a number");
    } else {
      s.joint_angles_rad[name] = value.get<double>();
    }
  }
}

void parse_corners(const json& js, const std::string& where, CalibrationSample& s) {
  if (!js.contains("corners") || !js["corners"].is_array()) fail(where, "missing 'corners' array");
  check_count(js["corners"].size(), kMaxCornersPerSample, where + ": corners", "corners");
  for (std::size_t corner = 0; corner < js["corners"].size(); ++corner) {
    const json& jc = js["corners"][corner];
    if (!jc.contains("id")) fail(where, "a corner has no integer 'id'");
    CornerObservation c;
    c.id = config::json_integer<int>(jc["id"], where, "corners[" + std::to_string(corner) + "].id", 0,
                                     std::numeric_limits<int>::max());
    const std::string cw = where + " corner " + std::to_string(c.id);
    for (int k = 0; k < 2; ++k) {
      const char* key = k == 0 ? "u_px" : "v_px";
      if (jc.contains(key) && jc[key].is_null()) {
        c.uv_px[k] = std::nan("");
      } else {
        c.uv_px[k] = number(jc, key, cw);
      }
    }
    s.corners.push_back(c);
  }
}

CalibrationSample parse_sample(const json& js, int index, const std::string& source_name) {
  CalibrationSample s;
  s.id =
      js.contains("id") && js["id"].is_string() ? js["id"].get<std::string>() : "s" + std::to_string(index);
  const std::string where = source_name + ": sample " + std::to_string(index) + " ('" + s.id + "')";
  if (!js.contains("camera") || !js["camera"].is_string()) fail(where, "missing 'camera'");
  s.camera = js["camera"].get<std::string>();
  parse_joint_angles(js, where, s);
  if (js.contains("inertial_rad") && !js["inertial_rad"].is_null()) {
    const json& ji = js["inertial_rad"];
    s.inertial = InertialAngles{number(ji, "roll", where + " inertial_rad"),
                                number(ji, "pitch", where + " inertial_rad")};
  }
  if (js.contains("image_size_px")) {
    const json& size = js["image_size_px"];
    if (!size.is_array() || size.size() != 2) {
      fail(where, "'image_size_px' must be [width, height], each at most " + std::to_string(kMaxImageSidePx));
    }
    s.image_width_px = config::json_integer<int>(size[0], where, "image_size_px[0]", 0, kMaxImageSidePx);
    s.image_height_px = config::json_integer<int>(size[1], where, "image_size_px[1]", 0, kMaxImageSidePx);
  }
  if (js.contains("image") && js["image"].is_string()) s.image_path = js["image"].get<std::string>();
  if (js.contains("approach_sign")) {
    s.approach_sign = config::json_integer<int>(js["approach_sign"], where, "approach_sign", -1, 1);
  }
  parse_corners(js, where, s);
  return s;
}

// The simulated truth, when the file carries one.
void parse_truth(const json& root, const std::string& source_name, SampleSet& set) {
  if (!(root.contains("truth") && root["truth"].is_object() && root["truth"].contains("offsets_deg"))) return;
  ParamVector truth{};
  for (const auto& [name, value] : root["truth"]["offsets_deg"].items()) {
    const auto p = param_from_name(name);
    if (!p) fail(source_name, "truth: unknown parameter '" + name + "'");
    if (!value.is_number()) fail(source_name, "truth: '" + name + "' is not a number");
    truth[*p] = util::deg_to_rad(value.get<double>());
  }
  set.truth_rad = truth;
}

}  // namespace

SampleSet parse_samples_json(const std::string& text, const std::string& source_name) {
  const json root = parse_document(text, source_name);
  if (!root.is_object()) fail(source_name, "top level is not an object");
  if (root.value("format", std::string()) != kSamplesFormat) {
    fail(source_name, std::string("'format' must be \"") + kSamplesFormat + "\"");
  }
  // Compared as a JSON integer: get<int>() would take 4294967297 for 1.
  if (!root.contains("version") || !root["version"].is_number_integer() || root["version"] != json(1)) {
    fail(source_name, "'version' must be 1");
  }
  SampleSet set;
  if (!root.contains("robot_id") || !root["robot_id"].is_string()) fail(source_name, "missing 'robot_id'");
  set.robot_id = root["robot_id"].get<std::string>();
  set.source = source_name;
  if (!root.contains("samples") || !root["samples"].is_array()) fail(source_name, "missing 'samples' array");
  check_count(root["samples"].size(), kMaxSamples, source_name + ": samples", "samples");
  int index = 0;
  for (const json& js : root["samples"]) set.samples.push_back(parse_sample(js, index++, source_name));
  parse_truth(root, source_name, set);
  check_sample_set(set);
  return set;
}

SampleSet read_samples_file(const std::string& path) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kMaxSamplesFileBytes) {
    throw util::InputError(path, "",
                           std::to_string(bytes) + " bytes, more than the limit of " +
                               std::to_string(kMaxSamplesFileBytes) + " bytes of a samples file");
  }
  std::ifstream in(path);
  if (!in) throw util::InputError(path, "", "cannot open the samples file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_samples_json(text.str(), path);
}

std::string samples_to_json(const SampleSet& set) {
  json root;
  root["format"] = kSamplesFormat;
  root["version"] = 1;
  root["robot_id"] = set.robot_id;
  root["samples"] = json::array();
  for (const CalibrationSample& s : set.samples) {
    json js;
    js["id"] = s.id;
    js["camera"] = s.camera;
    js["joint_angles_rad"] = json::object();
    for (const auto& [name, value] : s.joint_angles_rad) js["joint_angles_rad"][name] = value;
    if (s.inertial) js["inertial_rad"] = {{"roll", s.inertial->roll_rad}, {"pitch", s.inertial->pitch_rad}};
    if (s.image_width_px > 0) js["image_size_px"] = {s.image_width_px, s.image_height_px};
    if (!s.image_path.empty()) js["image"] = s.image_path;
    if (s.approach_sign != 0) js["approach_sign"] = s.approach_sign;
    js["corners"] = json::array();
    for (const CornerObservation& c : s.corners) {
      js["corners"].push_back({{"id", c.id}, {"u_px", c.uv_px.x()}, {"v_px", c.uv_px.y()}});
    }
    root["samples"].push_back(js);
  }
  if (set.truth_rad) {
    json offsets = json::object();
    for (int i = 0; i < kNumParams; ++i) offsets[kParamNames[i]] = util::rad_to_deg((*set.truth_rad)[i]);
    root["truth"] = {{"offsets_deg", offsets}};
  }
  return root.dump(2);
}

void write_samples_file(const SampleSet& set, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::invalid_argument("cannot write samples file '" + path + "'");
  out << samples_to_json(set) << "\n";
}

}  // namespace naoloop::calibration
