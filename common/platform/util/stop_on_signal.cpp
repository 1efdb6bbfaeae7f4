#include "platform/util/stop_on_signal.h"

#include <chrono>
#include <utility>

#include "platform/util/shutdown_signal.h"

namespace naoloop::util {

StopOnSignal::StopOnSignal(std::function<void()> on_signal) : on_signal_(std::move(on_signal)) {
  install_shutdown_handlers();
  watcher_ = std::thread([this] {
    while (!finished_.load()) {
      if (wait_for_shutdown(std::chrono::milliseconds(50))) {
        on_signal_();
        return;
      }
    }
  });
}

StopOnSignal::StopOnSignal(StopSignal& stop) : StopOnSignal([&stop] { stop.request(); }) {}

StopOnSignal::~StopOnSignal() {
  finished_.store(true);
  watcher_.join();
}

}  // namespace naoloop::util
