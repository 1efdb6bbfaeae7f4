// The JSON integer helper: only a JSON integer inside its destination type and the caller's range.
#include "platform/config/json_integer.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace naoloop::config {
namespace {

using nlohmann::json;

// The message of the InputError json_integer<T> raises for `text` ("" if it raises none).
template <class T>
std::string refusal(const std::string& text, T min = std::numeric_limits<T>::min(),
                    T max = std::numeric_limits<T>::max()) {
  try {
    json_integer<T>(json::parse(text), "f.json", "n", min, max);
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonInteger, ReadsEveryValueOfTheDestinationType) {
  EXPECT_EQ(json_integer<int>(json::parse("2147483647"), "f.json", "n"), 2147483647);
  EXPECT_EQ(json_integer<int>(json::parse("-2147483648"), "f.json", "n"), -2147483647 - 1);
  EXPECT_EQ(json_integer<std::uint64_t>(json::parse("18446744073709551615"), "f.json", "n"), UINT64_MAX);
  EXPECT_EQ(json_integer<std::int64_t>(json::parse("-9223372036854775808"), "f.json", "n"), INT64_MIN);
  EXPECT_EQ(json_integer<std::uint8_t>(json::parse("255"), "f.json", "n"), 255);
  EXPECT_EQ(json_integer<std::int16_t>(json(-3), "f.json", "n", -5, 5), -3);  // a signed json holding -3
  EXPECT_EQ(json_integer<std::uint32_t>(json(7), "f.json", "n"), 7u);         // a signed json holding 7
}

TEST(JsonInteger, ANumberOutsideTheDestinationTypeIsRefusedNamingTheRange) {
  EXPECT_EQ(refusal<int>("4294967297"),
            "f.json: n: must be an integer in [-2147483648, 2147483647], got 4294967297");
  EXPECT_EQ(refusal<std::uint32_t>("-3"), "f.json: n: must be an integer in [0, 4294967295], got -3");
  EXPECT_EQ(refusal<std::uint64_t>("-1"),
            "f.json: n: must be an integer in [0, 18446744073709551615], got -1");
  EXPECT_EQ(refusal<std::int64_t>("9223372036854775808"),
            "f.json: n: must be an integer in [-9223372036854775808, 9223372036854775807], got "
            "9223372036854775808");
  EXPECT_EQ(refusal<std::int16_t>("32768"), "f.json: n: must be an integer in [-32768, 32767], got 32768");
  EXPECT_EQ(refusal<std::uint8_t>("256"), "f.json: n: must be an integer in [0, 255], got 256");
}

TEST(JsonInteger, ANumberOutsideTheCallersRangeIsRefused) {
  EXPECT_EQ(refusal<int>("0", 1, 8192), "f.json: n: must be an integer in [1, 8192], got 0");
  EXPECT_EQ(refusal<int>("8193", 1, 8192), "f.json: n: must be an integer in [1, 8192], got 8193");
  EXPECT_EQ(refusal<std::uint64_t>("5", 10, 20), "f.json: n: must be an integer in [10, 20], got 5");
  EXPECT_EQ(refusal<int>("1", 1, 8192), "");
}

TEST(JsonInteger, FractionsBooleansTextAndContainersAreRefused) {
  EXPECT_EQ(refusal<int>("3.7"), "f.json: n: must be an integer in [-2147483648, 2147483647], got 3.7");
  EXPECT_EQ(refusal<int>("1e12"),
            "f.json: n: must be an integer in [-2147483648, 2147483647], got 1000000000000.0");
  EXPECT_EQ(refusal<int>("3.0"), "f.json: n: must be an integer in [-2147483648, 2147483647], got 3.0");
  EXPECT_EQ(refusal<int>("true"), "f.json: n: must be an integer in [-2147483648, 2147483647], got true");
  EXPECT_EQ(refusal<int>("\"7\""), "f.json: n: must be an integer in [-2147483648, 2147483647], got \"7\"");
  EXPECT_EQ(refusal<int>("null"), "f.json: n: must be an integer in [-2147483648, 2147483647], got null");
  EXPECT_EQ(refusal<int>("[7]"), "f.json: n: must be an integer in [-2147483648, 2147483647], got array");
}

}  // namespace
}  // namespace naoloop::config
