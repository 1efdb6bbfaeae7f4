// The number checks every command line gets (util/cli_numbers.h), on a command line of every kind of
// numeric option CLI11 knows, and through run_service(), the main() of every service.
#include "platform/util/cli_numbers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "platform/util/application.h"
#include "platform/util/exit_codes.h"

namespace naoloop {
namespace {

// A command line with a numeric option of every shape, in a subcommand, a hidden subcommand and an
// option group too; the checks added once.
struct Cli {
  CLI::App app{"test"};
  double rate_hz = 1;
  std::optional<double> gain;
  std::vector<double> weights;
  std::array<double, 2> point{};
  int count = 0;
  unsigned cycles = 0;
  std::uint16_t port = 0;
  std::int64_t stamp_ns = 0;
  std::uint64_t seed = 0;
  std::size_t samples = 0;
  double sub_s = 0;
  double hidden_m = 0;
  double grouped_deg = 0;
  std::string name;
  util::NumberCheckCounts counts;

  Cli() {
    app.add_option("--rate-hz", rate_hz)->check(CLI::Range(1.0, 1000.0));
    app.add_option("--gain", gain);
    app.add_option("--weights", weights);
    app.add_option("--point", point);
    app.add_option("-c,--count", count);
    app.add_option("--cycles", cycles);
    app.add_option("--port", port);
    app.add_option("--stamp-ns", stamp_ns);
    app.add_option("--seed", seed);
    app.add_option("--samples", samples);
    app.add_option("--name", name);
    app.add_subcommand("sub")->add_option("--sub-s", sub_s);
    CLI::App* hidden = app.add_subcommand("internal");
    hidden->group("");
    hidden->add_option("--hidden-m", hidden_m);
    app.add_option_group("angles")->add_option("--grouped-deg", grouped_deg);
    counts = util::add_number_checks(app);
  }
};

struct Outcome {
  bool refused = false;
  int exit_code = 0;
  std::string message;
};

Outcome parse(std::vector<std::string> args) {
  Cli cli;
  std::reverse(args.begin(), args.end());
  try {
    cli.app.parse(args);
  } catch (const CLI::ParseError& e) {
    return {true, util::exit_code_of(std::current_exception()), e.what()};
  }
  return {};
}

TEST(NumberChecks, CountEveryNumericOptionOfEveryCommandAndGroup) {
  const Cli cli;
  EXPECT_EQ(cli.counts.floating, 7u);  // rate, gain, weights, point, sub, hidden, grouped
  EXPECT_EQ(cli.counts.integer, 6u);
}

TEST(NumberChecks, AFloatingPointOptionRefusesNanAndInfinityNamingTheFlagAndTheValue) {
  for (const std::string flag : {"--rate-hz", "--gain", "--weights", "--grouped-deg"}) {
    for (const std::string value :
         {"nan", "-nan", "NAN", "nan(0x1)", "inf", "-inf", "Infinity", "1e999", "-1e999", "0x1p99999"}) {
      const Outcome out = parse({flag, value});
      EXPECT_TRUE(out.refused) << flag << " " << value;
      EXPECT_EQ(out.exit_code, 2) << out.message;
      EXPECT_EQ(out.message, flag + ": must be a finite number, got " + value);
    }
  }
  EXPECT_EQ(parse({"sub", "--sub-s", "inf"}).message, "--sub-s: must be a finite number, got inf");
  EXPECT_EQ(parse({"internal", "--hidden-m", "nan"}).message, "--hidden-m: must be a finite number, got nan");
  EXPECT_EQ(parse({"--weights", "1", "2", "nan"}).message, "--weights: must be a finite number, got nan");
}

TEST(NumberChecks, ATupleChecksEachOfItsElements) {
  EXPECT_EQ(parse({"--point", "1", "inf"}).message, "--point: must be a finite number, got inf");
  EXPECT_EQ(parse({"--point", "nan", "1"}).message, "--point: must be a finite number, got nan");
  EXPECT_FALSE(parse({"--point", "1", "-2.5"}).refused);
}

TEST(NumberChecks, FiniteNumbersAndTheOptionsOwnChecksStillApply) {
  for (const std::string value : {"0", "-0.5", "1e308", "-1e308", "1e-999", "0x1p3", "2.5e-3"}) {
    EXPECT_FALSE(parse({"--gain", value}).refused) << value;
  }
  // The option's own check speaks for a finite value out of its range; a non-number is CLI11's.
  const Outcome out_of_range = parse({"--rate-hz", "2000"});
  EXPECT_TRUE(out_of_range.refused);
  EXPECT_NE(out_of_range.message.find("2000"), std::string::npos) << out_of_range.message;
  EXPECT_NE(out_of_range.message.find("--rate-hz"), std::string::npos) << out_of_range.message;
  const Outcome not_a_number = parse({"--gain", "fast"});
  EXPECT_TRUE(not_a_number.refused);
  EXPECT_EQ(not_a_number.exit_code, 2);
  EXPECT_NE(not_a_number.message.find("--gain"), std::string::npos) << not_a_number.message;
}

TEST(NumberChecks, AnIntegerOptionRefusesAValueItsTypeCannotHold) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--count", "99999999999"},
      {"--count", "-99999999999"},
      {"--count", "99999999999999999999"},
      {"--cycles", "-1"},
      {"--cycles", "4294967296"},
      {"--port", "70000"},
      {"--port", "-1"},
      {"--stamp-ns", "99999999999999999999"},
      {"--stamp-ns", "-9223372036854775809"},
      {"--seed", "-1"},
      {"--seed", "18446744073709551616"},
      {"--samples", "-5"},
      {"--samples", "99999999999999999999"},
      {"-c", "99999999999"},
  };
  for (const auto& [flag, value] : bad) {
    const Outcome out = parse({flag, value});
    EXPECT_TRUE(out.refused) << flag << " " << value;
    EXPECT_EQ(out.exit_code, 2) << out.message;
    EXPECT_NE(out.message.find(value), std::string::npos) << out.message;
    EXPECT_NE(out.message.find(flag == "-c" ? "--count" : flag), std::string::npos) << out.message;
  }
  EXPECT_EQ(parse({"--seed", "-1"}).message, "--seed: must be a non-negative integer, got -1");
  EXPECT_EQ(parse({"--stamp-ns", "99999999999999999999"}).message,
            "--stamp-ns: must be an integer from -9223372036854775808 to 9223372036854775807, got "
            "99999999999999999999");
}

TEST(NumberChecks, AnIntegerOptionTakesEveryValueOfItsType) {
  const std::vector<std::pair<std::string, std::string>> good = {
      {"--count", "2147483647"},
      {"--count", "-2147483648"},
      {"--cycles", "4294967295"},
      {"--port", "65535"},
      {"--stamp-ns", "-9223372036854775808"},
      {"--stamp-ns", "9223372036854775807"},
      {"--seed", "18446744073709551615"},
      {"--samples", "0"},
  };
  for (const auto& [flag, value] : good) EXPECT_FALSE(parse({flag, value}).refused) << flag << " " << value;
}

TEST(NumberChecks, AddingThemTwiceChangesNothing) {
  Cli cli;
  const std::string type_before = cli.app.get_option("--rate-hz")->get_type_name();
  const util::NumberCheckCounts again = util::add_number_checks(cli.app);
  EXPECT_EQ(again.floating, cli.counts.floating);
  EXPECT_EQ(again.integer, cli.counts.integer);
  EXPECT_EQ(cli.app.get_option("--rate-hz")->get_type_name(), type_before);  // the help is unchanged
  EXPECT_EQ(cli.app.get_option("--rate-hz")->get_type_name(), "FLOAT:FLOAT in [1 - 1000]");
}

class NeverBuilt final : public util::Application {
 public:
  void run() override {}
  void stop() override {}
};

TEST(NumberChecks, EveryServiceRefusesANonFiniteFlagWithExitTwoBeforeBuildingItself) {
  for (const std::string value : {"nan", "inf", "1e999"}) {
    CLI::App app{"service"};
    double rate_hz = 100;
    app.add_option("--rate-hz", rate_hz)->check(CLI::Range(1.0, 1000.0));
    std::string arg0 = "service", arg1 = "--rate-hz", arg2 = value;
    char* argv[] = {arg0.data(), arg1.data(), arg2.data(), nullptr};
    bool built = false;
    testing::internal::CaptureStderr();
    const int code = util::run_service("service", app, 3, argv, [&] {
      built = true;
      return std::make_unique<NeverBuilt>();
    });
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 2) << value;
    EXPECT_FALSE(built) << value;
    EXPECT_NE(err.find("--rate-hz: must be a finite number, got " + value), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace naoloop
