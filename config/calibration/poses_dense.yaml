# A dense pose set (18 poses) for the demo and for robots that need every joint offset to 0.5 deg:
# torso roll -15/0/+15 deg and pitch 0/18 deg at two hip heights (bottom camera), roll +-10 and
# pitch 15 deg (top camera); the whole board inside the image with 45 px or more to spare.
# Format: common/calibration/pose_planning/pose_file.h. The planned minimal set is poses.yaml.
poses:
  - {torso_roll_deg: -15, torso_pitch_deg: 0, torso_yaw_deg: 0, head_yaw_deg: 4, head_pitch_deg: 0, camera: bottom, hip_height_mm: 190}
  - {torso_roll_deg: -15, torso_pitch_deg: 18, torso_yaw_deg: 0, head_yaw_deg: 1, head_pitch_deg: -14, camera: bottom, hip_height_mm: 190}
  - {torso_roll_deg: 0, torso_pitch_deg: 0, torso_yaw_deg: 0, head_yaw_deg: 0, head_pitch_deg: 0, camera: bottom, hip_height_mm: 190}
  - {torso_roll_deg: 0, torso_pitch_deg: 18, torso_yaw_deg: 0, head_yaw_deg: 0, head_pitch_deg: -11, camera: bottom, hip_height_mm: 190}
  - {torso_roll_deg: 15, torso_pitch_deg: 0, torso_yaw_deg: 0, head_yaw_deg: -4, head_pitch_deg: 0, camera: bottom, hip_height_mm: 190}
  - {torso_roll_deg: 15, torso_pitch_deg: 18, torso_yaw_deg: 0, head_yaw_deg: -2, head_pitch_deg: -14, camera: bottom, hip_height_mm: 190}
  - {torso_roll_deg: -15, torso_pitch_deg: 0, torso_yaw_deg: 0, head_yaw_deg: 4, head_pitch_deg: 0, camera: bottom, hip_height_mm: 230}
  - {torso_roll_deg: -15, torso_pitch_deg: 18, torso_yaw_deg: 0, head_yaw_deg: 1, head_pitch_deg: -12, camera: bottom, hip_height_mm: 230}
  - {torso_roll_deg: 0, torso_pitch_deg: 0, torso_yaw_deg: 0, head_yaw_deg: 0, head_pitch_deg: 0, camera: bottom, hip_height_mm: 230}
  - {torso_roll_deg: 0, torso_pitch_deg: 18, torso_yaw_deg: 0, head_yaw_deg: 0, head_pitch_deg: -9, camera: bottom, hip_height_mm: 230}
  - {torso_roll_deg: 15, torso_pitch_deg: 0, torso_yaw_deg: 0, head_yaw_deg: -4, head_pitch_deg: 0, camera: bottom, hip_height_mm: 230}
  - {torso_roll_deg: 15, torso_pitch_deg: 18, torso_yaw_deg: 0, head_yaw_deg: -1, head_pitch_deg: -12, camera: bottom, hip_height_mm: 230}
  - {torso_roll_deg: -10, torso_pitch_deg: 15, torso_yaw_deg: 0, head_yaw_deg: 2, head_pitch_deg: 28, camera: top, hip_height_mm: 190}
  - {torso_roll_deg: 10, torso_pitch_deg: 15, torso_yaw_deg: 0, head_yaw_deg: -2, head_pitch_deg: 28, camera: top, hip_height_mm: 190}
  - {torso_roll_deg: -10, torso_pitch_deg: 15, torso_yaw_deg: 0, head_yaw_deg: 0, head_pitch_deg: 28, camera: top, hip_height_mm: 230}
  - {torso_roll_deg: -10, torso_pitch_deg: 30, torso_yaw_deg: 0, head_yaw_deg: 0, head_pitch_deg: 18, camera: top, hip_height_mm: 230}
  - {torso_roll_deg: 10, torso_pitch_deg: 15, torso_yaw_deg: 0, head_yaw_deg: -1, head_pitch_deg: 29, camera: top, hip_height_mm: 230}
  - {torso_roll_deg: 10, torso_pitch_deg: 30, torso_yaw_deg: 0, head_yaw_deg: 0, head_pitch_deg: 18, camera: top, hip_height_mm: 230}
