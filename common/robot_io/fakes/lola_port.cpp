#include "robot_io/fakes/lola_port.h"

#include <iostream>
#include <stdexcept>

#include "platform/util/input_error.h"

namespace naoloop::fakes {
namespace {

std::ofstream open_record(const std::string& path) {
  std::ofstream record;
  if (path.empty()) return record;
  record.open(path, std::ios::binary | std::ios::trunc);
  if (!record) throw util::InputError("--record-out", "", "cannot write " + path);
  return record;
}

}  // namespace

LolaPort::LolaPort(const std::string& socket_path, const std::string& record_out, std::string log_name)
    : log_name_(std::move(log_name)), record_(open_record(record_out)), listener_(socket_path) {}

LolaPort::~LolaPort() { flush(); }

bool LolaPort::accept(std::chrono::milliseconds timeout) {
  if (client_) return true;
  client_ = listener_.accept(timeout);
  if (!client_) return false;
  ++counts_.clients;
  return true;
}

bool LolaPort::send(const lola::SensorFrame& frame) {
  if (!client_) return false;
  if (!client_->has_room()) {
    ++(counts_.answered > 0 ? counts_.skipped : counts_.skipped_before_first_answer);
    return false;
  }
  try {
    client_->write(lola::encode_sensor_frame(frame));
    ++counts_.cycles;
    return true;
  } catch (const std::runtime_error& e) {
    drop(e.what(), "waiting for a client again");
    return false;
  }
}

std::optional<lola::ActuatorFrame> LolaPort::answer(std::chrono::milliseconds timeout) {
  if (!client_) return std::nullopt;
  std::optional<lola::Bytes> bytes;
  try {
    bytes = newest_answer(timeout);
  } catch (const lola::FrameError& e) {
    drop(e.what(), "closing the connection");
    return std::nullopt;
  } catch (const std::runtime_error& e) {
    drop(e.what(), "waiting for a client again");
    return std::nullopt;
  }
  if (!bytes) {
    ++(counts_.answered > 0 ? counts_.missed : counts_.before_first_answer);
    return std::nullopt;
  }
  try {
    const lola::ActuatorFrame frame = lola::decode_actuator_frame(*bytes);
    ++counts_.answered;
    return frame;
  } catch (const lola::FrameError& e) {
    if (counts_.malformed++ < 5)
      std::cerr << log_name_ << ": answer " << counts_.cycles << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

std::optional<lola::Bytes> LolaPort::newest_answer(std::chrono::milliseconds timeout) {
  auto answer = client_->read(timeout);
  while (answer) {
    auto newer = client_->read(std::chrono::milliseconds(0));
    if (!newer) break;
    record(*answer);
    answer = std::move(newer);
  }
  if (answer) record(*answer);
  return answer;
}

void LolaPort::record(const lola::Bytes& answer) {
  if (record_) {
    record_.write(reinterpret_cast<const char*>(answer.data()), static_cast<std::streamsize>(answer.size()));
  }
}

void LolaPort::drop(const std::string& why, const char* then) {
  std::cerr << log_name_ << ": " << why << "; " << then << "\n";
  client_.reset();
}

void LolaPort::flush() {
  if (record_) record_.flush();
}

}  // namespace naoloop::fakes
