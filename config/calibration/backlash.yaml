# Joint backlash (gear play) as calibration parameters (common/calibration/core/backlash.h).
# Read by the calibration solver when a session reached its poses from both sides
# (`naoloop calibrate --measure-backlash`, `naoloop demo --measure-backlash`).

# Where the output link rests inside the play: on the flank of the last approach direction, pushed
# towards the flank the gravity torque loads. A fully loaded joint rests this share of the way on
# its load flank (0: approach direction only, 1: load only).
load_weight: 0.6
# The torso tilt at which the gravity torque of the upper body saturates the hip and ankle
# contacts: load = gain * sin(tilt), clamped to [-1, 1] (4: saturated beyond 14.5 deg).
tilt_load_gain: 4.0
# Static load figures of the nominal stance: the centre of mass ahead of the ankles (ankle pitch),
# the head's centre of mass ahead of its pitch axis (head pitch, plus sin(head pitch)).
ankle_pitch_load: -0.3
head_pitch_load: 0.6

# The backlash state the published offsets correspond to: how each joint approaches the working
# stance in the robot's own motion (+1 from below, -1 from above). The NAO lowers into its walking
# stance from standing: knees bend (from below), hips and ankles pitch down (from above); rolls
# and yaws are centred from either side, the same sign as the calibration session's default.
working_approach:
  default: 1
  LHipPitch: -1
  RHipPitch: -1
  LAnklePitch: -1
  RAnklePitch: -1

# A joint whose play is above this is reported worn (and the verdict says so).
wear_threshold_deg: 0.3
# A joint's play is observable only when its contact side differs between the samples by at least
# this much (both approach directions, not a joint the load pins to one flank).
min_side_spread: 0.2
# Poses the planner revisits from above in a --measure-backlash session (0: all of them).
extra_poses: 6
