// naoloop offsets list|show ID|push FILE|revert ID|history ID: the team's offsets, managed from the
// station. `history` reads the archive only: each joint's measured play per version (wear).
//
// The station's archive (offsets_archive.h) keeps every version of every robot; `push` and `revert`
// store a new version there and publish it on the durable offsets topic, where each robot's
// sensing service takes its own. `list` and `show` read what is live on DDS and in the archive;
// `list` also shows the version each robot reports it applies (its joint state). `push` refuses a
// file that is incomplete or inconsistent (offsets::from_yaml) before anything is stored or sent.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "calibration/core/backlash.h"
#include "calibration/offsets/offsets_archive.h"
#include "calibration/offsets/wear_history.h"
#include "calibration/report/wear_plot.h"
#include "calibration/wire/calibration_codec.h"
#include "calibration_commands.h"
#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/json_codec.h"
#include "platform/dds/messages.h"
#include "platform/util/clock.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::cli {
namespace {

struct OffsetsOptions {
  dds::DdsFlags dds;
  std::string archive_dir;
  std::string robot;
  std::string file;
  std::string station_id = offsets::default_station_id();
  double wait_s = 2.0;
  bool json = false;
  std::string plot;  // history --plot
};

std::string archive_dir(const OffsetsOptions& o) {
  return o.archive_dir.empty() ? offsets::default_station_dir() + "/offsets" : o.archive_dir;
}

using util::now_ns;

// The offsets a robot reports it applies (its joint state): version, station and stamp.
struct Applied {
  std::uint32_t version = 0;
  std::string station_id;
  std::uint64_t stamp_ns = 0;
};

// Latest offsets per robot heard on DDS within `wait_s` (SIGINT/SIGTERM: what was heard until
// then), and (with `applied`) what each robot that publishes joint state reports it applies.
std::map<std::string, msg::CalibrationOffsets> listen(const OffsetsOptions& o,
                                                      std::map<std::string, Applied>* applied = nullptr) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  std::map<std::string, msg::CalibrationOffsets> latest;
  dds::Participant participant(o.dds.resolve(), "naoloop-offsets");
  dds::CalibrationOffsetsReader reader(participant, dds::topics::kCalibrationOffsets);
  std::unique_ptr<dds::JointStateReader> joints;
  if (applied != nullptr)
    joints = std::make_unique<dds::JointStateReader>(participant, dds::topics::kJointState);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(o.wait_s * 1000));
  while (std::chrono::steady_clock::now() < deadline && !stop.requested()) {
    reader.wait_for_data(0.05);
    for (auto& m : reader.take()) {
      auto it = latest.find(m.robot_id());
      if (it == latest.end() || it->second.version() < m.version()) latest[m.robot_id()] = m;
    }
    if (joints) {
      for (const auto& j : joints->take()) {
        (*applied)[j.robot_id()] = {j.offsets_version(), j.offsets_station_id(), j.offsets_stamp_ns()};
      }
    }
  }
  return latest;
}

// True if the robot applies exactly the live offsets (not another station's of the same number).
bool applies_live(const Applied& a, const msg::CalibrationOffsets& live) {
  return a.version == live.version() && a.station_id == live.station_id() && a.stamp_ns == live.stamp_ns();
}

// Publishes and waits until every matched reader acknowledged (bounded by wait_s). SIGINT/SIGTERM
// end the wait for readers; the offsets are then written to those already matched.
void publish(const OffsetsOptions& o, const offsets::RobotOffsets& stored) {
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);
  dds::Participant participant(o.dds.resolve(), "naoloop-offsets");
  dds::CalibrationOffsetsWriter writer(participant, dds::topics::kCalibrationOffsets);
  // Give discovery a moment so robots already running are matched before the write.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(o.wait_s * 1000));
  while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
    if (stop.wait_for(std::chrono::milliseconds(20))) break;
  }
  if (!writer.write(wire::to_message(stored))) throw std::runtime_error("DDS refused the offsets sample");
  writer.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(o.wait_s));
  const int readers = writer.matched_readers();
  std::cout << "published offsets version " << stored.version << " of " << stored.robot_id << " to "
            << readers << " reader(s); stored in " << archive_dir(o) << "\n";
  if (readers == 0) {
    std::cerr << "naoloop offsets: no robot or station heard within " << o.wait_s
              << " s; the version is archived, and a calibration solver started on this archive publishes it "
                 "(or push again with a longer --wait-s)\n";
  }
}

int run_list(const OffsetsOptions& o) {
  offsets::OffsetsArchive archive(archive_dir(o));
  std::map<std::string, Applied> applied;
  const auto live = listen(o, &applied);
  std::map<std::string, std::pair<std::uint32_t, std::uint32_t>> rows;  // robot -> (live, archived)
  for (const auto& [robot, m] : live) rows[robot].first = m.version();
  for (const auto& [robot, a] : applied) rows[robot];
  for (const auto& robot : archive.robots()) {
    if (auto latest = archive.latest(robot)) rows[robot].second = latest->version;
  }
  if (o.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [robot, v] : rows) {
      nlohmann::json row = {{"robot_id", robot}, {"live_version", v.first}, {"archived_version", v.second}};
      const auto it = live.find(robot);
      if (it != live.end()) {
        row["station_id"] = it->second.station_id();
        row["verdict"] = it->second.verdict();
        row["rms_reprojection_px"] = it->second.rms_reprojection_px();
      }
      if (auto a = applied.find(robot); a != applied.end()) {
        row["applied_version"] = a->second.version;
        row["applied_station_id"] = a->second.station_id;
        row["applied_stamp_ns"] = a->second.stamp_ns;
        if (it != live.end()) row["applies_live"] = applies_live(a->second, it->second);
      }
      out.push_back(row);
    }
    std::cout << out.dump(2) << "\n";
    return kOk;
  }
  std::cout << std::left << std::setw(16) << "ROBOT" << std::setw(8) << "LIVE" << std::setw(10) << "ARCHIVED"
            << std::setw(10) << "APPLIED" << std::setw(14) << "STATION" << std::setw(10) << "RMS px"
            << "VERDICT\n";
  for (const auto& [robot, v] : rows) {
    auto it = live.find(robot);
    // The version the robot reports; "*" marks offsets other than the live ones under that number.
    std::string applied_text = "-";
    if (auto a = applied.find(robot); a != applied.end()) {
      applied_text = std::to_string(a->second.version);
      if (it != live.end() && a->second.version == it->second.version() &&
          !applies_live(a->second, it->second)) {
        applied_text += "*";
      }
    }
    std::cout << std::left << std::setw(16) << robot << std::setw(8)
              << (v.first ? std::to_string(v.first) : "-") << std::setw(10)
              << (v.second ? std::to_string(v.second) : "-") << std::setw(10) << applied_text << std::setw(14)
              << (it != live.end() ? it->second.station_id() : "") << std::setw(10) << std::fixed
              << std::setprecision(3) << (it != live.end() ? it->second.rms_reprojection_px() : 0.0)
              << (it != live.end() ? it->second.verdict() : "") << "\n";
  }
  return kOk;
}

int run_show(const OffsetsOptions& o) {
  const auto live = listen(o);
  if (auto it = live.find(o.robot); it != live.end()) {
    std::cout << (o.json ? dds::to_json(it->second).dump(2) + "\n"
                         : offsets::to_yaml(wire::from_message(it->second)));
    return kOk;
  }
  offsets::OffsetsArchive archive(archive_dir(o));
  if (auto latest = archive.latest(o.robot)) {
    std::cerr << "naoloop offsets: " << o.robot << " not heard on DDS; showing the archived version\n";
    std::cout << (o.json ? dds::to_json(wire::to_message(*latest)).dump(2) + "\n"
                         : offsets::to_yaml(*latest));
    return kOk;
  }
  std::cerr << "naoloop offsets: no offsets known for robot '" << o.robot << "'\n";
  return kFailed;
}

int run_push(const OffsetsOptions& o) {
  offsets::RobotOffsets loaded = offsets::load_offsets(o.file);
  loaded.station_id = o.station_id;
  loaded.stamp_ns = now_ns();
  offsets::OffsetsArchive archive(archive_dir(o));
  publish(o, archive.store_next(loaded));
  return kOk;
}

int run_revert(const OffsetsOptions& o) {
  offsets::OffsetsArchive archive(archive_dir(o));
  offsets::RobotOffsets reverted = archive.revert(o.robot);
  publish(o, reverted);
  std::cout << reverted.verdict << "\n";
  return kOk;
}

// Each joint's play per archived version, oldest first; the joints above the wear threshold marked.
int run_history(const OffsetsOptions& o) {
  constexpr double kDeg = 180.0 / M_PI;
  offsets::OffsetsArchive archive(archive_dir(o));
  const offsets::WearHistory history = offsets::wear_history(o.robot, archive.history(o.robot));
  if (history.versions == 0) {
    std::cerr << "naoloop offsets: no archived offsets for robot '" << o.robot << "' in " << archive.dir()
              << "\n";
    return kFailed;
  }
  const double threshold_rad = calibration::default_backlash_settings().wear_threshold_rad;
  if (!o.plot.empty()) report::write_wear_plot(o.plot, history, threshold_rad);
  if (o.json) {
    nlohmann::ordered_json joints = nlohmann::ordered_json::object();
    for (const auto& [joint, points] : history.joints) {
      nlohmann::ordered_json list = nlohmann::ordered_json::array();
      for (const auto& p : points) {
        list.push_back({{"version", p.version},
                        {"stamp_ns", p.stamp_ns},
                        {"session_id", p.session_id},
                        {"play_deg", p.play_rad * kDeg},
                        {"sigma_deg", p.stddev_rad * kDeg},
                        {"worn", calibration::is_worn(p.play_rad, p.stddev_rad, threshold_rad)}});
      }
      joints[joint] = list;
    }
    std::cout << nlohmann::ordered_json{{"robot_id", history.robot_id},
                                        {"versions", history.versions},
                                        {"wear_threshold_deg", threshold_rad * kDeg},
                                        {"joints", joints}}
                     .dump(2)
              << "\n";
    return kOk;
  }
  std::cout << o.robot << ": " << history.versions << " archived versions, " << history.joints.size()
            << " joints with measured play (deg +- std; worn above " << std::fixed << std::setprecision(2)
            << threshold_rad * kDeg << " deg)\n";
  for (const auto& [joint, points] : history.joints) {
    std::cout << std::left << std::setw(14) << joint << std::right;
    for (const auto& p : points) {
      std::cout << "  v" << p.version << " " << std::setprecision(3) << p.play_rad * kDeg << "+-"
                << p.stddev_rad * kDeg
                << (calibration::is_worn(p.play_rad, p.stddev_rad, threshold_rad) ? " WORN" : "");
    }
    std::cout << "\n";
  }
  if (!o.plot.empty()) std::cout << "plot: " << o.plot << "\n";
  return kOk;
}

}  // namespace

void add_offsets_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<OffsetsOptions>();
  auto* cmd =
      app.add_subcommand("offsets", "the team's calibration offsets: list, show, push, revert, history");
  cmd->require_subcommand(1);
  auto common = [options](CLI::App* sub) {
    options->dds.add_to(*sub);
    sub->add_option(
        "--archive", options->archive_dir,
        "station archive directory (default: $NAOLOOP_STATION_DIR/offsets or ~/.naoloop/station/offsets)");
    sub->add_option("--wait-s", options->wait_s, "how long to listen or wait for acknowledgements")
        ->check(CLI::Range(0.1, 600.0));
  };
  auto* list = cmd->add_subcommand("list", "every robot's live, archived and applied offsets version");
  common(list);
  list->add_flag("--json", options->json, "print JSON");
  list->callback([options, &exit_code] { exit_code = run_list(*options); });
  auto* show = cmd->add_subcommand("show", "one robot's offsets (YAML, or JSON with --json)");
  common(show);
  show->add_option("robot", options->robot, "robot id")->required();
  show->add_flag("--json", options->json, "print JSON");
  show->callback([options, &exit_code] { exit_code = run_show(*options); });
  auto* push =
      cmd->add_subcommand("push", "store an offsets file as the robot's next version and publish it");
  common(push);
  push->add_option("file", options->file, "offsets YAML file (the format robots store)")
      ->required()
      ->check(CLI::ExistingFile);
  push->add_option("--station", options->station_id, "station identity recorded with the offsets");
  push->callback([options, &exit_code] { exit_code = run_push(*options); });
  auto* revert =
      cmd->add_subcommand("revert", "publish the robot's previous offsets again, as a new version");
  common(revert);
  revert->add_option("robot", options->robot, "robot id")->required();
  revert->add_option("--station", options->station_id, "station identity recorded with the offsets");
  revert->callback([options, &exit_code] { exit_code = run_revert(*options); });
  auto* history =
      cmd->add_subcommand("history", "one robot's joint play per archived version (wear over time)");
  history->add_option(
      "--archive", options->archive_dir,
      "station archive directory (default: $NAOLOOP_STATION_DIR/offsets or ~/.naoloop/station/offsets)");
  history->add_option("robot", options->robot, "robot id")->required();
  history->add_option("--plot", options->plot, "write the wear plot as PNG to this file");
  history->add_flag("--json", options->json, "print JSON");
  history->callback([options, &exit_code] { exit_code = run_history(*options); });
}

}  // namespace naoloop::cli
