// The one place where SIGINT and SIGTERM become an application's stop(). A signal handler may only
// set a flag: the handlers set one process-wide flag that nothing outside this file reads, and a
// StopOnSignal, on a thread of its own, calls `on_signal` once when the first signal arrives, or at
// once if one arrived before (while the application was being built). util::run_service() holds
// one around every service's run(); a command that is not an Application holds one around its
// StopSignal.
#pragma once

#include <atomic>
#include <functional>
#include <thread>

#include "platform/util/stop_signal.h"

namespace naoloop::util {

// Installs the handlers (idempotent; a StopOnSignal installs them too). Called early by a program
// that builds things before its StopOnSignal exists, so that a signal meanwhile is kept, not fatal.
void install_shutdown_handlers();

class StopOnSignal {
 public:
  explicit StopOnSignal(std::function<void()> on_signal);
  explicit StopOnSignal(StopSignal& stop);  // on a signal: stop.request()
  ~StopOnSignal();                          // ends the thread; `on_signal` is not called after
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  std::function<void()> on_signal_;
  std::atomic<bool> finished_{false};
  std::thread watcher_;
};

}  // namespace naoloop::util
