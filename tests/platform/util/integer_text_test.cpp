// Text to an integer type: the whole text, decimal digits, inside the type and the caller's range.
#include "platform/util/integer_text.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace naoloop::util {
namespace {

TEST(IntegerText, ReadsEveryValueOfTheDestinationType) {
  EXPECT_EQ(integer_from_text<int>("-2147483648"), -2147483647 - 1);
  EXPECT_EQ(integer_from_text<std::uint16_t>("65535"), 65535);
  EXPECT_EQ(integer_from_text<std::uint64_t>("18446744073709551615"), UINT64_MAX);
  EXPECT_EQ(integer_from_text<std::size_t>("007"), 7u);
}

TEST(IntegerText, TextThatIsNotOneWholeNumberOfTheTypeIsNothing) {
  for (const char* text : {"", " 5", "5 ", "+5", "5x", "3.7", "1e3", "0x10", "-", "--1"}) {
    EXPECT_FALSE(integer_from_text<int>(text).has_value()) << "'" << text << "'";
  }
  EXPECT_FALSE(integer_from_text<unsigned>("-1").has_value());  // sscanf("%u") reads 4294967295
  EXPECT_FALSE(integer_from_text<std::uint16_t>("65536").has_value());
  EXPECT_FALSE(integer_from_text<int>("2147483648").has_value());
  EXPECT_FALSE(integer_from_text<std::uint64_t>("18446744073709551616").has_value());
}

TEST(IntegerText, AValueOutsideTheRangeIsAnInputErrorNamingTheSourceAndTheRange) {
  EXPECT_EQ(integer_from_text<int>("232", "ROS_DOMAIN_ID", "", 0, 232), 232);
  try {
    integer_from_text<int>("233", "--domain", "", 0, 232);
    FAIL() << "233 accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--domain: must be an integer in [0, 232], got '233'");
  }
  try {
    integer_from_text<std::uint16_t>("70000", "--gc", "port");
    FAIL() << "70000 accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--gc: port: must be an integer in [0, 65535], got '70000'");
  }
}

}  // namespace
}  // namespace naoloop::util
