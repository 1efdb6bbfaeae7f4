// `naoloop record` of every topic on a run's domain, as a child process: started before the run's
// processes (the constructor waits for its "recording N topics to FILE" line), stopped with SIGINT
// so the file is finished (stop(), or the destructor when the run fails or is interrupted).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/launch/service_launch.h"
#include "platform/util/child_process.h"
#include "platform/util/child_watch.h"

namespace naoloop::launch {

class RunRecording {
 public:
  // No recording when `file` is empty. `program` prefixes messages ("naoloop demo-walk"); `dds` puts
  // the recorder on the run's domain. Throws std::runtime_error when it does not start within 15 s.
  RunRecording(std::string program, const std::string& bin, std::string file, const ChildDds& dds);
  ~RunRecording();
  RunRecording(const RunRecording&) = delete;
  RunRecording& operator=(const RunRecording&) = delete;

  bool active() const { return recorder_ != nullptr; }
  bool running();
  // A recorder that ends early ends the run too (util::ChildWatch), named "naoloop record".
  void watch_by(util::ChildWatch& watch);
  // Ends the recording (SIGINT, up to 30 s); prints where the file is. True if the recorder
  // finished the file (exit 0). Further calls do nothing and return the first result.
  bool stop();

 private:
  std::string program_;
  std::string file_;
  std::unique_ptr<util::ChildProcess> recorder_;
  bool finished_ = true;
};

}  // namespace naoloop::launch
