#include "solver_app.h"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "calibration/core/backlash_solve.h"
#include "calibration/station/station_conversions.h"
#include "calibration/wire/calibration_codec.h"
#include "platform/util/clock.h"

namespace naoloop::calibration_solver {
namespace {

using util::now_ns;

std::string station_dir(const SolverConfig& config) {
  return config.station_dir.empty() ? offsets::default_station_dir() : config.station_dir;
}

}  // namespace

SolverApp::SolverApp(const dds::DdsOptions& dds_options, const SolverConfig& config)
    : config_(config),
      setup_(calibration::CalibrationSetup::load_default()),
      settings_(config.settings_file.empty() ? calibration::load_default_settings()
                                             : calibration::load_settings(config.settings_file)),
      archive_(station_dir(config) + "/offsets"),
      participant_(dds_options, "calibration_solver/" + config.station_id),
      result_writer_(participant_, dds::topics::kCalibrationResult),
      offsets_writer_(participant_, dds::topics::kCalibrationOffsets),
      status_writer_(participant_, dds::topics::kCalibrationStatus),
      sample_reader_(participant_, dds::topics::kCalibrationSample,
                     [this](const msg::CalibrationSample& s, const auto&) { on_sample(s); }),
      command_reader_(participant_, dds::topics::kCalibrationCommand,
                      [this](const msg::CalibrationCommand& c, const auto&) { on_command(c); }),
      offsets_reader_(participant_, dds::topics::kCalibrationOffsets,
                      [this](const msg::CalibrationOffsets& o, const auto&) { on_offsets(o); }) {
  // Keep every robot's latest offsets on the durable topic.
  for (const auto& robot : archive_.robots()) {
    if (auto latest = archive_.latest(robot)) {
      published_[robot] = latest->version;  // before the write: on_offsets hears our own samples
      offsets_writer_.write(wire::to_message(*latest));
    }
  }
}

station::SessionStore& SolverApp::store(const std::string& robot, const std::string& session) {
  auto& slot = sessions_[{robot, session}];
  if (!slot) slot = std::make_unique<station::SessionStore>(station_dir(config_), robot, session);
  return *slot;
}

bool SolverApp::owned(const std::string& robot, const std::string& session, const std::string& station) {
  if (station == config_.station_id) return true;
  if (foreign_.insert({robot, session}).second) {
    std::cerr << "naoloop-calibration-solver: ignoring session " << session << " of " << robot
              << ": commanded by station '" << station << "', not by this station ('" << config_.station_id
              << "')\n";
  }
  return false;
}

void SolverApp::on_sample(const msg::CalibrationSample& sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!owned(sample.robot_id(), sample.session_id(), sample.station_id())) return;
  try {
    store(sample.robot_id(), sample.session_id()).add(sample);
  } catch (const std::exception& e) {
    std::cerr << "naoloop-calibration-solver: cannot store sample " << sample.sample_index() << " of "
              << sample.robot_id() << ": " << e.what() << "\n";
  }
}

void SolverApp::on_command(const msg::CalibrationCommand& command) {
  if (command.action() != msg::ACTION_FINISH) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!owned(command.robot_id(), command.session_id(), command.station_id())) return;
  pending_.push_back(command);
  wake_.notify_one();
}

void SolverApp::on_offsets(const msg::CalibrationOffsets& message) {
  try {
    const auto received = wire::from_message(message);
    bool republish = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (archive_.adopt(received)) {
        std::cerr << "naoloop-calibration-solver: adopted offsets version " << received.version << " of "
                  << received.robot_id << " from " << received.station_id << "\n";
      }
      // Adopted now, or stored in this archive by its publisher (`naoloop offsets push` on this
      // station): the archive's latest stays on the durable topic after its publisher has gone.
      const auto latest = archive_.latest(received.robot_id);
      auto& published = published_[received.robot_id];
      if (latest && latest->version == received.version && received.version > published) {
        published = received.version;
        republish = true;
      }
    }
    // Outside the lock: Fast DDS delivers our own sample to our own reader in this thread, and
    // that callback takes the lock again.
    if (republish) offsets_writer_.write(message);
  } catch (const std::exception& e) {
    std::cerr << "naoloop-calibration-solver: ignoring offsets of " << message.robot_id() << ": " << e.what()
              << "\n";
  }
}

void SolverApp::publish_status(const std::string& robot, const std::string& session,
                               msg::CalibrationState state, const std::string& message,
                               std::uint32_t samples) {
  msg::CalibrationStatus status;
  status.robot_id(robot);
  status.session_id(session);
  status.source("solver");
  status.state(state);
  status.samples_done(samples);
  status.samples_total(samples);
  status.message(message);
  status.stamp_ns(now_ns());
  status_writer_.write(status);
}

void SolverApp::solve(const msg::CalibrationCommand& finish) {
  const std::string robot = finish.robot_id();
  const std::string session = finish.session_id();
  calibration::SampleSet samples;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    samples = store(robot, session).sample_set();
  }
  const auto count = static_cast<std::uint32_t>(samples.samples.size());
  publish_status(robot, session, msg::STATE_SOLVING, "solving " + std::to_string(count) + " samples", count);
  std::cerr << "naoloop-calibration-solver: solving session " << session << " of " << robot << " (" << count
            << " samples)\n";
  try {
    // Samples from both approach directions (a --measure-backlash session): backlash estimated too.
    calibration::CalibrationResult result = calibration::calibrate_with_backlash(
        setup_, samples, settings_, calibration::default_backlash_settings());
    result.robot_id = robot;
    offsets::RobotOffsets offsets = station::to_robot_offsets(result, session, config_.station_id, count);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // Numbered as the robot's next version whether applied or not, so versions stay unique.
      if (finish.apply_offsets() && offsets.accepted) {
        offsets = archive_.store_next(offsets);
      } else {
        const auto last = archive_.latest(robot);
        offsets.version = last ? last->version : 0;
      }
    }
    result_writer_.write(wire::to_message(offsets));
    if (finish.apply_offsets() && offsets.accepted) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        published_[robot] = std::max(published_[robot], offsets.version);
      }
      offsets_writer_.write(wire::to_message(offsets));
    }
    publish_status(robot, session, offsets.accepted ? msg::STATE_DONE : msg::STATE_FAILED, offsets.verdict,
                   count);
    std::cerr << "naoloop-calibration-solver: " << robot << " " << offsets.verdict << ", rms "
              << result.rms_px << " px\n";
  } catch (const std::exception& e) {
    publish_status(robot, session, msg::STATE_FAILED, e.what(), count);
    std::cerr << "naoloop-calibration-solver: session " << session << " of " << robot << ": " << e.what()
              << "\n";
  }
}

void SolverApp::run() {
  std::cerr << "naoloop-calibration-solver: ready\n";
  const auto solves = solve_until_stopped();
  std::cerr << "naoloop-calibration-solver: stopped after " << solves << " solves\n";
}

void SolverApp::stop() {
  stop_.request();
  wake_.notify_all();
}

std::uint64_t SolverApp::solve_until_stopped() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::uint64_t solves = 0;
  while (!stop_.requested()) {
    if (config_.duration_s > 0.0 && Clock::now() - start >= std::chrono::duration<double>(config_.duration_s))
      break;
    msg::CalibrationCommand finish;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(50), [this] { return !pending_.empty(); });
      if (pending_.empty()) continue;
      finish = pending_.front();
      pending_.pop_front();
    }
    // Samples written just before FINISH may still be on their way: let them land.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    solve(finish);
    ++solves;
  }
  return solves;
}

}  // namespace naoloop::calibration_solver
