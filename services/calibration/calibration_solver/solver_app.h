// The calibration solver service (runs on the station).
//
// READS   naoloop/calibration_sample   (durable, reliable): stored on disk as they arrive (SessionStore)
//         naoloop/calibration_command  FINISH of a session this station commanded: solve its samples
//         naoloop/calibration_offsets  offsets pushed by other station tools: adopted into the archive
// WRITES  naoloop/calibration_result   every solve's result (accepted or not), keyed by robot
//         naoloop/calibration_offsets  accepted results that were to be applied; on start, the latest
//                                      archived offsets of every robot (durable: robots that join
//                                      later receive theirs)
//         naoloop/calibration_status   source "solver": solving, done, failed
// PARAMETERS
//   station_dir   sessions and the offsets archive ($NAOLOOP_STATION_DIR or ~/.naoloop/station)
//   station_id    identity written into every result; only samples and FINISH commands of this
//                 station's sessions are stored and solved (another station's are ignored)
//   settings      calibration settings file (config/calibration/default.yaml)
#pragma once

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "calibration/core/settings.h"
#include "calibration/offsets/offsets_archive.h"
#include "calibration/station/session_store.h"
#include "platform/dds/messages.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"

namespace naoloop::calibration_solver {

struct SolverConfig {
  std::string station_dir;  // empty: offsets::default_station_dir()
  std::string station_id = offsets::default_station_id();
  std::string settings_file;  // empty: the default settings
  double duration_s = 0.0;
};

class SolverApp final : public util::Application {
 public:
  SolverApp(const dds::DdsOptions& dds_options, const SolverConfig& config);
  // Solves until stop() (or duration_s); says on stderr how many solves it did.
  void run() override;
  void stop() override;

 private:
  std::uint64_t solve_until_stopped();  // returns the solves done
  // True for a session this station commanded; reports another station's session once. Under mutex_.
  bool owned(const std::string& robot, const std::string& session, const std::string& station);
  void on_sample(const msg::CalibrationSample& sample);
  void on_command(const msg::CalibrationCommand& command);
  void on_offsets(const msg::CalibrationOffsets& offsets);
  void solve(const msg::CalibrationCommand& finish);
  void publish_status(const std::string& robot, const std::string& session, msg::CalibrationState state,
                      const std::string& message, std::uint32_t samples);
  station::SessionStore& store(const std::string& robot, const std::string& session);

  SolverConfig config_;
  util::StopSignal stop_;
  calibration::CalibrationSetup setup_;
  calibration::CalibrationSettings settings_;
  offsets::OffsetsArchive archive_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<station::SessionStore>> sessions_;
  std::deque<msg::CalibrationCommand> pending_;     // FINISH commands waiting for a solve
  std::map<std::string, std::uint32_t> published_;  // latest version on offsets_writer_, per robot
  std::set<std::pair<std::string, std::string>>
      foreign_;  // (robot, session) of other stations, reported once

  dds::Participant participant_;
  dds::CalibrationOffsetsWriter result_writer_;
  dds::CalibrationOffsetsWriter offsets_writer_;
  dds::CalibrationStatusWriter status_writer_;
  dds::CalibrationSampleReader sample_reader_;
  dds::CalibrationCommandReader command_reader_;
  dds::CalibrationOffsetsReader offsets_reader_;
};

}  // namespace naoloop::calibration_solver
