# The covariance models of the localization's percepts (common/localization/percepts/covariance_model.h),
# read by load_percept_models(). Angles in radians (one standard deviation), pixels, metres.
calibration_aware:
  pixel_stddev_px: 1.0
  tilt_estimate_stddev_rad: [0.004, 0.006]   # torso roll, pitch: the tilt estimate while walking
  min_stddev_m: 0.01                         # floor per axis: what a detector can place
  # A robot without offsets (never calibrated): 1 deg roll and yaw, 3 deg pitch per camera,
  # 1 deg torso roll and pitch (covariance_model.h says why).
  uncalibrated:
    camera_top_stddev_rad: [0.017, 0.052, 0.017]      # roll, pitch, yaw
    camera_bottom_stddev_rad: [0.017, 0.052, 0.017]
    inertial_stddev_rad: [0.017, 0.017]               # roll, pitch
fixed:
  pixel_stddev_px: 1.0
  torso_rotation_stddev_rad: [0.02, 0.06]    # roll, pitch while walking (B-Human's legacy model)
  min_stddev_m: 0.01
intersection_orientation_stddev_rad: 0.1     # what the detector claims for an L, T or X
