# Balance controllers of the walking engine (common/stability): one section per controller, keyed by
# its name (naoloop-stability --controller NAME). A missing section keeps the controller's defaults.
none: {}

# Proportional torso-angle feedback to the support ankle(s), with gyro damping
# (common/stability/torso_p_controller.h).
torso_p:
  pitch_gain: 0.1          # rad of ankle pitch per rad of torso pitch error
  roll_gain: 0.05          # rad of ankle roll per rad of torso roll error
  pitch_rate_gain: 0.02    # rad of ankle pitch per rad/s of gyro y
  roll_rate_gain: 0.0      # rad of ankle roll per rad/s of gyro x
  max_correction_rad: 0.15 # each offset is clamped to +-this

# rUNSWift 2016 Walk2014 gyro feedback (common/stability/unsw_gyro_controller.h): as released.
unsw:
  filter_alpha: 0.8        # f = 0.8 f + 0.2 gyro
  divisor: 25.0            # ankle offset = f / 25 (rad per rad/s)
