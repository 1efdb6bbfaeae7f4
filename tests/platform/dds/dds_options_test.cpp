#include "platform/dds/dds_options.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "platform/util/input_error.h"

namespace naoloop::dds {
namespace {

class DdsOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("NAOLOOP_DOMAIN");
    unsetenv("NAOLOOP_DDS_PROFILE");
  }
  void TearDown() override { SetUp(); }
};

TEST_F(DdsOptionsTest, DefaultsToDomainZeroAndLoopback) {
  const DdsOptions options = resolve_dds_options(std::nullopt, std::nullopt);
  EXPECT_EQ(options.domain_id, 0);
  EXPECT_EQ(options.profile, "loopback");
  EXPECT_NE(transport_profile_path(options.profile).find("config/dds/loopback.xml"), std::string::npos);
}

TEST_F(DdsOptionsTest, EnvironmentOverridesDefaultsAndFlagsOverrideEnvironment) {
  setenv("NAOLOOP_DOMAIN", "42", 1);
  setenv("NAOLOOP_DDS_PROFILE", "discovery-client", 1);
  DdsOptions options = resolve_dds_options(std::nullopt, std::nullopt);
  EXPECT_EQ(options.domain_id, 42);
  EXPECT_EQ(options.profile, "discovery-client");
  options = resolve_dds_options(7, std::string("loopback"));
  EXPECT_EQ(options.domain_id, 7);
  EXPECT_EQ(options.profile, "loopback");
}

TEST_F(DdsOptionsTest, RejectsBadDomainNamingTheSource) {
  setenv("NAOLOOP_DOMAIN", "twelve", 1);
  try {
    resolve_dds_options(std::nullopt, std::nullopt);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("NAOLOOP_DOMAIN"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("twelve"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_dds_options(233, std::nullopt), std::invalid_argument);
  EXPECT_THROW(resolve_dds_options(-1, std::nullopt), std::invalid_argument);
}

TEST_F(DdsOptionsTest, ADomainThatIsNotOneWholeNumberInRangeIsAnInputError) {
  // std::stoi skipped the space and the '+'; 4294967338 is 42 in 32 bits.
  for (const char* text : {" 7", "+7", "7 ", "4294967338", "233", "-1", "0x10"}) {
    setenv("NAOLOOP_DOMAIN", text, 1);
    try {
      resolve_dds_options(std::nullopt, std::nullopt);
      ADD_FAILURE() << "'" << text << "' accepted";
    } catch (const util::InputError& e) {
      EXPECT_EQ(e.source(), "NAOLOOP_DOMAIN") << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 232]"), std::string::npos) << e.what();
    }
  }
}

TEST_F(DdsOptionsTest, RejectsUnknownProfileListingTheKnownOnes) {
  try {
    resolve_dds_options(std::nullopt, std::string("wifi"));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("wifi"), std::string::npos);
    EXPECT_NE(what.find("loopback"), std::string::npos);
    EXPECT_NE(what.find("lan"), std::string::npos);
  }
  EXPECT_THROW(resolve_dds_options(std::nullopt, std::string("/nonexistent/profile.xml")),
               std::invalid_argument);
}

TEST_F(DdsOptionsTest, ConfigDirFollowsEnvironment) {
  setenv("NAOLOOP_CONFIG_DIR", "/tmp/naoloop-config-test", 1);
  EXPECT_EQ(config_dir(), "/tmp/naoloop-config-test");
  unsetenv("NAOLOOP_CONFIG_DIR");
  EXPECT_EQ(config_dir(), std::string(NAOLOOP_SOURCE_DIR) + "/config");
}

}  // namespace
}  // namespace naoloop::dds
