// The field's dimensions as the league's rules give them, and their one loader
// (config/field/spl_field.yaml). Field frame: README.md of this folder.
#pragma once

#include <string>

namespace naoloop::field {

struct FieldDimensions {
  std::string name = "spl_2025";
  double length_m = 9.0;  // goal line to goal line, between line centres
  double width_m = 6.0;   // side line to side line
  double line_width_m = 0.05;
  double border_strip_m = 0.7;
  double centre_circle_diameter_m = 1.5;
  double penalty_mark_distance_m = 1.3;  // from the goal line
  double penalty_area_length_m = 1.65;   // along x, from the goal line
  double penalty_area_width_m = 4.0;     // along y
  double goal_area_length_m = 0.6;
  double goal_area_width_m = 2.2;
  double goal_post_distance_m = 1.6;  // between the centres of a goal's two posts

  double half_length_m() const { return length_m / 2; }
  double half_width_m() const { return width_m / 2; }
};

// Throws util::InputError naming `source` and the field when the dimensions do not make a field: a
// goal area not inside the penalty area, a penalty area longer than half the field or wider than it,
// a centre circle wider than the field, a penalty mark outside the field's half, posts wider than
// the goal area.
void validate(const FieldDimensions& field, const std::string& source);

// A field file: every key of FieldDimensions (all required, so a file states its field in full),
// numbers positive and finite; unknown keys refused. Throws util::InputError naming the file and the
// field ("spl_field.yaml: goal_area_width_m (line 12): ...").
FieldDimensions load_field_dimensions(const std::string& path);
FieldDimensions parse_field_dimensions(const std::string& text, const std::string& source);
// config/field/spl_field.yaml.
std::string default_field_path();

}  // namespace naoloop::field
