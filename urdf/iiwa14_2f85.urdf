<?xml version="1.0"?>
<!--
  KUKA LBR iiwa 14 R820 with a ROBOTIQ 2F-85-sized parallel gripper and a wrist camera.
  Written for this project from the published dimensions (../shared/FACTS.md):
    base to A2 0.360 m (0.1575 + 0.2025), A2 to A4 0.420 m (0.2045 + 0.2155),
    A4 to A6 0.400 m (0.1845 + 0.2155), A6 to flange 0.126 m (0.081 + 0.045).
  Joint frames follow the public iiwa ROS descriptions (each joint about its local z).
  Limits: position and velocity from the KUKA data sheet, effort from the rated torques.
  Geometry is primitives only: each collision cylinder/sphere encloses the real link.
  This file is the one home of the robot's kinematics, limits and geometry: the MuJoCo
  scene, KDL and the collision model are all built from it.
  Frames (REP-103): world = iiwa_link_0; iiwa_link_ee is the flange; tool is the grasp
  point between the finger pads; camera_optical has z forward, x right, y down.
-->
<robot name="iiwa14_2f85">
  <material name="kuka_orange"><color rgba="1.0 0.42 0.04 1"/></material>
  <material name="kuka_grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="gripper_black"><color rgba="0.12 0.12 0.13 1"/></material>
  <material name="pad_grey"><color rgba="0.3 0.3 0.3 1"/></material>
  <material name="camera_black"><color rgba="0.05 0.05 0.05 1"/></material>

  <link name="world"/>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="iiwa_link_0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="iiwa_link_0">
    <inertial>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.02284" ixy="0" ixz="0" iyy="0.02284" iyz="0" izz="0.025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1575"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1575"/></geometry>
    </collision>
  </link>

  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="320" velocity="1.48353"/>
    <dynamics damping="0.5"/>
  </joint>

  <link name="iiwa_link_1">
    <inertial>
      <origin xyz="0 0 0.10125" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01929" ixy="0" ixz="0" iyy="0.01929" iyz="0" izz="0.01125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2025"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2025" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2025" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>

  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.2025" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09440" upper="2.09440" effort="320" velocity="1.48353"/>
    <dynamics damping="0.5"/>
  </joint>

  <link name="iiwa_link_2">
    <inertial>
      <origin xyz="0 0.10225 0" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01957" ixy="0" ixz="0" iyy="0.01125" iyz="0" izz="0.01957"/>
    </inertial>
    <visual>
      <origin xyz="0 0.10225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2045"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.10225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2045"/></geometry>
    </collision>
  </link>

  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0.2045 0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="176" velocity="1.74533"/>
    <dynamics damping="0.5"/>
  </joint>

  <link name="iiwa_link_3">
    <inertial>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.01529" ixy="0" ixz="0" iyy="0.01529" iyz="0" izz="0.00735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2155"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2155"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
    </collision>
  </link>

  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09440" upper="2.09440" effort="176" velocity="1.30900"/>
    <dynamics damping="0.5"/>
  </joint>

  <link name="iiwa_link_4">
    <inertial>
      <origin xyz="0 0.09225 0" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01097" ixy="0" ixz="0" iyy="0.00662" iyz="0" izz="0.01097"/>
    </inertial>
    <visual>
      <origin xyz="0 0.09225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.07" length="0.1845"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.09225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.07" length="0.1845"/></geometry>
    </collision>
  </link>

  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0.1845 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="110" velocity="2.26893"/>
    <dynamics damping="0.5"/>
  </joint>

  <link name="iiwa_link_5">
    <inertial>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.00837" ixy="0" ixz="0" iyy="0.00837" iyz="0" izz="0.00359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2155"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2155"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>

  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09440" upper="2.09440" effort="40" velocity="2.35619"/>
    <dynamics damping="0.2"/>
  </joint>

  <link name="iiwa_link_6">
    <inertial>
      <origin xyz="0 0.0405 0" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.00260" ixy="0" ixz="0" iyy="0.00324" iyz="0" izz="0.00260"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0405 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.081"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.0405 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.081"/></geometry>
    </collision>
  </link>

  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05433" upper="3.05433" effort="40" velocity="2.35619"/>
    <dynamics damping="0.2"/>
  </joint>

  <link name="iiwa_link_7">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00024" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="0.00038"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.045"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.045"/></geometry>
    </collision>
  </link>

  <!-- Flange: the end of the arm proper, 0.126 m from the A6 axis. -->
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
  <link name="iiwa_link_ee"/>

  <!-- Gripper: 2F-85 envelope (about 0.9 kg), fingers close along the flange y axis. -->
  <joint name="gripper_mount" type="fixed">
    <parent link="iiwa_link_ee"/>
    <child link="gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_base">
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00160" ixy="0" ixz="0" iyy="0.00072" iyz="0" izz="0.00137"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.015"/></geometry>
      <material name="gripper_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.06 0.13 0.09"/></geometry>
      <material name="gripper_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.015"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.06 0.13 0.09"/></geometry>
    </collision>
  </link>

  <!-- Each finger's joint value is the distance of its pad from the centre line:
       opening = 2 q, 0 to 85 mm. The right finger mimics the left one. -->
  <joint name="gripper_finger_left_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="gripper_finger_left"/>
    <origin xyz="0 0 0.105" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.075"/>
    <dynamics damping="5.0"/>
  </joint>
  <link name="gripper_finger_left">
    <inertial>
      <origin xyz="0 0.005 0.0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.0000112" ixy="0" ixz="0" iyy="0.0000087" iyz="0" izz="0.0000025"/>
    </inertial>
    <visual>
      <origin xyz="0 0.011 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.025"/></geometry>
      <material name="gripper_black"/>
    </visual>
    <visual>
      <origin xyz="0 0.0035 0.02" rpy="0 0 0"/>
      <geometry><box size="0.022 0.007 0.04"/></geometry>
      <material name="pad_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.0035 0.02" rpy="0 0 0"/>
      <geometry><box size="0.022 0.007 0.04"/></geometry>
    </collision>
  </link>

  <joint name="gripper_finger_right_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="gripper_finger_right"/>
    <origin xyz="0 0 0.105" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.075"/>
    <dynamics damping="5.0"/>
    <mimic joint="gripper_finger_left_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="gripper_finger_right">
    <inertial>
      <origin xyz="0 -0.005 0.0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.0000112" ixy="0" ixz="0" iyy="0.0000087" iyz="0" izz="0.0000025"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.011 -0.0125" rpy="0 0 0"/>
      <geometry><box size="0.022 0.008 0.025"/></geometry>
      <material name="gripper_black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.0035 0.02" rpy="0 0 0"/>
      <geometry><box size="0.022 0.007 0.04"/></geometry>
      <material name="pad_grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0035 0.02" rpy="0 0 0"/>
      <geometry><box size="0.022 0.007 0.04"/></geometry>
    </collision>
  </link>

  <!-- Grasp point: between the finger pads, at their middle, on the flange z axis. -->
  <joint name="tool_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="tool"/>
    <origin xyz="0 0 0.125" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>

  <!-- Wrist camera on a bracket beside the gripper, looking along the flange z axis;
       65 mm off the axis keeps the fingers out of its 60 degree view. -->
  <joint name="camera_mount" type="fixed">
    <parent link="gripper_base"/>
    <child link="camera_bracket"/>
    <origin xyz="0.048 0 0.04" rpy="0 0 0"/>
  </joint>
  <link name="camera_bracket">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="0.0000113" ixy="0" ixz="0" iyy="0.0000127" iyz="0" izz="0.0000073"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.036 0.03 0.05"/></geometry>
      <material name="gripper_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.036 0.03 0.05"/></geometry>
    </collision>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="camera_link"/>
    <origin xyz="0.065 0 0.075" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <!-- camera_link: REP-103 body frame of the camera (x along the view). -->
  <link name="camera_link">
    <inertial>
      <origin xyz="-0.005 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0000007" ixy="0" ixz="0" iyy="0.0000005" iyz="0" izz="0.0000005"/>
    </inertial>
    <visual>
      <origin xyz="-0.005 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.012" length="0.01"/></geometry>
      <material name="camera_black"/>
    </visual>
  </link>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_optical"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="camera_optical"/>
</robot>
