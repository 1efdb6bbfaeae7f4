# Team formation and task assignment (common/team/core, formation.h). Field frame: origin at the centre,
# x towards the opponent goal, y to the left; metres, seconds, radians.
field:                      # SPL field since 2020, inside the lines
  length_m: 9.0
  width_m: 6.0
  penalty_area_length_m: 1.65
  penalty_area_width_m: 4.0
  goal_area_length_m: 0.6
  goal_area_width_m: 2.2
  goal_width_m: 1.5
  centre_circle_diameter_m: 1.5
  penalty_mark_distance_m: 1.3
  border_strip_m: 0.7
travel:                     # travel-time cost (MRL: 220 mm/s, 0.25 rad/s)
  max_speed_mps: 0.22
  acceleration_mps2: 0.3
  turn_speed_rad_s: 0.25
  turn_distance_m: 0.5
  pose_std_weight: 1.0
  fallen_penalty_s: 15.0
hysteresis:
  leader_bonus_s: 2.0       # MRL: the previous Leader keeps 2 s (1 s in READY)
  leader_bonus_ready_s: 1.0
  task_bonus_s: 1.0
  min_hold_s: 2.0
  bonus_from_intention: false   # true: the holder is who says it does the task; false: this robot's last decision
teammate_timeout_s: 20.0    # three heartbeats (the budget allows about one per 6 s per robot)
palang_duration_s: 15.0     # the Palang post holds this long after our kick-off (MRL)
keeper:
  x_m: -4.2
  follow_ball_y: 0.25
  max_abs_y_m: 0.6
leader:
  kickoff_our_x_m: -0.2
  kickoff_their_x_m: -0.95
  behind_ball_m: 0.2
leader2:                    # MRL: ball x < -1500 mm (+-300 mm) and the Leader beyond the ball
  ball_x_below_m: -1.5
  hysteresis_m: 0.3
  leader_beyond_ball_m: 0.1
  behind_ball_m: 0.4
situations:                 # tasks in priority order; player 1 is always the keeper (not listed)
  ready_our_kickoff:        # Figure 2.1: Palang near the side line
    - {role: Leader}
    - {role: Defender, x_m: -3.0, y_m: 0.34}
    - {role: Palang, x_m: -0.5, y_m: -2.6}
    - {role: Halfback, x_m: -1.8, y_m: 1.2}
  ready_their_kickoff:
    - {role: Leader}
    - {role: Defender, x_m: -3.0, y_m: 0.34}
    - {role: Halfback, x_m: -2.2, y_m: -0.64}
    - {role: Forward, x_m: -1.2, y_m: 1.8}
  playing:
    - {role: Leader}
    - {role: Defender, x_m: -3.0, y_m: 0.34, follow_ball_x: 0.2, follow_ball_y: 0.3, min_x_m: -3.6, max_x_m: -1.2}
    - {role: Supporter, x_m: -1.0, y_m: 0.8}
    - {role: Forward, x_m: 1.2, y_m: -1.0, follow_ball_x: 0.4, follow_ball_y: 0.3, min_x_m: -0.5, max_x_m: 3.2}
  playing_our_kickoff:      # Figure 2.2: Palang in the opponent half, where the Leader passes
    - {role: Leader}
    - {role: Palang, x_m: 2.02, y_m: -1.2}
    - {role: Defender, x_m: -3.0, y_m: 0.34, follow_ball_x: 0.2, follow_ball_y: 0.3, min_x_m: -3.6, max_x_m: -1.2}
    - {role: Supporter, x_m: -1.0, y_m: 0.8}
