// The YAML helpers: typed fields, ranges, unknown keys, and yaml-cpp errors as InputError.
#include "platform/config/yaml_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace naoloop::config {
namespace {

// The message of the InputError `f` raises ("" if it raises none).
template <typename F>
std::string input_error(F f) {
  try {
    f();
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(YamlFields, ReadsTypedFieldsInsideTheirRanges) {
  const Fields f = YamlFile::parse("a: 1.5\nn: 3\nt: yes\ns: top\nl: [1, 2]\nm: {x: 1}\n", "f.yaml").root();
  f.allow_only({"a", "n", "t", "s", "l", "m"});
  EXPECT_EQ(f.number("a", Range::positive()), 1.5);
  EXPECT_EQ(f.number_or("absent", 7.0, Range::finite()), 7.0);
  EXPECT_EQ(f.integer("n", 0, 10), 3);
  EXPECT_TRUE(f.flag("t"));
  EXPECT_EQ(f.choice("s", {"top", "bottom"}), "top");
  EXPECT_EQ(f.numbers("l", 2, 2, Range::finite()), (std::vector<double>{1, 2}));
  EXPECT_EQ(f.map("m").number("x", Range::finite()), 1.0);
}

TEST(YamlFields, EveryProblemNamesTheFileTheFieldAndItsLine) {
  const Fields f = YamlFile::parse("a: -1\nb: .nan\nc: word\nn: 2.5\nsub:\n  deep: .inf\n", "f.yaml").root();
  const std::string range = input_error([&] { f.number("a", Range::positive(10)); });
  EXPECT_TRUE(contains(range, "f.yaml: a (line 1): must be in (0, 10], got -1")) << range;
  const std::string nan = input_error([&] { f.number("b", Range::finite()); });
  EXPECT_TRUE(contains(nan, "f.yaml: b (line 2): must be finite")) << nan;
  const std::string type = input_error([&] { f.number("c", Range::finite()); });
  EXPECT_TRUE(contains(type, "f.yaml: c (line 3): must be a number")) << type;
  const std::string integer = input_error([&] { f.integer("n", 0, 5); });
  EXPECT_TRUE(contains(integer, "f.yaml: n (line 4): must be an integer in [0, 5]")) << integer;
  const std::string deep = input_error([&] { f.map("sub").number("deep", Range::finite()); });
  EXPECT_TRUE(contains(deep, "f.yaml: sub.deep (line 6): must be finite")) << deep;
  const std::string missing = input_error([&] { f.number("absent", Range::finite()); });
  EXPECT_TRUE(contains(missing, "missing field 'absent'")) << missing;
}

TEST(YamlFields, UnknownKeysAreRejectedWithTheAllowedList) {
  const Fields f = YamlFile::parse("a: 1\ntypo: 2\n", "f.yaml").root();
  const std::string message = input_error([&] { f.allow_only({"a", "b"}); });
  EXPECT_TRUE(contains(message, "f.yaml: typo (line 2): unknown key (allowed: a, b)")) << message;
}

TEST(YamlFields, ParserAndFileErrorsBecomeInputErrors) {
  const std::string parse = input_error([] { YamlFile::parse("a: [1, 2\n", "f.yaml"); });
  EXPECT_TRUE(contains(parse, "f.yaml: not valid YAML at line")) << parse;
  const std::string missing = input_error([] { YamlFile::load("/nonexistent/x.yaml"); });
  EXPECT_TRUE(contains(missing, "/nonexistent/x.yaml: cannot read")) << missing;
  const std::string not_map = input_error([] { YamlFile::parse("- 1\n- 2\n", "f.yaml").root(); });
  EXPECT_TRUE(contains(not_map, "f.yaml")) << not_map;
  const std::string big =
      input_error([] { YamlFile::parse("n: 99999999999999999999\n", "f.yaml").root().integer("n", 0, 5); });
  EXPECT_TRUE(contains(big, "f.yaml: n (line 1)")) << big;
}

}  // namespace
}  // namespace naoloop::config
