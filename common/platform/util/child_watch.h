// Watches the child processes a front end started (`naoloop demo`): check() tells at once which
// child has ended and how, so the front end stops the rest instead of waiting for a timeout.
// The children are not owned; each must outlive the watch.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "platform/util/child_process.h"

namespace naoloop::util {

class ChildWatch {
 public:
  // `name` is how messages call the child (e.g. "naoloop-calibration-solver").
  void add(const std::string& name, ChildProcess& child);

  // The first watched child that has ended, as "NAME (pid N) was killed by signal 9 (Killed)"
  // or "NAME (pid N) exited with code 1"; nullopt while every child runs. Never blocks.
  std::optional<std::string> first_ended();

 private:
  struct Watched {
    std::string name;
    ChildProcess* child;
  };
  std::vector<Watched> children_;
};

// What check hooks throw when a watched child has ended; the message says which and how.
struct ChildEnded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace naoloop::util
