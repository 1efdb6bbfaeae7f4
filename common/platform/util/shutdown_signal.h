// SIGINT and SIGTERM as one process-wide flag (a signal handler may only set a flag). Applications
// do not poll it: util::StopOnSignal (stop_on_signal.h) turns it into their stop(); the naoloop
// commands that are not yet Applications still wait on it here.
#pragma once

#include <chrono>

namespace naoloop::util {

// Installs the handlers (idempotent). After a signal, shutdown_requested() is true for good.
void install_shutdown_handlers();

bool shutdown_requested();

// Sleeps up to `duration`, returning early (true) if shutdown was requested.
bool wait_for_shutdown(std::chrono::steady_clock::duration duration);

}  // namespace naoloop::util
