#include "platform/util/stop_on_signal.h"

#include <chrono>
#include <csignal>
#include <utility>

namespace naoloop::util {
namespace {

std::atomic<bool> g_signalled{false};  // true for good after the first SIGINT or SIGTERM

extern "C" void handle_signal(int) { g_signalled.store(true); }

}  // namespace

void install_shutdown_handlers() {
  struct sigaction action {};
  action.sa_handler = handle_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

StopOnSignal::StopOnSignal(std::function<void()> on_signal) : on_signal_(std::move(on_signal)) {
  install_shutdown_handlers();
  watcher_ = std::thread([this] {
    // The handler can only set a flag; it is polled in short steps.
    while (!finished_.load()) {
      if (g_signalled.load()) {
        on_signal_();
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
}

StopOnSignal::StopOnSignal(StopSignal& stop) : StopOnSignal([&stop] { stop.request(); }) {}

StopOnSignal::~StopOnSignal() {
  finished_.store(true);
  watcher_.join();
}

}  // namespace naoloop::util
