// The calibration samples of a recording (naoloop/calibration_sample in an MCAP file), grouped by
// robot and session, for `naoloop solve --from`:
//
//   const recording::McapReader reader("demo.mcap");
//   const RecordedSessions sessions = read_recorded_sessions(reader);
//   const RecordedSession& s = pick_recorded_session(sessions, robot, session, reader.path());
//   calibration::SampleSet set = to_sample_set(s);  // what the solver service would have solved
//
// A sample index appears once per session: a resumed session publishes its stored samples again,
// and the later copy of an index replaces the earlier one (as the solver's SessionStore does).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "calibration/core/samples.h"
#include "platform/dds/messages.h"
#include "platform/recording/mcap_reader.h"

namespace naoloop::wire {

struct RecordedSession {
  std::string robot_id;
  std::string session_id;
  std::map<std::uint32_t, msg::CalibrationSample> samples;  // by sample index, the last copy of each
  std::size_t messages = 0;                                 // recorded, repeats included
  std::uint64_t first_log_time_ns = 0;
  std::uint64_t last_log_time_ns = 0;
};

// Every robot's sessions, in order of their last recorded sample.
struct RecordedSessions {
  std::map<std::string, std::vector<RecordedSession>> by_robot;
  std::size_t messages = 0;
};

// Throws recording::McapError if the samples topic holds another type or a sample does not decode;
// a recording without the topic gives no sessions.
RecordedSessions read_recorded_sessions(const recording::McapReader& reader);

// The session to solve: `robot` may be empty only if the recording holds one robot; `session`
// empty picks the robot's latest session (the one whose last sample was recorded last). Throws
// std::invalid_argument naming `source` and what it holds when the choice is impossible.
const RecordedSession& pick_recorded_session(const RecordedSessions& sessions, const std::string& robot,
                                             const std::string& session, const std::string& source);
// The session refers into `sessions`: a temporary would leave it dangling.
const RecordedSession& pick_recorded_session(RecordedSessions&& sessions, const std::string& robot,
                                             const std::string& session, const std::string& source) = delete;

// The samples in index order, converted as the solver service converts them.
calibration::SampleSet to_sample_set(const RecordedSession& session);

}  // namespace naoloop::wire
