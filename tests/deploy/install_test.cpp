// deploy/robot/install.sh into a temporary directory standing in for the robot's root: what lands
// where with which mode, the environment file the units read, the units' syntax (systemd-analyze
// verify when present, and always the project's own check), a dry run, bad arguments, and a
// library ldd cannot find.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace naoloop {
namespace {

namespace fs = std::filesystem;

const std::string kSource = NAOLOOP_SOURCE_DIR;
const std::string kBuild = fs::path(NAOLOOP_BIN_DIR).parent_path().string();
const std::string kHome = "/home/nao";

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Outcome shell(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > " + log.string() + " 2>&1").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(log)};
}

class Install : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naoloop_install_" + std::to_string(::getpid()));
    root_ = dir_ / "root";
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome install(const std::string& args, const std::string& build_dir = kBuild) {
    return shell(kSource + "/deploy/robot/install.sh --target " + root_.string() + " --build-dir " +
                     build_dir + " " + args,
                 dir_ / "install.log");
  }
  fs::path home() const { return root_ / kHome.substr(1); }

  fs::path dir_;
  fs::path root_;
};

fs::perms mode_of(const fs::path& path) { return fs::status(path).permissions() & fs::perms::all; }

std::map<std::string, std::string> read_env(const fs::path& path) {
  std::map<std::string, std::string> env;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq != std::string::npos) env[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return env;
}

// The unit syntax these units use, checked line by line: known sections and keys, every ExecStart
// an executable of the root (%h = the robot's home), every ${VAR} defined in the environment file.
void check_unit(const fs::path& unit, const fs::path& root, const std::map<std::string, std::string>& env) {
  const std::map<std::string, std::set<std::string>> keys = {
      {"Unit", {"Description", "After", "Wants", "Requires"}},
      {"Service",
       {"Type", "EnvironmentFile", "Environment", "ExecStart", "Restart", "RestartSec",
        "RestartPreventExitStatus", "KillSignal", "TimeoutStopSec"}},
      {"Install", {"WantedBy"}}};
  std::ifstream in(unit);
  std::string section;
  std::set<std::string> seen_sections;
  int exec_starts = 0;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string where = unit.filename().string() + ":" + std::to_string(number) + ": ";
    if (line.empty() || line[0] == '#') continue;
    if (line.front() == '[') {
      ASSERT_EQ(line.back(), ']') << where << line;
      section = line.substr(1, line.size() - 2);
      ASSERT_TRUE(keys.count(section)) << where << "unknown section " << section;
      seen_sections.insert(section);
      continue;
    }
    const auto eq = line.find('=');
    ASSERT_NE(eq, std::string::npos) << where << line;
    const std::string key = line.substr(0, eq);
    std::string value = line.substr(eq + 1);
    ASSERT_FALSE(section.empty()) << where << "a key before any section";
    EXPECT_TRUE(keys.at(section).count(key)) << where << "unknown key " << key << " in [" << section << "]";
    EXPECT_FALSE(value.empty()) << where << line;
    for (auto at = value.find("%h"); at != std::string::npos; at = value.find("%h"))
      value.replace(at, 2, kHome);
    if (key == "ExecStart") {
      ++exec_starts;
      const std::string program = value.substr(0, value.find(' '));
      ASSERT_EQ(program.front(), '/') << where << "ExecStart needs an absolute path";
      EXPECT_EQ(::access((root.string() + program).c_str(), X_OK), 0)
          << where << program << " is not installed";
      const std::regex variable(R"(\$\{([A-Z_]+)\})");
      for (std::sregex_iterator it(value.begin(), value.end(), variable), end; it != end; ++it) {
        EXPECT_TRUE(env.count((*it)[1])) << where << (*it)[1] << " is not in robot.env";
      }
    }
    if (key == "EnvironmentFile") {
      EXPECT_TRUE(fs::exists(root.string() + value)) << where << value;
    }
    if (key == "RestartPreventExitStatus") {
      EXPECT_EQ(value, "2") << where;
    }
  }
  EXPECT_EQ(seen_sections, (std::set<std::string>{"Unit", "Service", "Install"})) << unit;
  EXPECT_EQ(exec_starts, 1) << unit;
}

TEST_F(Install, PutsBinariesConfigurationUnitsAndTheRobotsSettingsIntoTheTargetRoot) {
  const auto out = install("--robot-id nao-190 --profile lan --domain 190 --player 3 --team 12 --libs none");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  EXPECT_NE(out.output.find("ldd: none missing"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("needs glibc >= 2."), std::string::npos) << out.output;
  for (const char* name :
       {"naoloop-sensing", "naoloop-marker-detection", "naoloop-stability", "naoloop-team"}) {
    const fs::path binary = home() / "naoloop/bin" / name;
    ASSERT_TRUE(fs::exists(binary)) << binary;
    EXPECT_EQ(mode_of(binary), static_cast<fs::perms>(0755)) << binary;
    EXPECT_EQ(fs::file_size(binary), fs::file_size(fs::path(NAOLOOP_BIN_DIR) / name)) << binary;
  }
  EXPECT_FALSE(fs::exists(home() / "naoloop/lib"));  // --libs none
  std::size_t config_files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kSource + "/config")) {
    if (!entry.is_regular_file()) continue;
    ++config_files;
    const fs::path copy = home() / "naoloop/config" / fs::relative(entry.path(), kSource + "/config");
    ASSERT_TRUE(fs::exists(copy)) << copy;
    EXPECT_EQ(read_text(copy), read_text(entry.path())) << copy;
    EXPECT_EQ(mode_of(copy), static_cast<fs::perms>(0644)) << copy;
  }
  EXPECT_GE(config_files, 20u);
  EXPECT_TRUE(fs::exists(home() / "naoloop/config/robots/cameras.yaml"));

  const auto env = read_env(home() / ".config/naoloop/robot.env");
  EXPECT_EQ(env.at("NAOLOOP_ROBOT_ID"), "nao-190");
  EXPECT_EQ(env.at("NAOLOOP_DDS_PROFILE"), "lan");
  EXPECT_EQ(env.at("NAOLOOP_DOMAIN"), "190");
  EXPECT_EQ(env.at("NAOLOOP_PLAYER"), "3");
  EXPECT_EQ(env.at("NAOLOOP_TEAM"), "12");
  EXPECT_EQ(env.at("NAOLOOP_CAMERAS"), "v4l2");

  const fs::path units = home() / ".config/systemd/user";
  const fs::path expanded = dir_ / "units";  // %h spelled out, for systemd-analyze outside the robot
  fs::create_directories(expanded);
  int count = 0;
  for (const auto& entry : fs::directory_iterator(units)) {
    ++count;
    EXPECT_EQ(mode_of(entry.path()), static_cast<fs::perms>(0644)) << entry.path();
    check_unit(entry.path(), root_, env);
    std::string text = read_text(entry.path());
    for (auto at = text.find("%h"); at != std::string::npos; at = text.find("%h"))
      text.replace(at, 2, home().string());
    std::ofstream(expanded / entry.path().filename()) << text;
  }
  EXPECT_EQ(count, 4);
  if (std::system("command -v systemd-analyze > /dev/null 2>&1") == 0) {
    const auto verify = shell("cd " + expanded.string() + " && systemd-analyze verify --man=no ./*.service",
                              dir_ / "verify.log");
    EXPECT_EQ(verify.exit_code, 0) << verify.output;
    EXPECT_EQ(verify.output, "") << verify.output;  // unknown keys are only warnings
  }

  // A second install keeps the robot's settings.
  std::ofstream(home() / ".config/naoloop/robot.env", std::ios::app) << "# edited on the robot\n";
  const auto again = install("--libs none");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(read_text(home() / ".config/naoloop/robot.env").find("# edited on the robot"), std::string::npos);
}

TEST_F(Install, ADryRunWritesNothingAndListsWhatItWouldBundle) {
  const auto out = install("--robot-id nao-190 --dry-run");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  EXPECT_TRUE(fs::is_empty(root_));
  EXPECT_NE(out.output.find("would: install -D -m 0755"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("install.sh: bundling "), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("libfastrtps.so"), std::string::npos) << out.output;  // Fast DDS goes along
  EXPECT_EQ(out.output.find("/libc.so.6"), std::string::npos) << out.output;      // the robot's own
  EXPECT_NE(out.output.find("would: write"), std::string::npos) << out.output;
  // A robot whose glibc is older than the build's: refused, saying why.
  const auto old = install("--robot-id nao-190 --dry-run --libs none --robot-glibc 2.17");
  EXPECT_EQ(old.exit_code, 1) << old.output;
  EXPECT_NE(old.output.find("the robot's glibc 2.17 is older than"), std::string::npos) << old.output;
}

TEST_F(Install, NamesALibraryLddCannotFindAndInstallsNothing) {
  const fs::path build = dir_ / "build";
  fs::create_directories(build / "bin");
  for (const char* name :
       {"naoloop-sensing", "naoloop-marker-detection", "naoloop-stability", "naoloop-team"}) {
    fs::copy_file(NAOLOOP_DEPLOY_FIXTURE, build / "bin" / name);  // without its library beside it
  }
  const auto out = install("--robot-id nao-190 --libs none", build.string());
  EXPECT_EQ(out.exit_code, 1) << out.output;
  EXPECT_NE(out.output.find("library not found: naoloop-sensing: libnaoloop_deploy_fixture_lib.so"),
            std::string::npos)
      << out.output;
  EXPECT_TRUE(fs::is_empty(root_));
}

TEST_F(Install, RefusesBadArgumentsWithExit2NamingThem) {
  for (const auto& [args, flag] :
       std::map<std::string, std::string>{{"--robot-id nao-190 --profile wifi", "--profile"},
                                          {"--robot-id 'nao 7'", "--robot-id"},
                                          {"--libs none", "--robot-id: required"},
                                          {"--robot-id nao-190 --player 9", "--player"},
                                          {"--robot-id nao-190 --bogus", "--bogus"}}) {
    const auto out = install(args);
    EXPECT_EQ(out.exit_code, 2) << args << ": " << out.output;
    EXPECT_NE(out.output.find(flag), std::string::npos) << args << ": " << out.output;
  }
  EXPECT_TRUE(fs::is_empty(root_));
}

}  // namespace
}  // namespace naoloop
