# The SPL field (rules 2025), read by common/localization/field (load_field_dimensions).
# Field frame (idl/team.idl): origin at the centre, x towards the opponent goal, y left; metres.
# Every length is between line centres unless said otherwise; the lines are line_width_m wide.
name: spl_2025
length_m: 9.0                   # inside the lines: goal line to goal line
width_m: 6.0                    # inside the lines: side line to side line
line_width_m: 0.05
border_strip_m: 0.7             # green carpet outside the lines
centre_circle_diameter_m: 1.5
penalty_mark_distance_m: 1.3    # from the goal line
penalty_area_length_m: 1.65     # along x, from the goal line
penalty_area_width_m: 4.0       # along y
goal_area_length_m: 0.6
goal_area_width_m: 2.2
goal_post_distance_m: 1.6       # between the centres of the two posts of a goal
