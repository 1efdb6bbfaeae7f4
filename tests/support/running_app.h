// An application (util::Application) run on a thread of its own for an in-process DDS test: its
// run() starts with the object and is joined when the object ends (stop the app first); an
// exception out of run() is kept as failure().
#pragma once

#include <mutex>
#include <string>
#include <thread>

#include "platform/util/application.h"

namespace naoloop::test {

class RunningApp {
 public:
  explicit RunningApp(util::Application& app)
      : thread_([this, &app] {
          try {
            app.run();
          } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex_);
            failure_ = e.what();
          }
        }) {}
  ~RunningApp() { thread_.join(); }
  RunningApp(const RunningApp&) = delete;
  RunningApp& operator=(const RunningApp&) = delete;

  std::string failure() {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
  }

 private:
  std::mutex mutex_;
  std::string failure_;
  std::thread thread_;  // last: it uses the members above
};

}  // namespace naoloop::test
