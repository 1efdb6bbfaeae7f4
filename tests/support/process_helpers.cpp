#include "support/process_helpers.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>
#include <utility>

#include "platform/util/child_process.h"

namespace naoloop::test {

namespace fs = std::filesystem;

CommandResult run_command(const std::vector<std::string>& argv, std::chrono::milliseconds timeout,
                          Stderr stderr_to) {
  std::vector<std::string> command = argv;
  if (stderr_to == Stderr::kOutput) {
    // sh puts stderr on the stdout pipe and execs the command; "$@" keeps the arguments as they are.
    command = {"/bin/sh", "-c", "exec \"$@\" 2>&1", "sh"};
    command.insert(command.end(), argv.begin(), argv.end());
  }
  util::ChildProcess process(command, true, stderr_to == Stderr::kDiscarded);
  CommandResult result;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    auto line = process.read_line(std::max(left, std::chrono::milliseconds(1)));
    if (!line) break;
    result.output += *line + "\n";
  }
  result.status = process.wait(std::chrono::milliseconds(20000)).value_or(-1);
  return result;
}

int run(const std::vector<std::string>& argv, std::string* output) {
  CommandResult result = run_command(argv);
  if (output != nullptr) *output = std::move(result.output);
  return result.status;
}

int run_shell(const std::string& command, std::string* output) {
  return run({"/bin/sh", "-c", command}, output);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded()) return nullptr;
  return doc;
}

bool catches_sigint(util::ChildProcess& process, std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline && process.running()) {
    std::ifstream status("/proc/" + std::to_string(process.pid()) + "/status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("SigCgt:", 0) != 0) continue;
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      if (mask & (1ull << (SIGINT - 1))) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace naoloop::test
