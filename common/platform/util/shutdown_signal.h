// Maps SIGINT and SIGTERM to a shutdown request that loops poll or wait on.
#pragma once

#include <chrono>

namespace naoloop::util {

// Installs the handlers (idempotent). After a signal, shutdown_requested() is true for good.
void install_shutdown_handlers();

bool shutdown_requested();

// Requests shutdown from code (e.g. a --duration limit), waking every waiter.
void request_shutdown();

// Sleeps up to `duration`, returning early (true) if shutdown was requested.
bool wait_for_shutdown(std::chrono::steady_clock::duration duration);

}  // namespace naoloop::util
