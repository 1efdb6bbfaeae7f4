// util::StopSignal: one application's stop, seen by its waits, not by another's.
#include "platform/util/stop_signal.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace naoloop {
namespace {

using namespace std::chrono_literals;

TEST(StopSignal, AWaitEndsAsSoonAsTheStopIsRequested) {
  util::StopSignal stop;
  EXPECT_FALSE(stop.requested());
  EXPECT_FALSE(stop.wait_for(10ms));
  std::thread stopper([&] {
    std::this_thread::sleep_for(50ms);
    stop.request();
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(stop.wait_for(10s));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
  stopper.join();
  EXPECT_TRUE(stop.requested());
  stop.request();  // again: no effect
  EXPECT_TRUE(stop.wait_for(0ms));
}

TEST(StopSignal, TwoSignalsAreIndependent) {
  util::StopSignal first;
  util::StopSignal second;
  first.request();
  EXPECT_TRUE(first.requested());
  EXPECT_FALSE(second.requested());
  EXPECT_FALSE(second.wait_for(20ms));
}

}  // namespace
}  // namespace naoloop
