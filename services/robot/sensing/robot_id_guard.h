// One robot id, one robot: a sensing service refuses to start when another participant already
// publishes joint state under its robot id, and reports one that starts publishing it later.
//
// READS   naoloop/joint_state  (every key; only samples of this robot's key from other writers count)
// A robot that was killed publishes nothing, so a restarted robot is not refused; two robots
// started within the same second both see the other and both end.
#pragma once

#include <mutex>
#include <string>

#include "platform/dds/discovery_monitor.h"
#include "platform/dds/messages.h"
#include "platform/util/stop_signal.h"

namespace naoloop::sensing {

class RobotIdGuard {
 public:
  // Listens before this robot publishes anything: at least `window_s`, and until no new joint state
  // writer has matched for 1.5 s (at most 8 s). Throws util::InputError (--robot)
  // naming the robot id and the other participant if another writer publishes this robot's key.
  // `discovery` is the participant's listener (names the other participant); both outlive the guard.
  // A stop requested on `stop` (the service's) ends the wait early.
  RobotIdGuard(dds::Participant& participant, const dds::DiscoveryMonitor& discovery,
               const std::string& robot_id, double window_s, const util::StopSignal& stop);

  // "" while no other writer has published this robot's key; else what to tell the user.
  std::string conflict() const;

 private:
  void on_joint_state(const msg::JointState& m, const eprosima::fastdds::dds::SampleInfo& info);

  const dds::DiscoveryMonitor& discovery_;
  std::string robot_id_;
  std::string own_prefix_;
  int domain_id_ = 0;
  mutable std::mutex mutex_;
  std::string conflict_;
  dds::JointStateReader reader_;  // last: its callback uses the members above
};

}  // namespace naoloop::sensing
