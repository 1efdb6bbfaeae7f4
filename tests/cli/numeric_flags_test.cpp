// Every numeric flag of every program refuses a value its type cannot hold, while the command line is
// parsed: NaN and infinity (also a decimal beyond a double, 1e999) for a floating-point flag; for an
// integer flag a value beyond 64 bits and, when unsigned, a negative one. Exit 2, the message naming
// the flag and the value.
//
// `naoloop`: the real command tree (the libraries the executable links) is walked here,
// hidden commands and option groups too, and every numeric option is parsed with every bad value. The
// tree's callbacks are removed first, so a value that is let through runs nothing: it shows as a parse
// that did not throw. The walk reads CLI11's type names itself (not through the code under test) and
// fails when it finds too few commands or options, so it cannot pass on an empty tree.
//
// The executables (naoloop and every service): each numeric flag its --help lists is given a bad value
// followed by --help. A refused value fails the parse before --help is acted on (exit 2); a value let
// through shows the help (exit 0) and starts nothing. One flag per program is also given without
// --help, as a user would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "platform/util/exit_codes.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

enum class Kind { kOther, kFloat, kInt, kUint };

const std::vector<std::string> kBadFloats = {"nan",  "-nan",     "NaN",   "inf",
                                             "-inf", "infinity", "1e999", "-1e999"};
const std::string kBeyond64Bits = "99999999999999999999";  // 1e20 > 2^64: no integer type holds it

// The values an integer option of this kind cannot hold, whatever its width.
std::vector<std::string> bad_integers(Kind kind) {
  if (kind == Kind::kUint) return {"-1", kBeyond64Bits};
  return {kBeyond64Bits, "-" + kBeyond64Bits};
}

Kind kind_of(const std::string& type) {
  if (type == "FLOAT") return Kind::kFloat;
  if (type == "INT") return Kind::kInt;
  if (type == "UINT") return Kind::kUint;
  return Kind::kOther;
}

// "FLOAT:POSITIVE" -> {FLOAT}; "[TEXT,FLOAT]" -> {TEXT, FLOAT}: CLI11's type name, then its checks.
std::vector<Kind> element_kinds(std::string type) {
  type = type.substr(0, type.find(':'));
  if (type.size() < 2 || type.front() != '[' || type.back() != ']') return {kind_of(type)};
  std::vector<Kind> kinds;
  std::stringstream list(type.substr(1, type.size() - 2));
  for (std::string item; std::getline(list, item, ',');) kinds.push_back(kind_of(item));
  return kinds;
}

bool is_numeric(Kind kind) { return kind != Kind::kOther; }

struct NumericOption {
  std::vector<std::string> command;  // the subcommands leading to it: {"bag", "plot"}
  std::string flag;                  // as CLI11 names it ("--push-n"); the name of a positional
  bool positional = false;
  std::vector<Kind> elements;  // one, or a tuple's
  std::string where() const {
    std::string text = "naoloop";
    for (const auto& c : command) text += " " + c;
    return text + " " + flag;
  }
};

// The command line that gives `value` to element `index` of the option (the others get "1").
std::vector<std::string> args_for(const NumericOption& option, std::size_t index, const std::string& value) {
  std::vector<std::string> args = option.command;
  if (!option.positional) args.push_back(option.flag);
  for (std::size_t i = 0; i < option.elements.size(); ++i) args.push_back(i == index ? value : "1");
  return args;
}

// --- the naoloop command tree, in this process ---

void for_each_app(CLI::App& app, const std::function<void(CLI::App&)>& visit) {
  visit(app);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) for_each_app(*sub, visit);
}

// Every numeric option below `app`; `named` counts the subcommands met.
void collect(CLI::App& app, std::vector<std::string> command, std::set<const CLI::Option*>& seen,
             std::vector<NumericOption>& out, int& named) {
  for (CLI::Option* option : app.get_options()) {
    if (!seen.insert(option).second) continue;
    // CLI11's name in its errors: the first long name, else the first short one, else the positional's.
    NumericOption found{command, "", false, element_kinds(option->get_type_name())};
    if (!option->get_lnames().empty()) {
      found.flag = "--" + option->get_lnames().front();
    } else if (!option->get_snames().empty()) {
      found.flag = "-" + option->get_snames().front();
    } else {
      found.flag = option->get_name(true);
      found.positional = true;
    }
    if (std::any_of(found.elements.begin(), found.elements.end(), is_numeric)) out.push_back(found);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    std::vector<std::string> below = command;
    if (!sub->get_name().empty()) {  // an option group's options belong to its parent
      below.push_back(sub->get_name());
      ++named;
    }
    collect(*sub, below, seen, out, named);
  }
}

struct Tree {
  CLI::App app{"naoloop"};
  int exit_code = 0;
  Tree() {
    cli::add_all_commands(app, exit_code);
    // Nothing runs: a value let through is a parse that returns.
    for_each_app(app, [](CLI::App& a) {
      a.final_callback({});
      a.parse_complete_callback({});
      a.preparse_callback({});
    });
  }
};

struct Parse {
  bool refused = false;
  int exit_code = 0;
  std::string message;
};

Parse parse(const std::vector<std::string>& args) {
  Tree tree;
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    tree.app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return {true, util::exit_code_of(std::current_exception()), e.what()};
  }
  return {};
}

std::vector<NumericOption> naoloop_options() {
  Tree tree;
  std::set<const CLI::Option*> seen;
  std::vector<NumericOption> out;
  int named = 0;
  collect(tree.app, {}, seen, out, named);
  EXPECT_GE(named, 25) << "the command tree has lost its commands";
  return out;
}

std::size_t count_of(const std::vector<NumericOption>& options, const std::function<bool(Kind)>& wanted) {
  return std::count_if(options.begin(), options.end(), [&](const NumericOption& o) {
    return std::any_of(o.elements.begin(), o.elements.end(), wanted);
  });
}

void expect_refused(const NumericOption& option, std::size_t index, const std::string& value) {
  const Parse result = parse(args_for(option, index, value));
  EXPECT_TRUE(result.refused) << option.where() << " " << value << ": accepted";
  if (!result.refused) return;
  EXPECT_EQ(result.exit_code, 2) << option.where() << " " << value << ": " << result.message;
  EXPECT_NE(result.message.find(option.flag), std::string::npos)
      << option.where() << " " << value << ": " << result.message;
  EXPECT_NE(result.message.find(value), std::string::npos)
      << option.where() << " " << value << ": " << result.message;
}

TEST(NaoloopFlags, EveryFloatingPointOptionOfEveryCommandRefusesNanAndInfinity) {
  const std::vector<NumericOption> options = naoloop_options();
  const std::size_t floats = count_of(options, [](Kind k) { return k == Kind::kFloat; });
  ASSERT_GE(floats, 50u) << "the walk found too few floating-point options to be the real tree";
  for (const NumericOption& option : options) {
    for (std::size_t i = 0; i < option.elements.size(); ++i) {
      if (option.elements[i] != Kind::kFloat) continue;
      for (const std::string& value : kBadFloats) expect_refused(option, i, value);
    }
  }
  std::cout << "checked " << floats << " floating-point options\n";
}

TEST(NaoloopFlags, EveryIntegerOptionOfEveryCommandRefusesAValueItsTypeCannotHold) {
  const std::vector<NumericOption> options = naoloop_options();
  const std::size_t integers = count_of(options, [](Kind k) { return k == Kind::kInt || k == Kind::kUint; });
  ASSERT_GE(integers, 20u) << "the walk found too few integer options to be the real tree";
  ASSERT_GE(count_of(options, [](Kind k) { return k == Kind::kUint; }), 1u);
  for (const NumericOption& option : options) {
    for (std::size_t i = 0; i < option.elements.size(); ++i) {
      if (option.elements[i] != Kind::kInt && option.elements[i] != Kind::kUint) continue;
      for (const std::string& value : bad_integers(option.elements[i])) expect_refused(option, i, value);
    }
  }
  std::cout << "checked " << integers << " integer options\n";
}

// --- the executables, as processes ---

const std::string kBin = NAOLOOP_BIN_DIR;

struct HelpOption {
  std::string flag;
  std::vector<Kind> elements;
};

// The numeric options a --help lists: "  -n,--push-n FLOAT:POSITIVE  text" -> {"--push-n", {FLOAT}}.
std::vector<HelpOption> numeric_options_in_help(const std::string& help) {
  std::vector<HelpOption> out;
  std::stringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  -", 0) != 0) continue;
    std::stringstream words(line);
    std::string names;
    std::string type;
    words >> names >> type;
    const std::vector<Kind> kinds = element_kinds(type);
    if (!std::any_of(kinds.begin(), kinds.end(), is_numeric)) continue;
    std::string flag = names.substr(names.rfind(',') + 1);  // the last name: the long one
    out.push_back({flag, kinds});
  }
  return out;
}

struct ProcessRun {
  int status;
  std::string output;
};

ProcessRun run_process(const std::vector<std::string>& argv) {
  // Each ends at its parse (ms); the bound only turns a program that keeps running into a failure.
  const test::CommandResult result = test::run_command(argv, std::chrono::seconds(60));
  return {result.status, result.output};
}

void expect_exit_2_naming(const std::vector<std::string>& argv, const std::string& flag,
                          const std::string& value) {
  std::string line;
  for (const auto& a : argv) line += a + " ";
  const ProcessRun result = run_process(argv);
  EXPECT_EQ(result.status, 2) << line << "\n" << result.output;
  EXPECT_NE(result.output.find(flag), std::string::npos) << line << "\n" << result.output;
  EXPECT_NE(result.output.find(value), std::string::npos) << line << "\n" << result.output;
}

std::vector<std::string> service_names() {
  std::vector<std::string> names;
  std::stringstream list(NAOLOOP_SERVICES);
  for (std::string name; std::getline(list, name, ',');) names.push_back(name);
  return names;
}

TEST(ServiceFlags, EveryNumericFlagOfEveryServiceRefusesNanInfinityAndOverflow) {
  const std::vector<std::string> services = service_names();
  ASSERT_GE(services.size(), 3u);
  for (const std::string& service : services) {
    const std::string binary = kBin + "/" + service;
    const ProcessRun help = run_process({binary, "--help"});
    ASSERT_EQ(help.status, 0) << binary << "\n" << help.output;
    const std::vector<HelpOption> options = numeric_options_in_help(help.output);
    std::size_t floats = 0;
    for (const HelpOption& option : options) {
      for (std::size_t i = 0; i < option.elements.size(); ++i) {
        const Kind kind = option.elements[i];
        std::vector<std::string> values;
        if (kind == Kind::kFloat) {
          ++floats;
          values = {"nan", "-inf", "1e999"};
        } else if (kind == Kind::kInt || kind == Kind::kUint) {
          values = bad_integers(kind);
        }
        for (const std::string& value : values) {
          std::vector<std::string> argv = {binary, option.flag};
          for (std::size_t j = 0; j < option.elements.size(); ++j) argv.push_back(j == i ? value : "1");
          argv.push_back("--help");
          expect_exit_2_naming(argv, option.flag, value);
        }
      }
    }
    EXPECT_GE(floats, 1u) << service << ": no floating-point flag in its --help:\n" << help.output;
    // As a user gives it: every service has --duration-s.
    expect_exit_2_naming({binary, "--duration-s", "nan"}, "--duration-s", "nan");
  }
}

TEST(NaoloopFlags, TheExecutableRefusesABadNumberOfEachCommandWithExitTwo) {
  const std::vector<NumericOption> options = naoloop_options();
  std::set<std::vector<std::string>> commands_done;
  for (const NumericOption& option : options) {
    if (option.positional || !commands_done.insert(option.command).second) continue;
    const auto at = std::find_if(option.elements.begin(), option.elements.end(), is_numeric);
    const std::size_t index = static_cast<std::size_t>(at - option.elements.begin());
    const std::string value = *at == Kind::kFloat ? "nan" : bad_integers(*at).front();
    std::vector<std::string> argv = {kBin + "/naoloop"};
    for (const std::string& a : args_for(option, index, value)) argv.push_back(a);
    argv.push_back("--help");
    expect_exit_2_naming(argv, option.flag, value);
  }
  EXPECT_GE(commands_done.size(), 20u);
}

// The instance that printed a NaN matrix: fk's --joints takes NAME=RAD pairs in one string.
TEST(NaoloopFlags, FkRefusesAJointAngleThatIsNotFinite) {
  for (const std::string value : {"nan", "inf", "-inf", "1e999"}) {
    expect_exit_2_naming(
        {kBin + "/naoloop", "fk", "--from", "torso", "--to", "Head", "--joints", "HeadYaw=" + value},
        "--joints", value);
  }
}

}  // namespace
}  // namespace naoloop
