<?xml version="1.0"?>
<!--
  lc3sim rail_arm: a 6-DOF arm on a linear axis (7 DOF, redundant), written for this
  project as the test robot of prismatic joints in controlled chains (README, "Bring your
  own robot"; docs/kinematics.md). Not a model of any product: round numbers, primitives
  only, uniform solids.
  Kinematics (joint origins in the parent link frame, [m]; every revolute axis is z or y of
  its joint frame):
      rail_joint           prismatic, axis x, origin (0, 0, 0.10)     base_link → carriage
      shoulder_pan_joint   revolute z, origin (0, 0, 0.10)            carriage → shoulder_link
      shoulder_lift_joint  revolute y, origin (0, 0, 0.15)            → upper_arm_link
      elbow_joint          revolute y, origin (0, 0, 0.45)            → forearm_link
      wrist_1_joint        revolute y, origin (0, 0, 0.40)            → wrist_1_link
      wrist_2_joint        revolute z, origin (0, 0, 0.10)            → wrist_2_link
      wrist_3_joint        revolute y, origin (0, 0, 0.10)            → wrist_3_link
      tool_joint           fixed,      origin (0, 0, 0.08)            → tool0
  At q = 0 the arm stands straight up over the carriage (a singular pose: shoulder, elbow
  and wrist_1 are aligned); tool0 is then at (q_rail, 0, 1.38).
  Limits: the rail moves ±0.8 m at up to 0.5 m/s with 1000 N; the arm joints ±2.9 rad
  (elbow ±2.6), 2.0 rad/s (wrist 3.0), efforts 150, 150, 80, 28, 28, 28 N m. Acceleration
  limits are in limits.yaml beside this file ([m/s^2] for the rail, [rad/s^2] else).
  Inertials: solid cylinders and boxes of the sizes drawn, about their centres of mass in
  link axes: I = m (3 r^2 + l^2) / 12 across a cylinder, m r^2 / 2 along it.
-->
<robot name="rail_arm">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="40"/>
      <inertia ixx="0.166667" ixy="0" ixz="0" iyy="13.3667" iyz="0" izz="13.4667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="2.0 0.2 0.1"/></geometry>
      <material name="base_link_colour"><color rgba="0.25 0.27 0.3 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="2.0 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="carriage">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.0666667" ixy="0" ixz="0" iyy="0.0666667" iyz="0" izz="0.12"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.1"/></geometry>
      <material name="carriage_colour"><color rgba="0.55 0.57 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.1"/></geometry>
    </collision>
  </link>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0124" ixy="0" ixz="0" iyy="0.0124" iyz="0" izz="0.0098"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.15"/></geometry>
      <material name="shoulder_link_colour"><color rgba="0.95 0.55 0.15 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.10665" ixy="0" ixz="0" iyy="0.10665" iyz="0" izz="0.0108"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.45"/></geometry>
      <material name="upper_arm_link_colour"><color rgba="0.55 0.57 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.45"/></geometry>
    </collision>
  </link>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.041875" ixy="0" ixz="0" iyy="0.041875" iyz="0" izz="0.00375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
      <material name="forearm_link_colour"><color rgba="0.95 0.55 0.15 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
  </link>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00133958" ixy="0" ixz="0" iyy="0.00133958" iyz="0" izz="0.0010125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="wrist_1_link_colour"><color rgba="0.55 0.57 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00133958" ixy="0" ixz="0" iyy="0.00133958" iyz="0" izz="0.0010125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="wrist_2_link_colour"><color rgba="0.95 0.55 0.15 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000466667" ixy="0" ixz="0" iyy="0.000466667" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="wrist_3_link_colour"><color rgba="0.55 0.57 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </collision>
  </link>
  <link name="tool0"/>
  <joint name="rail_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="carriage"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="1000" velocity="0.5"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="carriage"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="150" velocity="2.0"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="150" velocity="2.0"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="80" velocity="2.0"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.40" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="28" velocity="3.0"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="28" velocity="3.0"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="28" velocity="3.0"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
</robot>
