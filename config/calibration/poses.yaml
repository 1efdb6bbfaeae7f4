# Calibration poses the station commands, one sample each (format: common/calibration/pose_planning/pose_file.h).
# Planned by `naoloop plan-poses` (config/calibration/planner.yaml, criterion d-optimal) from 1171 candidate poses:
#   6 poses, rank 21 of 21 parameters, condition number 163.7, log det(J^T J) 266.20
#   Cramer-Rao bounds (deg, noise at the configured sigmas, encoder noise 0.025 deg):
#     HipYawPitch 0.111 LHipRoll 0.072 LHipPitch 0.379 LKneePitch 0.759 LAnklePitch 0.426 LAnkleRoll 0.135
#     RHipRoll 0.176 RHipPitch 0.472 RKneePitch 0.888 RAnklePitch 0.569 RAnkleRoll 0.320 HeadYaw 0.161
#     HeadPitch 0.779 TopCameraX 0.087 TopCameraY 0.817 TopCameraZ 0.151 BottomCameraX 0.100
#     BottomCameraY 0.781 BottomCameraZ 0.134 ImuRoll 0.168 ImuPitch 0.128
#   working stance, top camera: ground bound 2.0 mm at 1.0 m, 24.5 mm at 3.0 m; torso roll 0.136 deg, pitch 0.100 deg
# Backlash: the station reaches every pose from its approach pose (the pose plus the offset below),
# so each joint moves last in the same direction in every pose as in the working configuration.
approach:
  torso_roll_deg: 2.000
  torso_pitch_deg: 2.000
  hip_height_mm: 10.0
  head_yaw_deg: 2.000
  head_pitch_deg: 2.000
poses:
  - {torso_roll_deg: 7.5, torso_pitch_deg: -10, torso_yaw_deg: 0, head_yaw_deg: -12.2, head_pitch_deg: 10.9, camera: bottom, hip_height_mm: 210}
  - {torso_roll_deg: -7.5, torso_pitch_deg: -10, torso_yaw_deg: 0, head_yaw_deg: 11.9, head_pitch_deg: 9.6, camera: bottom, hip_height_mm: 190}
  - {torso_roll_deg: -2.5, torso_pitch_deg: 10, torso_yaw_deg: 0, head_yaw_deg: 0.3, head_pitch_deg: 25.5, camera: top, hip_height_mm: 190}
  - {torso_roll_deg: 7.5, torso_pitch_deg: 20, torso_yaw_deg: 0, head_yaw_deg: -0.1, head_pitch_deg: 27.3, camera: top, hip_height_mm: 230}
  - {torso_roll_deg: -5, torso_pitch_deg: 35, torso_yaw_deg: 0, head_yaw_deg: -1.3, head_pitch_deg: 8.6, camera: top, hip_height_mm: 210}
  - {torso_roll_deg: 5, torso_pitch_deg: 35, torso_yaw_deg: 0, head_yaw_deg: 1.2, head_pitch_deg: -30.3, camera: bottom, hip_height_mm: 230}
