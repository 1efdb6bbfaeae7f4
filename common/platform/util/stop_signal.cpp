#include "platform/util/stop_signal.h"

namespace naoloop::util {

void StopSignal::request() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requested_.store(true);
  }
  changed_.notify_all();
}

bool StopSignal::wait_for(std::chrono::steady_clock::duration duration) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, duration, [this] { return requested_.load(); });
}

}  // namespace naoloop::util
