// A child process with its standard output on a pipe: started, read line by line with timeouts,
// and always stopped (SIGTERM, then SIGKILL) by the destructor; if the parent dies without
// running it, the child receives SIGTERM (PR_SET_PDEATHSIG). Used by `naoloop demo` to start
// the system's processes and by integration tests.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace naoloop::util {

class ChildProcess {
 public:
  // Starts `argv[0]` with arguments; `capture_stdout` puts its stdout on a pipe read by read_line().
  // Its stderr is inherited unless `quiet_stderr`. Throws std::runtime_error if it cannot start.
  explicit ChildProcess(const std::vector<std::string>& argv, bool capture_stdout = true,
                        bool quiet_stderr = false);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next line of stdout (without '\n'), or nullopt on timeout or end of output.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);

  // Sends `signal` (default SIGTERM) and waits up to `grace` for exit, then SIGKILL. Returns the
  // exit status as from a shell: the exit code, or 128 + signal number.
  int stop(int signal_number = 15, std::chrono::milliseconds grace = std::chrono::milliseconds(3000));

  // Waits up to `timeout` for the process to exit on its own; its status, or nullopt if still running.
  std::optional<int> wait(std::chrono::milliseconds timeout);

  bool running();
  pid_t pid() const { return pid_; }

  // How the process ended, in words ("exited with code 3", "was killed by signal 9 (Killed)"), or
  // "" while it runs.
  std::string how_it_ended();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
  std::optional<int> status_;
  int raw_status_ = 0;  // as from waitpid, valid once status_ is set
};

}  // namespace naoloop::util
