# naoloop robot offsets: true angle = measured angle + offset
robot_id: nao-1
version: 3
session_id: s-1
station_id: station
stamp_ns: 0
accepted: true
verdict: accepted
samples: 12
rms_reprojection_px: 0
max_reprojection_px: 0
joints_deg:
  HeadYaw: {offset: 0.57295779513082323, stddev: 0.057295779513082325}
  HeadPitch: {offset: 0, stddev: 0}
  LShoulderPitch: {offset: 0, stddev: 0}
  LShoulderRoll: {offset: 0, stddev: 0}
  LElbowYaw: {offset: 0, stddev: 0}
  LElbowRoll: {offset: 0, stddev: 0}
  LWristYaw: {offset: 0, stddev: 0}
  LHipYawPitch: {offset: 0, stddev: 0}
  LHipRoll: {offset: 0, stddev: 0}
  LHipPitch: {offset: 0, stddev: 0}
  LKneePitch: {offset: 0, stddev: 0}
  LAnklePitch: {offset: 0, stddev: 0}
  LAnkleRoll: {offset: 0, stddev: 0}
  RHipRoll: {offset: 0, stddev: 0}
  RHipPitch: {offset: 0, stddev: 0}
  RKneePitch: {offset: 0, stddev: 0}
  RAnklePitch: {offset: 0, stddev: 0}
  RAnkleRoll: {offset: 0, stddev: 0}
  RShoulderPitch: {offset: 0, stddev: 0}
  RShoulderRoll: {offset: 0, stddev: 0}
  RElbowYaw: {offset: 0, stddev: 0}
  RElbowRoll: {offset: 0, stddev: 0}
  RWristYaw: {offset: 0, stddev: 0}
  LHand: {offset: 0, stddev: 0}
  RHand: {offset: 0, stddev: 0}
camera_top_deg:
  roll: {offset: 0.057295779513082325, stddev: 0}
  pitch: {offset: -0.11459155902616465, stddev: 0}
  yaw: {offset: 0.17188733853924698, stddev: 0}
camera_bottom_deg:
  roll: {offset: 0, stddev: 0}
  pitch: {offset: 0, stddev: 0}
  yaw: {offset: 0, stddev: 0}
inertial_deg:
  roll: {offset: 0, stddev: 0}
  pitch: {offset: 0, stddev: 0}
parameters_deg:
  - {name: LHipRoll, value: 0.57295779513082323, stddev: 0.057295779513082325}
