// naoloop-stability's config file and its one check of a controller name.
#include "motion/stability_control/service_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "motion/stability/balance_controller.h"
#include "platform/util/input_error.h"

namespace naoloop::stability_control {
namespace {

namespace fs = std::filesystem;

class ConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("naoloop-stability-config-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  std::string message_of(const std::string& path, const GivenOnCommandLine& given = {}) {
    StabilityConfig config;
    try {
      apply_config_file(path, given, config);
    } catch (const util::InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir;
};

TEST(ControllerName, EveryListedControllerIsAcceptedAndAnUnknownOneListsThemAll) {
  const auto names = stability::balance_controller_names();
  ASSERT_FALSE(names.empty());
  for (const auto& name : names) EXPECT_NO_THROW(check_controller_name(name, "--controller")) << name;
  try {
    check_controller_name("magic", "--controller");
    FAIL();
  } catch (const util::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--controller"), std::string::npos) << what;
    EXPECT_NE(what.find("magic"), std::string::npos) << what;
    for (const auto& name : names) EXPECT_NE(what.find(name), std::string::npos) << name << ": " << what;
  }
}

TEST_F(ConfigFile, TheFileNamesTheControllerAndTheCommandLineWins) {
  const auto names = stability::balance_controller_names();
  for (const auto& name : names) {
    const std::string path = write("stability.yaml", "controller: " + name + "\nrate_hz: 100\n");
    StabilityConfig config;
    config.controller = "flag-default";
    apply_config_file(path, {}, config);
    EXPECT_EQ(config.controller, name);
    EXPECT_DOUBLE_EQ(config.rate_hz, 100.0);

    StabilityConfig flagged;
    flagged.controller = "from-the-flag";
    flagged.rate_hz = 50.0;
    GivenOnCommandLine given;
    given.controller = true;
    given.rate_hz = true;
    apply_config_file(path, given, flagged);
    EXPECT_EQ(flagged.controller, "from-the-flag");
    EXPECT_DOUBLE_EQ(flagged.rate_hz, 50.0);
  }
}

TEST_F(ConfigFile, ParameterFilesAreFoundBesideTheConfigFile) {
  write("my_walk.yaml", "{}\n");
  const std::string path = write("stability.yaml", "walk_config: my_walk.yaml\n");
  StabilityConfig config;
  apply_config_file(path, {}, config);
  EXPECT_EQ(fs::path(config.walk_config), dir / "my_walk.yaml");
  EXPECT_NE(message_of(write("missing.yaml", "balance_config: nowhere.yaml\n")).find("balance_config"),
            std::string::npos);
}

TEST_F(ConfigFile, BadContentNamesTheFileAndTheField) {
  const std::string unknown = write("unknown.yaml", "controller: magic\n");
  const std::string what = message_of(unknown);
  EXPECT_NE(what.find(unknown), std::string::npos) << what;
  EXPECT_NE(what.find("controller"), std::string::npos) << what;
  EXPECT_NE(what.find("magic"), std::string::npos) << what;
  EXPECT_NE(what.find(stability::balance_controller_names().front()), std::string::npos) << what;
  EXPECT_NE(message_of(write("typo.yaml", "controler: none\n")).find("controler"), std::string::npos);
  EXPECT_NE(message_of(write("rate.yaml", "rate_hz: 0\n")).find("rate_hz"), std::string::npos);
  // The flag wins: an unknown name in the file does not matter when --controller is given.
  GivenOnCommandLine given;
  given.controller = true;
  EXPECT_EQ(message_of(unknown, given), "");
}

}  // namespace
}  // namespace naoloop::stability_control

namespace naoloop::stability_control {
namespace {

TEST_F(ConfigFile, TheEngineAndThePreviewFileComeFromTheFileUnlessTheCommandLineGaveThem) {
  write("preview.yaml", "step_s: 0.25\n");
  const std::string path = write("stability.yaml", "engine: preview\npreview_config: preview.yaml\n");
  StabilityConfig config;
  apply_config_file(path, {}, config);
  EXPECT_EQ(config.engine, "preview");
  EXPECT_EQ(config.preview_config, (dir / "preview.yaml").string());
  StabilityConfig flagged;
  flagged.engine = "walk2014";
  GivenOnCommandLine given;
  given.engine = true;
  apply_config_file(path, given, flagged);
  EXPECT_EQ(flagged.engine, "walk2014");
  const std::string bad = write("bad.yaml", "engine: magic\n");
  const std::string what = message_of(bad);
  EXPECT_NE(what.find("engine"), std::string::npos) << what;
  EXPECT_NE(what.find("preview"), std::string::npos) << what;
}

}  // namespace
}  // namespace naoloop::stability_control
