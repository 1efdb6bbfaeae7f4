#include "motion/match_sim/match_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "calibration/core/parameters.h"
#include "calibration/core/settings.h"
#include "calibration/station/calibration_session.h"
#include "calibration/station/session_output.h"
#include "motion/match_sim/world_image_publisher.h"
#include "motion/match_world/world_cameras.h"
#include "platform/dds/messages.h"
#include "platform/kinematics/nao_model.h"
#include "platform/launch/executable_dir.h"
#include "platform/util/child_watch.h"
#include "platform/util/config_dir.h"

namespace naoloop::match_sim {
namespace {

namespace fs = std::filesystem;

constexpr char kStationId[] = "sim-match-station";
constexpr double kRigRateHz = 100.0;  // the rig robot's motion cycles (naoloop-sensing --rate-hz)

// The hidden parameters file of the rig robot (rig::load_hidden_parameters' format); only the rig's
// naoloop-sensing reads it.
void write_hidden_file(const std::string& path, const calibration::ParamVector& hidden) {
  std::ofstream out(path);
  out << "# hidden parameters of the match world's robot (test rig only)\noffsets_deg:\n";
  for (int p = 0; p < calibration::kNumParams; ++p) {
    char line[96];
    std::snprintf(line, sizeof(line), "  %s: %.12f\n", calibration::kParamNames[p],
                  hidden[static_cast<std::size_t>(p)] * 180.0 / M_PI);
    out << line;
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

// The first and the last motion cycle of one robot heard on naoloop/joint_state.
class CycleSpan {
 public:
  CycleSpan(dds::Participant& participant, std::string robot)
      : robot_(std::move(robot)),
        reader_(participant, dds::topics::kJointState, [this](const msg::JointState& m, const auto&) {
          if (m.robot_id() != robot_) return;
          std::lock_guard<std::mutex> lock(mutex_);
          if (!first_) first_ = m.sequence_number();
          last_ = std::max(last_, m.sequence_number());
        }) {}

  double seconds() {
    std::lock_guard<std::mutex> lock(mutex_);
    return first_ ? static_cast<double>(last_ - *first_) / kRigRateHz : 0.0;
  }

 private:
  std::string robot_;
  std::mutex mutex_;
  std::optional<std::uint64_t> first_;
  std::uint64_t last_ = 0;
  dds::JointStateReader reader_;
};

// The calibration rig's robot k: its marker detection, then the template robot with the world's
// robot k's hidden parameters. Stopped (SIGINT, 5 s, then SIGKILL) by the destructor.
class RigRobot {
 public:
  RigRobot(const std::string& bin, const std::string& id, const fs::path& dir, const launch::ChildDds& dds)
      : detection_(launch::MarkerDetectionLaunch{id, dds}.argv(bin), false),
        sensing_(sensing_launch(id, dir, dds).argv(bin), false) {
    watch_.add(id + " naoloop-marker-detection (calibration rig)", detection_);
    watch_.add(id + " naoloop-sensing --backend sim (calibration rig)", sensing_);
  }
  ~RigRobot() {
    for (auto* child : {&sensing_, &detection_}) {
      if (child->running()) child->stop(2, std::chrono::milliseconds(5000));
    }
  }
  RigRobot(const RigRobot&) = delete;
  RigRobot& operator=(const RigRobot&) = delete;

  std::optional<std::string> ended() { return watch_.first_ended(); }

 private:
  static launch::SensingLaunch sensing_launch(const std::string& id, const fs::path& dir,
                                              const launch::ChildDds& dds) {
    launch::SensingLaunch s;
    s.robot = id;
    s.backend = "sim";
    s.hidden_file = (dir / "hidden.yaml").string();
    s.config_dir = (dir / "robot").string();  // where it stores the offsets it is given
    s.rate_hz = kRigRateHz;
    s.image_width = "640";
    s.image_height = "480";
    s.backlash_deg = 0.0;
    s.dds = dds;
    return s;
  }

  util::ChildProcess detection_;
  util::ChildProcess sensing_;
  util::ChildWatch watch_;
};

// The judge's comparison, per camera: the angle between the orientation in the torso the robot's
// software believes (the estimated head offsets on true encoders, the estimated correction) and the
// true one (the hidden correction), head at zero; the larger of the two cameras, degrees. Each
// parameter alone is less certain (a camera's pitch trades against HeadPitch's offset).
double camera_error_deg(const msg::CalibrationOffsets& result, const calibration::ParamVector& hidden) {
  calibration::ParamVector estimate{};
  for (const auto& p : result.parameters()) {
    if (const auto index = calibration::param_from_name(p.name())) {
      estimate[static_cast<std::size_t>(*index)] = p.value_rad();
    }
  }
  static const kinematics::NaoModel nao = kinematics::NaoModel::load_default();
  const double head_true_rad[2] = {0.0, 0.0};
  const double head_believed_rad[2] = {estimate[calibration::kHeadYaw], estimate[calibration::kHeadPitch]};
  double worst_rad = 0.0;
  for (const kinematics::CameraId camera : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
    const Eigen::Matrix3d believed =
        nao.optical_in_torso(camera, head_believed_rad,
                             calibration::camera_correction(estimate.data(), camera))
            .rotation;
    const Eigen::Matrix3d truth =
        nao.optical_in_torso(camera, head_true_rad, calibration::camera_correction(hidden.data(), camera))
            .rotation;
    worst_rad = std::max(worst_rad, Eigen::AngleAxisd(truth.transpose() * believed).angle());
  }
  return worst_rad * 180.0 / M_PI;
}

std::vector<pose_planning::PlannedPose> dense_plan() {
  const auto setup = calibration::CalibrationSetup::load_default();
  return station::load_pose_plan(setup, util::config_path("calibration/poses_dense.yaml"));
}

}  // namespace

MatchCalibrationStation::MatchCalibrationStation(const MatchCalibrationConfig& config)
    : config_(config), bin_(launch::executable_dir()) {
  fs::remove_all(config_.work_dir);  // a fresh archive: no offsets of an earlier run
  fs::create_directories(config_.work_dir);
  launch::CalibrationSolverLaunch solver{(fs::path(config_.work_dir) / "station").string(), kStationId,
                                         config_.dds};
  solver_ = std::make_unique<util::ChildProcess>(solver.argv(bin_), false);
}

MatchCalibrationStation::~MatchCalibrationStation() { stop(); }

std::string MatchCalibrationStation::ended() {
  if (!solver_ || solver_->running()) return "";
  return "station naoloop-calibration-solver: " + solver_->how_it_ended();
}

void MatchCalibrationStation::stop() {
  if (solver_ && solver_->running()) solver_->stop(2, std::chrono::milliseconds(5000));
}

MatchCalibrationResult MatchCalibrationStation::calibrate_team(dds::Participant& participant,
                                                               const util::StopSignal& stop) {
  MatchCalibrationResult result;
  for (int k = 1; k <= config_.robots && !result.interrupted; ++k) {
    result.robots.push_back(calibrate(participant, k, stop, result.interrupted));
    const RobotCalibration& r = result.robots.back();
    result.seconds += r.seconds;
    if (r.accepted) ++result.robots_accepted;
    std::cout << "calibration " << r.id << ": " << (r.accepted ? "accepted" : "NOT accepted") << " ("
              << r.verdict << ") in " << r.seconds << " s simulated, " << r.samples << " samples\n"
              << std::flush;
  }
  return result;
}

RobotCalibration MatchCalibrationStation::calibrate(dds::Participant& participant, int robot,
                                                    const util::StopSignal& stop, bool& interrupted) {
  RobotCalibration r;
  r.id = robot_id(robot);
  const fs::path dir = fs::path(config_.work_dir) / r.id;
  fs::create_directories(dir);
  const calibration::ParamVector hidden = match_world::hidden_parameters(config_.seed, robot - 1);
  write_hidden_file((dir / "hidden.yaml").string(), hidden);

  station::SessionOptions session;
  session.robot_id = r.id;
  session.poses = dense_plan();
  session.apply = true;
  session.keep_images = false;
  session.approach_rad = config_.approach_rad;
  session.station_dir = (fs::path(config_.work_dir) / "station").string();
  session.station_id = kStationId;
  session.progress = [&r](const std::string& line) {
    std::cout << "  " << r.id << ": " << line << "\n" << std::flush;
  };
  CycleSpan cycles(participant, r.id);
  RigRobot rig(bin_, r.id, dir, config_.dds);
  session.check = [this, &rig] {
    if (auto gone = rig.ended()) throw util::ChildEnded(*gone);
    if (const std::string gone = ended(); !gone.empty()) throw util::ChildEnded(gone);
  };
  try {
    const station::SessionOutcome outcome = station::run_calibration_session(participant, session, stop);
    r.accepted = outcome.result.accepted() && outcome.applied;
    r.verdict = outcome.applied || !outcome.result.accepted() ? outcome.result.verdict()
                                                              : "the robot did not confirm the offsets";
    r.samples = outcome.samples;
    r.retaken = outcome.retaken;
    r.rms_reprojection_px = outcome.result.rms_reprojection_px();
    r.camera_error_deg = camera_error_deg(outcome.result, hidden);
  } catch (const station::SessionInterrupted&) {
    interrupted = true;
    r.verdict = "interrupted";
  } catch (const std::exception& e) {
    r.verdict = e.what();
  }
  r.seconds = cycles.seconds();
  return r;
}

nlohmann::ordered_json calibration_json(const std::string& mode, const MatchCalibrationResult& result) {
  nlohmann::ordered_json j = {
      {"mode", mode}, {"seconds", result.seconds}, {"robots_accepted", result.robots_accepted}};
  if (mode == "none") return j;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const RobotCalibration& r : result.robots) {
    robots.push_back({{"id", r.id},
                      {"accepted", r.accepted},
                      {"verdict", r.verdict},
                      {"seconds", r.seconds},
                      {"samples", r.samples},
                      {"retaken", r.retaken},
                      {"rms_reprojection_px", r.rms_reprojection_px},
                      {"camera_error_deg", r.camera_error_deg}});
  }
  j["robots"] = robots;
  return j;
}

}  // namespace naoloop::match_sim
