#include "robot/sensing/robot_id_guard.h"

#include <sstream>
#include <thread>

#include "platform/util/input_error.h"

namespace naoloop::sensing {
namespace {

template <typename T>
std::string str(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

RobotIdGuard::RobotIdGuard(dds::Participant& participant, const dds::DiscoveryMonitor& discovery,
                           const std::string& robot_id, double window_s, const util::StopSignal& stop)
    : discovery_(discovery),
      robot_id_(robot_id),
      own_prefix_(str(participant.get().guid().guidPrefix)),
      domain_id_(participant.options().domain_id),
      reader_(participant, dds::topics::kJointState,
              [this](const msg::JointState& m, const auto& info) { on_joint_state(m, info); }) {
  // At least `window_s`, and until no new joint state writer has matched for kSettle (discovery of
  // a busy domain takes longer), but never more than kLongest.
  using Clock = std::chrono::steady_clock;
  constexpr auto kSettle = std::chrono::milliseconds(1500);
  constexpr auto kLongest = std::chrono::milliseconds(8000);
  const auto start = Clock::now();
  const auto shortest = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(window_s));
  auto last_match = start;
  int matched = 0;
  while (conflict().empty() && Clock::now() - start < kLongest) {
    if (const int now_matched = reader_.matched_writers(); now_matched != matched) {
      matched = now_matched;
      last_match = Clock::now();
    }
    if (Clock::now() - start >= shortest && Clock::now() - last_match >= kSettle) break;
    if (stop.wait_for(std::chrono::milliseconds(20))) break;
  }
  if (const std::string other = conflict(); !other.empty()) throw util::InputError("--robot", "", other);
}

std::string RobotIdGuard::conflict() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflict_;
}

void RobotIdGuard::on_joint_state(const msg::JointState& m, const eprosima::fastdds::dds::SampleInfo& info) {
  if (m.robot_id() != robot_id_) return;
  const std::string prefix = str(info.sample_identity.writer_guid().guidPrefix);
  if (prefix == own_prefix_) return;
  std::string name = "an unnamed participant";
  for (const auto& p : discovery_.participants()) {
    if (p.guid_prefix == prefix) name = "participant '" + p.name + "'";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!conflict_.empty()) return;
  conflict_ = "robot id '" + robot_id_ + "' is already in use on DDS domain " + std::to_string(domain_id_) +
              ": " + name + " (GUID prefix " + prefix +
              ") publishes its joint state; give this robot another --robot or "
              "stop the other one";
}

}  // namespace naoloop::sensing
