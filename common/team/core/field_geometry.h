// The SPL field (rules since 2020): 9 m x 6 m inside the lines, in the field frame of team_state.h.
#pragma once

#include "team/core/team_state.h"

namespace naoloop::team {

struct FieldGeometry {
  double length_m = 9.0;                // goal line to goal line
  double width_m = 6.0;                 // side line to side line
  double penalty_area_length_m = 1.65;  // from the goal line
  double penalty_area_width_m = 4.0;
  double goal_area_length_m = 0.6;
  double goal_area_width_m = 2.2;
  double goal_width_m = 1.5;  // between the inner sides of the posts
  double centre_circle_diameter_m = 1.5;
  double penalty_mark_distance_m = 1.3;  // from the goal line
  double border_strip_m = 0.7;           // carpet outside the lines
  double line_width_m = 0.05;

  double half_length_m() const { return length_m / 2; }
  double half_width_m() const { return width_m / 2; }
  // Opponent goal centre (+x) and own goal centre (-x).
  double opponent_goal_x_m() const { return length_m / 2; }
  double own_goal_x_m() const { return -length_m / 2; }
  bool inside(double x_m, double y_m) const;
  // The nearest point inside the lines, `margin_m` away from them.
  void clamp_inside(double* x_m, double* y_m, double margin_m = 0.0) const;
};

}  // namespace naoloop::team
