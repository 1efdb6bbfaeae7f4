#include "calibration/wire/recorded_samples.h"

#include <algorithm>
#include <stdexcept>

#include "calibration/wire/calibration_codec.h"
#include "platform/dds/topics.h"
#include "platform/recording/cdr_decode.h"

namespace naoloop::wire {
namespace {

std::string list_robots(const RecordedSessions& sessions) {
  std::string out;
  for (const auto& [robot, list] : sessions.by_robot) {
    std::size_t samples = 0;
    for (const auto& s : list) samples += s.samples.size();
    out += "\n  " + robot + " (" + std::to_string(list.size()) +
           (list.size() == 1 ? " session, " : " sessions, ") + std::to_string(samples) + " samples)";
  }
  return out;
}

std::string list_sessions(const std::vector<RecordedSession>& list) {
  std::string out;
  for (const auto& s : list)
    out += "\n  " + s.session_id + " (" + std::to_string(s.samples.size()) + " samples)";
  return out;
}

}  // namespace

RecordedSessions read_recorded_sessions(const recording::McapReader& reader) {
  RecordedSessions out;
  // (robot, session) -> position in by_robot[robot]
  std::map<std::pair<std::string, std::string>, std::size_t> where;
  const std::string topic(dds::topics::kCalibrationSample.name);
  recording::for_each_decoded<msg::CalibrationSamplePubSubType>(
      reader, topic, [&](const msg::CalibrationSample& sample, const recording::MessageView& view) {
        auto& list = out.by_robot[sample.robot_id()];
        const auto key = std::make_pair(sample.robot_id(), sample.session_id());
        auto found = where.find(key);
        if (found == where.end()) {
          RecordedSession s;
          s.robot_id = sample.robot_id();
          s.session_id = sample.session_id();
          s.first_log_time_ns = view.log_time_ns;
          list.push_back(std::move(s));
          found = where.emplace(key, list.size() - 1).first;
        }
        RecordedSession& s = list[found->second];
        s.samples[sample.sample_index()] = sample;  // messages come in log-time order: the last copy wins
        ++s.messages;
        s.last_log_time_ns = std::max(s.last_log_time_ns, view.log_time_ns);
        ++out.messages;
      });
  for (auto& [robot, list] : out.by_robot) {
    std::stable_sort(list.begin(), list.end(), [](const RecordedSession& a, const RecordedSession& b) {
      return a.last_log_time_ns < b.last_log_time_ns;
    });
  }
  return out;
}

const RecordedSession& pick_recorded_session(const RecordedSessions& sessions, const std::string& robot,
                                             const std::string& session, const std::string& source) {
  const std::string topic(dds::topics::kCalibrationSample.name);
  if (sessions.by_robot.empty()) {
    throw std::invalid_argument(source + " holds no calibration samples (no messages on " + topic +
                                "); record a calibration session with `naoloop record`");
  }
  const std::vector<RecordedSession>* list = nullptr;
  if (robot.empty()) {
    if (sessions.by_robot.size() > 1) {
      throw std::invalid_argument(source + " holds the samples of " +
                                  std::to_string(sessions.by_robot.size()) +
                                  " robots; choose one with --robot:" + list_robots(sessions));
    }
    list = &sessions.by_robot.begin()->second;
  } else {
    const auto found = sessions.by_robot.find(robot);
    if (found == sessions.by_robot.end()) {
      throw std::invalid_argument(source + " holds no samples of robot '" + robot +
                                  "'; it holds:" + list_robots(sessions));
    }
    list = &found->second;
  }
  if (session.empty()) return list->back();
  for (const auto& s : *list) {
    if (s.session_id == session) return s;
  }
  throw std::invalid_argument(source + " holds no session '" + session + "' of robot '" +
                              list->front().robot_id + "'; its sessions are:" + list_sessions(*list));
}

calibration::SampleSet to_sample_set(const RecordedSession& session) {
  calibration::SampleSet set;
  set.robot_id = session.robot_id;
  for (const auto& [index, sample] : session.samples)
    set.samples.push_back(wire::to_calibration_sample(sample));
  return set;
}

}  // namespace naoloop::wire
