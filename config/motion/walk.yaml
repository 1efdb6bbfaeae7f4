# The walking engine (common/motion/walk, equations in walk_engine.h). Every key is optional; the code's
# defaults are in common/motion/walk/walk_parameters.h.
period_s: 0.25            # one step (single support), s
hip_height_m: 0.23        # hip joints above the floor
step_height_m: 0.02       # swing sole's peak lift
foot_forward_m: 0.0       # soles ahead of the hip joints in the stand
foot_spread_m: 0.0        # soles further out than the hip joints, each side
torso_pitch_rad: 0.0      # torso lean held by the gait (the balance reference)
hip_sway_m: 0.0           # peak lateral torso sway towards the support foot
max_forward_mps: 0.3
max_backward_mps: 0.15
max_left_mps: 0.1
max_turn_rad_s: 0.8
forward_accel_mps2: 0.4   # speeds change by at most accel * period_s per step
left_accel_mps2: 0.4
turn_accel_rad_s2: 2.0
switch_min_phase: 0.5     # the swing foot may take the load only after this phase
switch_timeout_phase: 1.3 # the step ends here whatever the feet say
fsr_min_total_kg: 1.0     # below this total (no contact data) steps end at phase 1
stand_up_s: 1.0
leg_stiffness: 1.0
arm_stiffness: 0.4
head_stiffness: 0.4
arm_swing_rad_per_m: 0.0
kick:
  shift_s: 0.8
  lift_s: 0.4
  swing_s: 0.15
  return_s: 0.4
  lower_s: 0.4
  unshift_s: 0.8
  shift_m: 0.07
  lift_height_m: 0.04
  back_m: 0.03
  forward_m: 0.08
