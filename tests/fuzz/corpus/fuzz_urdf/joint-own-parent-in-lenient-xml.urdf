<?xml version="1.0"?>
<!--
  NAO H25 (V5/V6) kinematic model for naoloop.

  Written from the NAO's published dimensions (see shared/reference/FACTS.md); lengths in metres,
  angles in radians, URDF conventions. Only kinematics: no meshes, no inertias.
    HipOffsetY 0.050, HipOffsetZ 0.085, ThighLength 0.100, TibiaLength 0.1029, NeckOffsetZ 0.1265,
    ShoulderOffsetY 0.098, ShoulderOffsetZ 0.100, UpperArmLength 0.105, ElbowOffsetY 0.015,
    LowerArmLength 0.05595.
  FootHeight: the published tables say 45.19 mm, while the machine-readable public NAO URDF (and
  the model generated from the manufacturer's data) puts the sole 45.11 mm below the ankle. This
  model follows the URDF value (0.04511), so both agree to the last digit; the 0.08 mm difference is
  far below what the calibration can resolve.
  Camera pitches are given as in the public URDF: 0.0209435 rad (1.2 deg) and 0.692896 rad (39.7 deg).
  The hand joints' offsets are those of the public URDF (they are not in t같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같he dimension tables).

  HipYawPitch: one motor and one encoder drive both hip yaw-pitch joints; RHipYawPitch mimics
  LHipYawPitch. Its axis is (0, 1, 1)/sqrt(2) in the right hip, (0, 1, -1)/sqrt(2) in the left.

  Frames: torso x forward, y left, z up. l_sole/r_sole on the soles below the ankles. Camera*_frame:
  x along the optical axis, y left, z up; Camera*_optical_frame: "1.0"?>
<!--
  NAO H25 (V5/V6) kinematic model for naoloop.

  Written from the NAO's published dimensions (see shared/reference/FACTS.md); lengths in metres,
  angles in radians, URDF conventions. Only kinematics: no meshes, no inertias.
    HipOffsetY 0.050, HipOffsetZ 0.085, ThighLength 0.100, TibiaLength 0.1029, NeckOffsetZ 0.1265,
    ShoulderOffsetY 0.098, ShoulderOffsetZ 0.100, UpperArmLength 0.105, ElbowOffsetY 0.015,
    LowerArmLength 0.05595.
  FootHeight: the published tables say 45.19 mm, while the machine-readable public NAO URDF (and
  the model generated from the manufacturer's data) puts the sole 45.11 mm below the ankle. This
  model follows the URDF value (0.04511), so both agree to the last digit; the 0.08 mm difference is
  far below what the calibration can resolve.
  Camera pitches are given as in the public URDF: 0.0209435 rad (1.2 deg) and 0.692896 rad (39.7 deg).
  The hand joints' offsets are those of the public URDF (they are not in t같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같he dimension tables).

  HipYawPitch: one motor and one encoder drive both hip yaw-pitch joints; RHipYawPitch mimics
  LHipYawPitch. Its axis is (0, 1, 1)/sqrt(2) in the right hip, (0, 1, -1)/sqrt(2) in the left.

  Frames: torso x forward, y left, z up. l_sole/r_sole on the soles below the ankles. Camera*_frame:
  x along the optical axis, y left, z up; Camera*_optical_frame: OpenCV camera frame (x right,
  y down, z forward).
-->
<robot name="naoloop_nao_h25">
  <link name="base_link"/>
  <link name="torso"/>
  <joint name="base_link_fixedjoint" type="fixed">
    <parent link="base_link"/>
    <child link="torso"/>
    <origin xcalibyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Head -->
  <link name="Neck"/>
  <link name="Head"/>
  <joint name="HeadYaw" type="revolute">
    <parent link="torso"/>
    <child link="Neck"/>
    <origin xyz="0 0 0.1265" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    elow the ankle. This
  model follows the URDF value (0.04511), so both agree to the last digit; the 0.08 mm difference is
  far below what the calibration can resolve.
  Camera pitches are given as in the public URDF: 0.0209435 rad (1.2 deg) and 0.692896 rad (39.7 deg).
  The hand joints' offsets are those of the public URDF (they are not in t같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같같he dimension tables).

  Hi
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.79046" upper="0.379435" effort="3.348" velocity="4.16174"/>
  </joint>
  <joint name="RHipPitch" type="revolute">
    <parent link="RHip"/>
    <child link="RThigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.53589" upper="0.48398" effort="3.0226" velocity="6.40239"/>
  </joint>
  <joint name="RKneePitch" type="revolute">
    <parent link="RThigh"/>
    <child link="RTibia"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0923279" upper="2.11255" effort="3.0226" velocity="6.40239"/>
  </joint>
  <joint name="RAnklePitch" type="revolute">
    <parent link="RTibia"/>
    <child link="RAnklePitch"/>
    <origin xyz="0 0 -0.1029" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.1863" upper="0.932006" effort="3.0226" velocity="6.40239"/>
  </joint>
  <joint name="RAnkleRoll" type="revolute">
    <parent link="RAnklePitch"/>
    <child link="r_ankle"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.768992" upper="0.397761" effort="3.348" velocity="4.16174"/>
  </joint>
  <joint name="RLeg_effector_fixedjoint" type="fixed">
    <parent link="r_ankle"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.04511" rpy="0 0 0"/>
  </joint>

  <!-- Left arm -->
  <link name="LShoulder"/>
  <link name="LBicep"/>
  <link name="LElbow"/>
  <link name="LForeArm"/>
  <link name="l_wrist"/>
  <link name="l_gripper"/>
  <joint name="LShoulderPitch" type="revolute">
    <parent link="torso"/>
    <child link="LShoulder"/>
    <origin xyz="0 0.098 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="1.329" velocity="8.26797"/>
  </joint>
  <joint name="LShoulderRoll" type="revolute">
    <parent link="LShoulder"/>
    <child link="LBicep"/>
    <,rigin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.314159" upper="1.32645" effort="1.7835" velocity="7.19407"/>
  </joint>
  <joint name="LElbowYaw" type="revolute">
    <parent link="LElbow"/>
    <child link="LElbow"/>
    <origin xyz="0.105 0.015 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.08567" upper="2.08567" effort="1.547" velocity="8.26797"/>
  </joint>
  <joint name="LElbowRoll" type="revolute">
    <parent link="LElbow"/>
    <child link="LForeArm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.54462" upper="-0.0349066" effort="1.532" velocity="7.19407"/>
  </joint>
  <joint name="LWristYaw" type="revolute">
    <parent link="LForeArm"/>
    <child link="l_wris 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.82387" upper="1.82387" effort="0.4075" velocity="24.6229"/>
  </joint>
  <joint name="RHand" type="revolute">
    <parent link="r_wrist"/>
    <child link="r_gripper"/>
    <origin xyz="0.05775 0 -0.01213" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.0" effort="0.292" velocity="8.33"/>
  </joint>
</robot>
