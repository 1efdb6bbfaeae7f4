# Balance controllers of the walking engine (common/motion/stability): one section per controller, keyed by
# its name (naoloop-stability --controller NAME). A missing section keeps the controller's defaults.
none: {}

# Proportional torso-angle feedback to the support ankle(s), with gyro damping
# (common/motion/stability/torso_p_controller.h).
torso_p:
  pitch_gain: 0.1          # rad of ankle pitch per rad of torso pitch error
  roll_gain: 0.05          # rad of ankle roll per rad of torso roll error
  pitch_rate_gain: 0.02    # rad of ankle pitch per rad/s of gyro y
  roll_rate_gain: 0.0      # rad of ankle roll per rad/s of gyro x
  max_correction_rad: 0.15 # each offset is clamped to +-this

# rUNSWift 2016 Walk2014 gyro feedback (common/motion/stability/unsw_gyro_controller.h): as released.
unsw:
  filter_alpha: 0.8        # f = 0.8 f + 0.2 gyro
  divisor: 25.0            # ankle offset = f / 25 (rad per rad/s)

# The MRL-SPL 2017 report's PID with dead band (common/motion/stability/mrl_pid_controller.h). Gains signed as in
# its formula (e = ref - measured): negative gains stabilise. history_length and the crop of the history
# are the choices written down in the header.
# Tuned by: naoloop tune-balance --controller mrl --method nelder-mead --iterations 25 --seeds 1
# objective 21.6547 after 68 evaluations (common/motion/stability_experiments/tuning.h; lower is better)
mrl:
  yp: -0.744447
  yi: 0
  yd: -0.050396
  xp: -1.03132
  xd: -0.0497702
  min_theta_y_rad: -0.1   # MinThetaY
  max_theta_y_rad: 0.1    # MaxThetaY
  history_length: 50      # cycles (0.5 s at 100 Hz)

# Ours: capture-point feedback with ankle and hip strategies and step adjustment
# (common/motion/stability/capture_point_controller.h); the keys not tuned keep the header's defaults.
# Tuned by: naoloop tune-balance --controller ours --method nelder-mead --iterations 30 --seeds 1
# objective 9.90895 after 84 evaluations (common/motion/stability_experiments/tuning.h; lower is better)
ours:
  ankle_pitch_gain: 0.111377
  ankle_pitch_rate_gain: 0.0617958
  hip_pitch_gain: 0.430753
  step_gain: 0.661821
  step_dead_band_rad: 0.08   # by hand, from the tuner's 0.0369: see below
  ankle_roll_gain: 0.0239031
  ankle_roll_rate_gain: 0.031249
  hip_roll_gain: 0.0425307
  bias_time_constant_s: 0.0
  max_step_left_m: 0.0     # lateral steps off (README)
# step_dead_band_rad: the tuner's objective walks forward for 2.5 s only; at its 0.0369 the steady gait's
# rocking moves the feet and the robot turns by more than 0.5 rad over 30 s (it failed the speed experiment
# at 0.1 m/s). 0.08 walks 30 s at 0.25 m/s and keeps the impulse results (common/motion/stability/README.md).
