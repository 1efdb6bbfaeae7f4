#include "calibration/station/session_store.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "calibration/offsets/robot_offsets.h"
#include "calibration/vision/image_file.h"
#include "calibration/wire/calibration_codec.h"
#include "platform/dds/json_codec.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"
#include "platform/util/safe_name.h"

namespace naoloop::station {
namespace {

// An id that names a folder of the station (sessions/<robot>/<session>) must be one safe component.
const std::string& checked_name(const std::string& id, const char* field) {
  util::require_safe_name(id, "calibration session", field);
  return id;
}

namespace fs = std::filesystem;
using nlohmann::json;

}  // namespace

SessionStore::SessionStore(const std::string& station_dir, const std::string& robot_id,
                           const std::string& session_id)
    : dir_((fs::path(station_dir) / "sessions" / checked_name(robot_id, "robot_id") /
            checked_name(session_id, "session_id"))
               .string()),
      robot_id_(robot_id) {
  fs::create_directories(fs::path(dir_) / "wire");
  for (const auto& entry : fs::directory_iterator(fs::path(dir_) / "wire")) {
    if (entry.path().extension() != ".json") continue;
    try {
      std::ifstream in(entry.path());
      const msg::CalibrationSample sample =
          dds::calibration_sample_from_json(json::parse(in), entry.path().string());
      wire::to_calibration_sample(sample);  // refuses what the solver's types cannot hold
      samples_[sample.sample_index()] = sample;
    } catch (const std::exception& e) {
      std::cerr << "session store: skipping " << entry.path() << ": " << e.what() << "\n";
    }
  }
}

void SessionStore::add(const msg::CalibrationSample& sample) {
  wire::to_calibration_sample(sample);  // refused before it is stored: a corner id past an int
  char name[32];
  std::snprintf(name, sizeof(name), "%04u.json", sample.sample_index());
  offsets::write_atomically((fs::path(dir_) / "wire" / name).string(), dds::to_json(sample).dump(1) + "\n");
  samples_[sample.sample_index()] = sample;
}

calibration::SampleSet SessionStore::sample_set() const {
  calibration::SampleSet set;
  set.robot_id = robot_id_;
  for (const auto& [index, sample] : samples_) {
    set.samples.push_back(wire::to_calibration_sample(sample));
    if (has_image(index)) set.samples.back().image_path = fs::relative(image_path(index), dir_).string();
  }
  return set;
}

std::string SessionStore::image_path(std::uint32_t index) const {
  char name[32];
  std::snprintf(name, sizeof(name), "%04u.png", index);
  return (fs::path(dir_) / "images" / name).string();
}

bool SessionStore::has_image(std::uint32_t index) const { return fs::exists(image_path(index)); }

void SessionStore::add_image(std::uint32_t index, const cv::Mat& image) {
  std::vector<unsigned char> png;
  if (image.empty() || !cv::imencode(".png", image, png)) {
    throw std::runtime_error("cannot encode the image of sample " + std::to_string(index) + " as PNG");
  }
  fs::create_directories(fs::path(dir_) / "images");
  offsets::write_atomically(image_path(index), std::string(png.begin(), png.end()));
}

cv::Mat SessionStore::image(std::uint32_t index) const {
  if (!has_image(index)) return {};
  return vision::read_image_file(image_path(index));  // a damaged file: util::InputError
}

void SessionStore::set_before(const BeforeOffsets& before) {
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (int p = 0; p < calibration::kNumParams; ++p)
    params[calibration::kParamNames[p]] = before.params_rad[p];
  const nlohmann::ordered_json doc = {{"label", before.label}, {"params_rad", params}};
  offsets::write_atomically((fs::path(dir_) / "before.json").string(), doc.dump(1) + "\n");
}

std::optional<BeforeOffsets> SessionStore::before() const {
  const fs::path path = fs::path(dir_) / "before.json";
  if (!fs::exists(path)) return std::nullopt;
  try {
    std::ifstream in(path);
    const json doc = json::parse(in);
    BeforeOffsets out;
    out.label = doc.at("label").get<std::string>();
    for (const auto& [name, value] : doc.at("params_rad").items()) {
      if (const auto p = calibration::param_from_name(name)) out.params_rad[*p] = value.get<double>();
    }
    return out;
  } catch (const std::exception& e) {
    std::cerr << "session store: ignoring " << path << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

calibration::SampleSet read_session_samples(const std::string& session_dir) {
  const fs::path dir = fs::absolute(session_dir).lexically_normal();
  const fs::path folder = dir.filename().empty() ? dir.parent_path() : dir;  // a trailing slash
  const fs::path sessions = folder.parent_path().parent_path();
  if (!fs::is_directory(folder / "wire") || sessions.filename() != "sessions") {
    throw util::InputError(
        session_dir, "", "not a stored calibration session (<station_dir>/sessions/<robot>/<session>/wire/)");
  }
  const SessionStore store(sessions.parent_path().string(), folder.parent_path().filename().string(),
                           folder.filename().string());
  if (store.samples().empty()) throw util::InputError(session_dir, "", "the session holds no sample");
  calibration::SampleSet set = store.sample_set();
  set.source = session_dir;
  return set;
}

std::string latest_session(const std::string& station_dir, const std::string& robot_id) {
  checked_name(robot_id, "robot_id");
  const fs::path robot_dir = fs::path(station_dir) / "sessions" / robot_id;
  if (!fs::is_directory(robot_dir)) return "";
  std::vector<std::string> sessions;
  for (const auto& entry : fs::directory_iterator(robot_dir)) {
    if (entry.is_directory()) sessions.push_back(entry.path().filename().string());
  }
  if (sessions.empty()) return "";
  return *std::max_element(sessions.begin(), sessions.end());  // ids start with a sortable time stamp
}

}  // namespace naoloop::station
