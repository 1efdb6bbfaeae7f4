# naoloop calibration settings (read by common/calibration/core/settings.h; the built-in defaults are the
# same). Units are in the field names: _mm, _deg, _px.

# Parameters estimated (true) or held at 0 (false). Joint offsets follow true = measured + offset.
# HipYawPitch is ONE parameter: the NAO has one motor and one encoder for both hip yaw-pitch
# joints, so the offset applies to LHipYawPitch and RHipYawPitch alike. RHipYawPitchDelta adds a
# separate right-minus-left offset (a twist in the linkage); with it on the leg parameters are the
# MRL-SPL report's "6 per leg". Camera rotations are about the camera frame's x (roll about the
# optical axis), y (tilt) and z (pan). Imu* are the inertial unit's offsets (reading - true).
parameters:
  HipYawPitch: true
  LHipRoll: true
  LHipPitch: true
  LKneePitch: true
  LAnklePitch: true
  LAnkleRoll: true
  RHipRoll: true
  RHipPitch: true
  RKneePitch: true
  RAnklePitch: true
  RAnkleRoll: true
  RHipYawPitchDelta: false
  HeadYaw: true
  HeadPitch: true
  TopCameraX: true
  TopCameraY: true
  TopCameraZ: true
  BottomCameraX: true
  BottomCameraY: true
  BottomCameraZ: true
  ImuRoll: true
  ImuPitch: true

residuals:
  corners: image        # image: reprojection in pixels; ground: the report's ground-plane error
  closed_loop: true     # the right sole's predicted pose equals its template place
  inertial: true        # measured torso roll/pitch against the leg chain

# Measurement standard deviations: each residual is divided by its sigma.
sigmas:
  corner_px: 0.5              # corner detection, per image coordinate
  ground_mm: 5.0              # ground-plane residual (only with corners: ground)
  loop_position_mm: 1.0       # how well the template holds the right foot
  loop_rotation_deg: 0.5
  inertial_deg: 0.2           # inertial unit roll/pitch at rest
  huber_threshold_sigmas: 3.0 # Huber loss on corner residuals beyond this many sigmas
  # Error of a joint reading, shared by every residual of its sample: encoder noise and 12-bit
  # quantisation (0.088 deg steps: 0.025 deg std) plus what backlash leaves once every joint
  # approaches its pose from the same side. After the robust solve the estimate is refined by
  # generalised least squares with this error whitened in; 0 treats joint readings as exact.
  joint_deg: 0.03
  outlier_sigmas: 6.0         # corners beyond this after the robust solve leave the refinement

# Where the template holds the soles in the feet frame (origin midway between the feet on the ground).
template:
  left_sole_y_mm: 50.0
  right_sole_y_mm: -50.0
  soles_x_mm: 0.0

solver:
  diff: auto                  # auto: exact derivatives (ceres::Jet); numeric: central differences
  numeric_relative_step: 1.0e-6
  max_iterations: 200
  function_tolerance: 1.0e-14
  gradient_tolerance: 1.0e-14
  parameter_tolerance: 1.0e-12
  # Staged release: each stage frees the listed groups (the others stay where the previous stage left
  # them). One stage with everything free converges from +-12 deg offsets with the default poses and
  # is 4x faster than releasing head and cameras first; for the latter, list two stages:
  #   - {name: cameras, legs: false, head: true, cameras: true, imu: false}
  #   - {name: all, legs: true, head: true, cameras: true, imu: true}
  stages:
    - {name: all, legs: true, head: true, cameras: true, imu: true}
  max_starts: 8               # restart from random offsets until a result is accepted
  start_range_deg: 6.5
  start_seed: 1
  min_corners_per_sample: 4

verdict:
  max_rms_px: 1.5             # corner reprojection RMS (of the 2-D error)
  max_loop_position_mm: 5.0
  max_condition_number: 10000
  max_std_deg: 1.5            # any single parameter (a weak direction the poses do not fix)
  # Task-oriented precision (one sigma, from the covariance): where the top camera's pixels land on
  # the ground and how the torso is oriented, in the working stance (upright, head straight).
  max_ground_std_1m_mm: 5.0
  max_ground_std_3m_mm: 40.0
  max_torso_std_deg: 0.3
