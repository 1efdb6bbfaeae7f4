#include "platform/launch/run_recording.h"

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <stdexcept>

namespace naoloop::launch {

namespace fs = std::filesystem;

RunRecording::RunRecording(std::string program, const std::string& bin, std::string file, const ChildDds& dds)
    : program_(std::move(program)), file_(std::move(file)) {
  if (file_.empty()) return;
  recorder_ = std::make_unique<util::ChildProcess>(RecordLaunch{file_, dds}.argv(bin), true);
  const auto line = recorder_->read_line(std::chrono::seconds(15));  // "recording N topics to FILE"
  if (!line || line->rfind("recording", 0) != 0) {
    throw std::runtime_error("naoloop record did not start (recording to " + file_ + ")");
  }
  std::cout << "  " << *line << "\n" << std::flush;
}

RunRecording::~RunRecording() { stop(); }

bool RunRecording::running() { return recorder_ != nullptr && recorder_->running(); }

void RunRecording::watch_by(util::ChildWatch& watch) {
  if (recorder_) watch.add("naoloop record", *recorder_);
}

bool RunRecording::stop() {
  if (!recorder_) return finished_;
  const int status = recorder_->stop(SIGINT, std::chrono::seconds(30));
  recorder_.reset();
  finished_ = status == 0;
  if (!finished_) {
    std::cerr << program_ << ": the recorder ended with status " << status << "; " << file_
              << ".part may need `naoloop bag recover`\n";
  } else {
    std::error_code ignored;
    const auto bytes = fs::file_size(file_, ignored);
    std::cout << std::fixed << std::setprecision(1) << "recording: " << fs::absolute(file_, ignored).string()
              << " (" << static_cast<double>(bytes) / 1e6 << " MB; `naoloop bag info " << file_ << "`)\n";
  }
  return finished_;
}

}  // namespace naoloop::launch
