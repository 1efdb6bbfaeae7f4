// Bad input exits 2 and says where: every tool and service is run as a real process with a catalogue
// of bad files, flags and values. Each case checks the exit code (2), that stderr names the file or
// flag at fault, and that no raw library message ("map::at", "basic_string", "yaml-cpp:", "OpenCV(",
// "[json.exception", urdfdom's source lines) reaches the user.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace naoloop {
namespace {

namespace fs = std::filesystem;

const std::string kBin = NAOLOOP_BIN_DIR;
const std::string kSource = NAOLOOP_SOURCE_DIR;

struct BadInputCase {
  std::string name;
  std::vector<std::string> argv;             // "{dir}" is replaced by the case's directory
  std::map<std::string, std::string> files;  // written into the case's directory first
  std::vector<std::string> env;              // NAME=VALUE added to the environment
  std::string must_mention;                  // the file or flag stderr names ("{dir}" replaced)
};

// gtest prints a case by its name (not its bytes).
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

struct Outcome {
  int exit_code = -1;
  std::string stderr_text;
};

std::string expand(std::string text, const fs::path& dir) {
  const std::string key = "{dir}";
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    text.replace(at, key.size(), dir.string());
    at += dir.string().size();
  }
  return text;
}

// Runs the process with stdout discarded and stderr captured; kills it after `limit`.
Outcome run(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env,
            const fs::path& err_file, std::chrono::seconds limit = std::chrono::seconds(60)) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
  for (const auto& e : extra_env) env_strings.push_back(e);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (auto& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  Outcome out;
  if (spawned != 0) return out;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(err_file);
  std::stringstream text;
  text << in.rdbuf();
  out.stderr_text = text.str();
  return out;
}

const std::string kNaoloop = kBin + "/naoloop";
const std::string kSensing = kBin + "/naoloop-sensing";
const std::string kDetection = kBin + "/naoloop-marker-detection";
const std::string kSolver = kBin + "/naoloop-calibration-solver";
const std::string kTeam = kBin + "/naoloop-team";
const std::string kBehaviour = kBin + "/naoloop-behaviour";

// A samples file that is sound but for what each case spoils.
std::string samples_json(const std::string& robot_id_value, const std::string& camera_value) {
  return R"({"format": "naoloop-calibration-samples", "version": 1, "robot_id": )" + robot_id_value +
         R"(, "samples": [{"id": "s0", "camera": )" + camera_value +
         R"(, "joint_angles_rad": {}, "corners": []}]})";
}

std::vector<BadInputCase> catalogue() {
  const std::string not_mcap = "this is not an MCAP file\n";
  return {
      // --- naoloop: flags and values ---
      {"FkJointValueNotANumber",
       {kNaoloop, "fk", "--from", "torso", "--to", "Head", "--joints", "HeadYaw=abc"},
       {},
       {},
       "--joints"},
      {"FkUnknownLink", {kNaoloop, "fk", "--from", "nosuchlink", "--to", "Head"}, {}, {}, "--from"},
      {"FkUnknownJoint",
       {kNaoloop, "fk", "--from", "torso", "--to", "Head", "--joints", "NoJoint=0.1"},
       {},
       {},
       "--joints"},
      {"FkMissingUrdf",
       {kNaoloop, "fk", "--urdf", "{dir}/missing.urdf", "--from", "torso", "--to", "Head"},
       {},
       {},
       "{dir}/missing.urdf"},
      {"FkMalformedUrdf",
       {kNaoloop, "fk", "--urdf", "{dir}/bad.urdf", "--from", "torso", "--to", "Head"},
       {{"bad.urdf", "<robot name='x'><link name='a'/><joint name='j' type='revolute'></robot>"}},
       {},
       "{dir}/bad.urdf"},
      {"UnknownDomainFlag", {kNaoloop, "topics", "--wait-s", "0.1", "--domain", "abc"}, {}, {}, "--domain"},
      {"DomainOutOfRangeFromEnvironment",
       {kNaoloop, "topics", "--wait-s", "0.1"},
       {},
       {"NAOLOOP_DOMAIN=300"},
       "NAOLOOP_DOMAIN"},
      {"UnknownDdsProfile",
       {kNaoloop, "topics", "--wait-s", "0.1", "--dds-profile", "nosuch"},
       {},
       {},
       "--dds-profile"},
      {"MalformedDdsProfileFile",
       {kNaoloop, "topics", "--wait-s", "0.1", "--dds-profile", "{dir}/broken.xml"},
       {{"broken.xml", "<dds><profiles><participant profile_name=\"x\"></dds>"}},
       {},
       "{dir}/broken.xml"},
      {"EchoUnknownTopic",
       {kNaoloop, "echo", "nosuch_topic", "--count", "1", "--timeout-s", "1"},
       {},
       {},
       "nosuch_topic"},
      // --- naoloop: files ---
      {"SolveSamplesNotJson",
       {kNaoloop, "solve", "--samples", "{dir}/s.json"},
       {{"s.json", "{\"format\": "}},
       {},
       "{dir}/s.json"},
      {"SolveSamplesRobotIdNotAString",
       {kNaoloop, "solve", "--samples", "{dir}/s.json"},
       {{"s.json", samples_json("7", "\"bottom\"")}},
       {},
       "robot_id"},
      {"SolveSamplesCameraNotAString",
       {kNaoloop, "solve", "--samples", "{dir}/s.json"},
       {{"s.json", samples_json("\"nao-1\"", "[1, 2]")}},
       {},
       "camera"},
      {"SolveUnknownDiffMode",
       {kNaoloop, "solve", "--samples", "{dir}/s.json", "--diff", "sideways"},
       {{"s.json", samples_json("\"nao-1\"", "\"bottom\"")}},
       {},
       "--diff"},
      {"SolveFromNotMcap",
       {kNaoloop, "solve", "--from", "{dir}/r.mcap"},
       {{"r.mcap", not_mcap}},
       {},
       "{dir}/r.mcap"},
      {"TeamMethodUnknown",
       {kTeam, "--robot", "nao-2", "--player", "2", "--method", "striker_first"},
       {},
       {},
       "--method"},
      {"SimTeamMethodUnknown", {kNaoloop, "sim-team", "--method", "striker_first"}, {}, {}, "--method"},
      {"BehaviourRateOutOfRange", {kBehaviour, "--robot", "nao-2", "--rate-hz", "0"}, {}, {}, "--rate-hz"},
      {"BehaviourMalformedFormation",
       {kBehaviour, "--robot", "nao-2", "--formation", "{dir}/f.yaml"},
       {{"f.yaml", "keeper: [unclosed\n"}},
       {},
       "{dir}/f.yaml"},
      {"GameControllerPortOutOfRange",
       {kNaoloop, "game-controller", "--script", "half", "--port", "70000"},
       {},
       {},
       "--port"},
      {"SolveSessionDirNotASession",
       {kNaoloop, "solve", "--session-dir", "{dir}"},
       {{"s.json", samples_json("\"nao-1\"", "\"bottom\"")}},
       {},
       "not a stored calibration session"},
      {"SolveSessionDirWithoutSamples",
       {kNaoloop, "solve", "--session-dir", "{dir}/sessions/nao-1/s1"},
       {{"sessions/nao-1/s1/wire/.keep", ""}},
       {},
       "holds no sample"},
      {"BagInfoNotMcap",
       {kNaoloop, "bag", "info", "{dir}/r.mcap"},
       {{"r.mcap", not_mcap}},
       {},
       "{dir}/r.mcap"},
      {"ReplayNotMcap",
       {kNaoloop, "replay", "{dir}/r.mcap", "--wait-s", "0"},
       {{"r.mcap", not_mcap}},
       {},
       "{dir}/r.mcap"},
      // --- YAML files: yaml-cpp's own messages never reach the user ---
      {"SolveSettingsUnknownKey",
       {kNaoloop, "solve", "--samples", "{dir}/s.json", "--config", "{dir}/settings.yaml"},
       {{"s.json", samples_json("\"nao-1\"", "\"bottom\"")}, {"settings.yaml", "no_such_setting: 3\n"}},
       {},
       "{dir}/settings.yaml"},
      {"PosesFileIsAScalar",
       {kNaoloop, "observe", "--poses", "{dir}/poses.yaml"},
       {{"poses.yaml", "just a line\n"}},
       {},
       "{dir}/poses.yaml"},
      {"CameraFileWithWrongType",
       {kNaoloop, "observe", "--cameras", "{dir}/cameras.yaml"},
       {{"cameras.yaml", "top: [1, 2]\n"}},
       {},
       "{dir}/cameras.yaml"},
      {"DetectionBoardNotYaml",
       {kDetection, "--duration-s", "1", "--board", "{dir}/board.yaml"},
       {{"board.yaml", "squares_x: [\n"}},
       {},
       "{dir}/board.yaml"},
      // --- services ---
      {"SensingMalformedDdsProfileFile",
       {kSensing, "--robot", "nao-1", "--duration-s", "1", "--dds-profile", "{dir}/broken.xml"},
       {{"broken.xml", "<dds><profiles>"}},
       {},
       "{dir}/broken.xml"},
      {"SensingRateOutOfRange", {kSensing, "--robot", "nao-1", "--rate-hz", "0"}, {}, {}, "--rate-hz"},
      {"SensingRobotIdThatIsAPath",
       {kSensing, "--robot", "../../etc", "--duration-s", "1"},
       {},
       {},
       "--robot"},
      {"CalibrateRobotIdThatIsAPath", {kNaoloop, "calibrate", "--robot", "a/b"}, {}, {}, "--robot"},
      {"DetectionMissingBoard", {kDetection, "--board", "{dir}/missing.yaml"}, {}, {}, "--board"},
      {"DetectionUnknownDdsProfile",
       {kDetection, "--duration-s", "1", "--dds-profile", "nosuch"},
       {},
       {},
       "--dds-profile"},
      {"SolverMalformedDdsProfileFile",
       {kSolver, "--station-dir", "{dir}/station", "--duration-s", "1", "--dds-profile", "{dir}/broken.xml"},
       {{"broken.xml", "not xml at all"}},
       {},
       "{dir}/broken.xml"},
      {"SolverDomainNotANumber",
       {kSolver, "--station-dir", "{dir}/station", "--duration-s", "1", "--domain", "x"},
       {},
       {},
       "--domain"},
  };
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, ExitsTwoAndNamesTheFileOrFlag) {
  const BadInputCase& c = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("naoloop-bad-input-" + c.name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, content] : c.files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << content;
  }
  std::vector<std::string> argv;
  for (const auto& a : c.argv) argv.push_back(expand(a, dir));
  const Outcome out = run(argv, c.env, dir / "stderr.txt");
  EXPECT_EQ(out.exit_code, 2) << out.stderr_text;
  EXPECT_NE(out.stderr_text.find(expand(c.must_mention, dir)), std::string::npos)
      << "stderr does not name '" << expand(c.must_mention, dir) << "':\n"
      << out.stderr_text;
  for (const char* raw : {"map::at", "basic_string", "yaml-cpp:", "OpenCV(", "[json.exception", "stoi",
                          "stod", "urdf_parser/"}) {
    EXPECT_EQ(out.stderr_text.find(raw), std::string::npos) << "raw library message '" << raw << "':\n"
                                                            << out.stderr_text;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<BadInputCase>& info) { return info.param.name; });

}  // namespace
}  // namespace naoloop
