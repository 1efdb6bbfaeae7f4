#include "platform/util/shutdown_signal.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <thread>

namespace naoloop::util {
namespace {

std::atomic<bool> g_shutdown{false};

extern "C" void handle_signal(int) { g_shutdown.store(true); }

}  // namespace

void install_shutdown_handlers() {
  struct sigaction action {};
  action.sa_handler = handle_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool shutdown_requested() { return g_shutdown.load(); }

bool wait_for_shutdown(std::chrono::steady_clock::duration duration) {
  // Signal handlers can only set a flag; poll it in short steps.
  const auto deadline = std::chrono::steady_clock::now() + duration;
  while (!g_shutdown.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    std::this_thread::sleep_for(
        std::min<std::chrono::steady_clock::duration>(deadline - now, std::chrono::milliseconds(5)));
  }
  return true;
}

}  // namespace naoloop::util
