#include "robot/sensing/push_subscriber.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "platform/util/input_error.h"

namespace naoloop::sensing {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

}  // namespace

std::string describe_push(const msg::PushCommand& push) {
  const auto& f = push.force_n();
  const double force_n = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  std::string out = number(force_n * push.duration_s()) + " N s: " + number(force_n) + " N";
  if (force_n > 0) {
    out += " along (" + number(f[0] / force_n) + ", " + number(f[1] / force_n) + ", " +
           number(f[2] / force_n) + ")";
  }
  return out + " for " + number(push.duration_s()) + " s on " + push.body();
}

PushSubscriber::PushSubscriber(dds::Participant& participant, std::string robot_id, PushTiming timing)
    : robot_id_(std::move(robot_id)),
      schedule_(timing),
      reader_(participant, dds::topics::kPushCommand,
              [this](const msg::PushCommand& m, const auto&) { on_push(m); }) {}

PushSubscriber::PushSubscriber(dds::Participant& participant, std::string robot_id, std::string refusal)
    : robot_id_(std::move(robot_id)),
      refusal_(std::move(refusal)),
      schedule_(PushTiming::kRealtime),
      reader_(participant, dds::topics::kPushCommand,
              [this](const msg::PushCommand& m, const auto&) { on_push(m); }) {}

void PushSubscriber::on_push(const msg::PushCommand& push) {
  if (push.robot_id() != robot_id_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++received_;
  if (!refusal_.empty()) {
    ++refused_;
    std::cerr << "naoloop-sensing: push " << push.push_id() << " refused: " << refusal_ << "\n";
    return;
  }
  std::cerr << "naoloop-sensing: push " << push.push_id() << " received ("
            << (push.start_cycle() == 0 ? std::string("at once")
                                        : "at cycle " + std::to_string(push.start_cycle()))
            << "): " << describe_push(push) << "\n";
  schedule_.add(push);
}

void PushSubscriber::apply_due(std::uint64_t cycle, const PushFn& push) {
  PushSchedule::Due due;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (schedule_.pending() == 0) return;
    due = schedule_.due(cycle);
    refused_ += due.late.size();
  }
  for (const auto& p : due.late) {
    std::cerr << "naoloop-sensing: cycle " << cycle << ": push " << p.push_id()
              << " refused: it arrived after its start cycle " << p.start_cycle()
              << " (a lockstep run applies a push only at the cycle it names)\n";
  }
  for (const auto& p : due.apply) {
    try {
      push(p);
    } catch (const util::InputError& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++refused_;
      std::cerr << "naoloop-sensing: cycle " << cycle << ": push " << p.push_id() << " refused: " << e.what()
                << "\n";
      continue;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ++applied_;
    std::cerr << "naoloop-sensing: cycle " << cycle << ": push " << p.push_id()
              << " applied: " << describe_push(p) << "\n";
  }
}

std::uint64_t PushSubscriber::received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return received_;
}

std::uint64_t PushSubscriber::applied() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return applied_;
}

std::uint64_t PushSubscriber::refused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return refused_;
}

}  // namespace naoloop::sensing
