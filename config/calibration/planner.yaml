# naoloop pose planner settings (read by common/calibration/pose_planning/pose_planner.h; the built-in defaults are
# the same). Units are in the field names: _deg, _mm, _px, _m.

# Candidate poses: every torso roll x torso pitch x hip height, for each camera, with the head angles
# that centre the marker in the image plus each head offset. Both feet stay in the template.
candidates:
  torso_roll_deg: [-10, -7.5, -5, -2.5, 0, 2.5, 5, 7.5, 10]
  torso_pitch_deg: [-10, -5, 0, 5, 10, 15, 20, 25, 30, 35]   # positive: leaning forward
  hip_height_mm: [190, 210, 230]
  cameras: [bottom, top]
  head_yaw_offsets_deg: [-8, 0, 8]
  head_pitch_offsets_deg: [-4, 0, 4]
  margin_px: 8                 # every marker corner at least this far inside the image

# The working configuration (standing upright as when playing): poses near it are preferred, and
# every joint is approached from the side it takes there.
working:
  torso_roll_deg: 0
  torso_pitch_deg: 0
  hip_height_mm: 220
  head_yaw_deg: 0
  head_pitch_deg: 0
# "Near": squared distance sum(((pose - working) / scale)^2) over these five coordinates.
distance_scale:
  torso_roll_deg: 10
  torso_pitch_deg: 10
  hip_height_mm: 20
  head_yaw_deg: 30
  head_pitch_deg: 30
# Criterion units (log det) given up per unit of squared distance: 0.05 trades 5 % of det(J^T J)
# for one unit (e.g. 10 deg more torso roll).
proximity_weight: 0.05

# Backlash: the station reaches each pose from its approach pose = pose + offset, so each joint
# moves last in one fixed direction; with require_fixed_side only candidates whose every joint then
# moves in the same direction as when the working configuration is approached the same way are used.
approach:
  offset: {torso_roll_deg: 2, torso_pitch_deg: 2, hip_height_mm: 10, head_yaw_deg: 2, head_pitch_deg: 2}
  require_fixed_side: true
  min_move_deg: 0.5            # dead band: a joint moving less keeps its side (2 x a backlash of 0.25 deg)

selection:
  criterion: d-optimal         # d-optimal: max log det(J^T J); task: min working-stance errors
  max_poses: 8
  prior_std_deg: 3.75          # weak prior (uniform +-6.5 deg: std 3.75) ranking rank-deficient sets
  joint_noise_deg: 0.025       # encoder noise in the information (12-bit quantisation: 0.088/sqrt(12))
  rank_tolerance: 1.0e-9       # numerical rank: singular values above this times the largest
  max_exchange_passes: 30
  task_distances_m: [1.0, 3.0] # top camera ground points in the working stance
  # The plan is the smallest N meeting these (full rank always required).
  max_condition_number: 10000
  max_ground_bound_mm: [2.5, 25]   # 1 m, 3 m: under 1 % of the distance
  max_torso_bound_deg: 0.15
  # > 0: the std calibrate() reports (it weighs residuals as independent, scaled by the reduced
  # chi^2) must also stay below this fraction of its verdict's max_std_deg (default.yaml). Off: the
  # weakly separable sagittal leg joints need about 14 poses for 0.85 x 0.5 deg, while the
  # task-oriented targets above are met by 6 (plan-poses prints the predicted std as solve_std;
  # the dense set poses_dense.yaml is for robots that need every offset to 0.5 deg).
  verdict_std_margin: 0
