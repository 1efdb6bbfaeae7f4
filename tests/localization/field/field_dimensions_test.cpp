// The field file: the shipped file is the league's field, and a bad file is refused with the file
// and the field named.
#include "localization/field/field_dimensions.h"

#include <gtest/gtest.h>

#include <string>

#include "platform/util/input_error.h"

namespace naoloop::field {
namespace {

const std::string kGood = R"(
name: test
length_m: 9.0
width_m: 6.0
line_width_m: 0.05
border_strip_m: 0.7
centre_circle_diameter_m: 1.5
penalty_mark_distance_m: 1.3
penalty_area_length_m: 1.65
penalty_area_width_m: 4.0
goal_area_length_m: 0.6
goal_area_width_m: 2.2
goal_post_distance_m: 1.6
)";

std::string error_of(const std::string& text) {
  try {
    parse_field_dimensions(text, "field.yaml");
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(const std::string& key_line, const std::string& with) {
  std::string text = kGood;
  text.replace(text.find(key_line), key_line.size(), with);
  return text;
}

TEST(FieldDimensions, TheShippedFileIsTheLeaguesField) {
  const FieldDimensions f =
      load_field_dimensions(std::string(NAOLOOP_SOURCE_DIR) + "/config/field/spl_field.yaml");
  EXPECT_DOUBLE_EQ(f.length_m, 9.0);
  EXPECT_DOUBLE_EQ(f.width_m, 6.0);
  EXPECT_DOUBLE_EQ(f.line_width_m, 0.05);
  EXPECT_DOUBLE_EQ(f.border_strip_m, 0.7);
  EXPECT_DOUBLE_EQ(f.centre_circle_diameter_m, 1.5);
  EXPECT_DOUBLE_EQ(f.penalty_mark_distance_m, 1.3);
  EXPECT_DOUBLE_EQ(f.penalty_area_length_m, 1.65);
  EXPECT_DOUBLE_EQ(f.penalty_area_width_m, 4.0);
  EXPECT_DOUBLE_EQ(f.goal_area_length_m, 0.6);
  EXPECT_DOUBLE_EQ(f.goal_area_width_m, 2.2);
  EXPECT_DOUBLE_EQ(f.goal_post_distance_m, 1.6);
}

TEST(FieldDimensions, AGoodTextIsRead) { EXPECT_EQ(error_of(kGood), ""); }

TEST(FieldDimensions, AMissingKeyIsNamed) {
  const std::string e = error_of(replaced("goal_post_distance_m: 1.6", ""));
  EXPECT_NE(e.find("field.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("goal_post_distance_m"), std::string::npos) << e;
}

TEST(FieldDimensions, AnUnknownKeyIsNamed) {
  const std::string e = error_of(kGood + "goal_depth_m: 0.5\n");
  EXPECT_NE(e.find("goal_depth_m"), std::string::npos) << e;
}

TEST(FieldDimensions, ANegativeOrNotANumberLengthIsRefused) {
  EXPECT_NE(error_of(replaced("width_m: 6.0", "width_m: -6.0")).find("width_m"), std::string::npos);
  EXPECT_NE(error_of(replaced("length_m: 9.0", "length_m: .nan")).find("length_m"), std::string::npos);
  EXPECT_NE(error_of(replaced("length_m: 9.0", "length_m: nine")).find("length_m"), std::string::npos);
}

TEST(FieldDimensions, AGoalAreaOutsideThePenaltyAreaIsRefused) {
  const std::string e = error_of(replaced("goal_area_width_m: 2.2", "goal_area_width_m: 4.5"));
  EXPECT_NE(e.find("goal_area_width_m"), std::string::npos) << e;
  EXPECT_NE(e.find("penalty area"), std::string::npos) << e;
}

TEST(FieldDimensions, APenaltyAreaLongerThanHalfTheFieldIsRefused) {
  const std::string e = error_of(replaced("penalty_area_length_m: 1.65", "penalty_area_length_m: 5"));
  EXPECT_NE(e.find("penalty_area_length_m"), std::string::npos) << e;
}

TEST(FieldDimensions, AMissingOrDamagedFileIsNamed) {
  try {
    load_field_dimensions("/nonexistent/field.yaml");
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/field.yaml"), std::string::npos) << e.what();
  }
  EXPECT_NE(error_of("length_m: [9.0\n"), "");
  EXPECT_NE(error_of("- 1\n- 2\n"), "");
}

}  // namespace
}  // namespace naoloop::field
