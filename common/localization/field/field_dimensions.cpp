#include "localization/field/field_dimensions.h"

#include "platform/config/yaml_fields.h"
#include "platform/util/config_dir.h"
#include "platform/util/input_error.h"

namespace naoloop::field {
namespace {

using config::Fields;
using config::Range;

FieldDimensions read_field(const config::YamlFile& file) {
  const Fields root = file.root();
  root.allow_only({"name", "length_m", "width_m", "line_width_m", "border_strip_m",
                   "centre_circle_diameter_m", "penalty_mark_distance_m", "penalty_area_length_m",
                   "penalty_area_width_m", "goal_area_length_m", "goal_area_width_m",
                   "goal_post_distance_m"});
  FieldDimensions f;
  f.name = root.text("name");
  const Range size = Range::positive(100.0);
  f.length_m = root.number("length_m", size);
  f.width_m = root.number("width_m", size);
  f.line_width_m = root.number("line_width_m", Range::positive(1.0));
  f.border_strip_m = root.number("border_strip_m", Range::closed(0.0, 10.0));
  f.centre_circle_diameter_m = root.number("centre_circle_diameter_m", size);
  f.penalty_mark_distance_m = root.number("penalty_mark_distance_m", size);
  f.penalty_area_length_m = root.number("penalty_area_length_m", size);
  f.penalty_area_width_m = root.number("penalty_area_width_m", size);
  f.goal_area_length_m = root.number("goal_area_length_m", size);
  f.goal_area_width_m = root.number("goal_area_width_m", size);
  f.goal_post_distance_m = root.number("goal_post_distance_m", size);
  validate(f, file.source());
  return f;
}

}  // namespace

void validate(const FieldDimensions& f, const std::string& source) {
  const auto fail = [&](const std::string& field, const std::string& problem) {
    throw util::InputError(source, field, problem);
  };
  if (f.penalty_area_length_m >= f.half_length_m()) {
    fail("penalty_area_length_m", "must be shorter than half the field's length");
  }
  if (f.penalty_area_width_m >= f.width_m) fail("penalty_area_width_m", "must be narrower than the field");
  if (f.goal_area_length_m >= f.penalty_area_length_m) {
    fail("goal_area_length_m", "must be shorter than the penalty area (the goal area lies inside it)");
  }
  if (f.goal_area_width_m >= f.penalty_area_width_m) {
    fail("goal_area_width_m", "must be narrower than the penalty area (the goal area lies inside it)");
  }
  if (f.goal_post_distance_m >= f.goal_area_width_m) {
    fail("goal_post_distance_m", "must be narrower than the goal area");
  }
  if (f.centre_circle_diameter_m >= f.width_m) fail("centre_circle_diameter_m", "must fit the field's width");
  if (f.penalty_mark_distance_m >= f.half_length_m() - f.centre_circle_diameter_m / 2) {
    fail("penalty_mark_distance_m", "must put the mark between the goal line and the centre circle");
  }
  if (f.line_width_m >= f.goal_area_length_m) fail("line_width_m", "must be narrower than the goal area");
}

FieldDimensions load_field_dimensions(const std::string& path) {
  return read_field(config::YamlFile::load(path.empty() ? default_field_path() : path));
}

FieldDimensions parse_field_dimensions(const std::string& text, const std::string& source) {
  return read_field(config::YamlFile::parse(text, source));
}

std::string default_field_path() { return util::config_path("field/spl_field.yaml"); }

}  // namespace naoloop::field
