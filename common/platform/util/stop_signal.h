// One application's request to stop (Fast DDS's examples keep it as the application's `stop_`
// member): requested once by stop(), from any thread; seen by every loop and wait of that
// application. It is not process-wide: two applications in one process each own theirs, so
// stopping one leaves the other running. SIGINT/SIGTERM reach it only through util::StopOnSignal
// (stop_on_signal.h).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace naoloop::util {

class StopSignal {
 public:
  StopSignal() = default;
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  // Thread-safe and idempotent; wakes every wait_for() at once. Not async-signal-safe (a signal
  // handler sets a flag that StopOnSignal turns into this call).
  void request();
  bool requested() const { return requested_.load(); }

  // Sleeps up to `duration`; returns true (early) once a stop is requested.
  bool wait_for(std::chrono::steady_clock::duration duration) const;

 private:
  std::atomic<bool> requested_{false};
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
};

}  // namespace naoloop::util
