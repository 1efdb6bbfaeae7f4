// The one mapping from an error to an exit code, and the service runner every service's main() is.
#include "platform/util/exit_codes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <stdexcept>
#include <thread>

#include "platform/util/application.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop {
namespace {

TEST(ExitCodes, BadInputIsTwoAndEveryOtherErrorIsOne) {
  EXPECT_EQ(
      util::exit_code_of(std::make_exception_ptr(util::InputError("a.yaml", "width_px", "must be > 0"))), 2);
  EXPECT_EQ(util::exit_code_of(std::make_exception_ptr(std::invalid_argument("bad value"))), 2);
  EXPECT_EQ(util::exit_code_of(std::make_exception_ptr(CLI::ValidationError("--rate-hz", "out of range"))),
            2);
  EXPECT_EQ(util::exit_code_of(std::make_exception_ptr(CLI::CallForHelp())), 0);
  EXPECT_EQ(util::exit_code_of(std::make_exception_ptr(std::runtime_error("no convergence"))), 1);
  EXPECT_EQ(util::exit_code_of(std::make_exception_ptr(std::out_of_range("map::at"))), 1);
  EXPECT_EQ(util::exit_code_of(std::make_exception_ptr(42)), 1);
  EXPECT_EQ(util::exit_code_of(nullptr), 0);
}

// An application that works until stop(), counting the calls.
class WaitingApp final : public util::Application {
 public:
  explicit WaitingApp(std::atomic<int>& stops) : stops_(stops) {}
  void run() override {
    while (!stopped_.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  void stop() override {
    stopped_.store(true);
    ++stops_;
  }

 private:
  std::atomic<int>& stops_;
  std::atomic<bool> stopped_{false};
};

int run_with(const std::vector<std::string>& args, const util::ApplicationFactory& make) {
  CLI::App cli{"test"};
  int value = 0;
  cli.add_option("--value", value)->check(CLI::Range(0, 10));
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  return util::run_service("test", cli, static_cast<int>(argv.size()), argv.data(), make);
}

TEST(ServiceRunner, BadFlagAndBadInputInTheConstructorExitTwo) {
  const auto never = []() -> std::unique_ptr<util::Application> {
    throw std::logic_error("must not be built");
  };
  EXPECT_EQ(run_with({"test", "--value", "99"}, never), 2);
  EXPECT_EQ(run_with({"test", "--help"}, never), 0);
  EXPECT_EQ(run_with({"test"},
                     []() -> std::unique_ptr<util::Application> {
                       throw util::InputError("board.yaml", "squares_x", "must be >= 2");
                     }),
            2);
  EXPECT_EQ(run_with({"test"},
                     []() -> std::unique_ptr<util::Application> {
                       throw std::runtime_error("could not create a DDS participant");
                     }),
            1);
}

TEST(ServiceRunner, SigtermStopsTheApplicationAndExitsZero) {
  std::atomic<int> stops{0};
  std::thread signaller([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::raise(SIGTERM);
  });
  const int code = run_with({"test"}, [&] { return std::make_unique<WaitingApp>(stops); });
  signaller.join();
  EXPECT_EQ(code, 0);
  EXPECT_EQ(stops.load(), 1);
}

}  // namespace
}  // namespace naoloop
