<?xml version="1.0"?>
<!--
  lc3sim Franka Emika Panda model, written for this project (no vendor file used).
  Kinematics: Franka's published modified (Craig) Denavit-Hartenberg table (Franka Control
  Interface documentation, "Robot and interface specifications",
  frankaemika.github.io/docs/control_parameters.html) [m, rad]:
      row      a        d       alpha
      J1       0        0.333   0
      J2       0        0       -pi/2
      J3       0        0.316   pi/2
      J4       0.0825   0       pi/2
      J5      -0.0825   0.384   -pi/2
      J6       0        0       pi/2
      J7       0.088    0       pi/2
      flange   0        0.107   0        (fixed)
  A row takes frame i-1 to frame i: T = Rx(alpha) Tx(a) Rz(q_i) Tz(d). Rx(alpha) and Tx(a)
  commute (both act along x), and so do Rz(q_i) and Tz(d) (both along z), so
      T = [Tx(a) Rx(alpha) Tz(d)] Rz(q_i) = [URDF joint origin] (rotation q_i about axis z),
  with the origin's translation (a, 0, 0) + Rx(alpha) (0, 0, d) = (a, -d sin alpha, d cos alpha)
  and rotation rpy = (alpha, 0, 0). Per joint (test/kinematics/panda_model_test.cpp holds
  every link frame against the DH product to 1e-12):
      J1 (0, 0, 0.333) rpy 0; J2 (0, 0, 0) rpy -pi/2; J3 (0, -0.316, 0) rpy pi/2;
      J4 (0.0825, 0, 0) rpy pi/2; J5 (-0.0825, 0.384, 0) rpy -pi/2; J6 (0, 0, 0) rpy pi/2;
      J7 (0.088, 0, 0) rpy pi/2; flange (0, 0, 0.107) rpy 0.
  Frames: panda_link0 = DH frame 0 (base, z up); panda_linkI = DH frame I, joint angle = DH
  theta (no offsets); panda_link8 = the flange frame, z out of the flange. At q = 0 (outside
  the J4 limit, but a useful check) the arm stands straight up and the flange is at
  (0.088, 0, 0.926) = (a7, 0, d1 + d3 + d5 - d_flange), pointing down: R = diag(1, -1, -1).
  Limits: the same page (lower/upper, velocity, effort = max joint torque [N m]); acceleration
  and jerk limits are in limits.yaml beside this file.
  Inertials: Franka publishes no inertial parameters, so these are not identified ones: each
  collision primitive below is a solid of one uniform density, 1361.8 kg/m^3, chosen so that
  the moving links (panda_link1..7, 0.013218 m^3) weigh 18 kg, the published weight of the
  arm ("approx. 18 kg", Franka's Panda datasheet; that figure includes the base, so these
  moving links are somewhat heavier than the real ones, which is on the safe side for the
  torque checks in limits.yaml). Primitives of one link add up (their small overlaps count
  twice). Masses [kg]:
      link1 2.97, link2 4.46, link3 1.94, link4 3.24, link5 2.34, link6 2.51, link7 0.55;
  the base, panda_link0, 8.39 (fixed: it does not enter the dynamics). Tensors are about
  each link's centre of mass, in link axes. A simulation model, not an identified one; the
  same test recomputes every inertial from the primitives.
  Geometry: the project's own primitives (cylinders and boxes), no meshes; visual = collision.
  Units: m, rad, kg, kg m^2, N m, rad/s.
-->
<robot name="panda">

  <!-- fixed base: mounting face at z = 0, z up, x forward -->
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.03435120237 0 0.06284349951" rpy="0 0 0"/>
      <mass value="8.39185588"/>
      <inertia ixx="0.03137384115" ixy="0" ixz="-0.005143751662" iyy="0.05606384913" iyz="0" izz="0.06248538247"/>
    </inertial>
    <!-- base body -->
    <visual>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.13"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.13"/></geometry>
    </collision>
    <!-- J1 ring -->
    <visual>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.01"/></geometry>
    </collision>
    <!-- connector housing at the back -->
    <visual>
      <origin xyz="-0.12 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.14 0.14 0.09"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.12 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.14 0.14 0.09"/></geometry>
    </collision>
  </link>
  <!-- J1. DH row a 0, d 0.333, alpha 0: Tx(a) Rx(alpha) Tz(d) -->
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>

  <!-- DH frame 1: on the J1 axis at the J2 height d1; z = J1 axis (up) -->
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0 -0.0965" rpy="0 0 0"/>
      <mass value="2.972554428"/>
      <inertia ixx="0.01190235564" ixy="0" ixz="0" iyy="0.01190235564" iyz="0" izz="0.00535059797"/>
    </inertial>
    <!-- column from the base up to the J2 axis -->
    <visual>
      <origin xyz="0 0 -0.0965" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.193"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0965" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.193"/></geometry>
    </collision>
  </link>
  <!-- J2. DH row a 0, d 0, alpha -pi/2: Tx(a) Rx(alpha) Tz(d) -->
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>

  <!-- DH frame 2: on the J2 axis; z = J2 axis, -y towards J3 at q2 = 0 -->
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 -0.05508881421 0" rpy="0 0 0"/>
      <mass value="4.45583684"/>
      <inertia ixx="0.02882033483" ixy="0" ixz="0" iyy="0.01027169238" iyz="0" izz="0.02735996354"/>
    </inertial>
    <!-- J2 housing along the J2 axis -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </collision>
    <!-- J2 cap -->
    <visual>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.01"/></geometry>
    </collision>
    <!-- J2 cap -->
    <visual>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.01"/></geometry>
    </collision>
    <!-- upper arm, lower part, towards J3 (-y) -->
    <visual>
      <origin xyz="0 -0.1275 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.125"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.1275 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.125"/></geometry>
    </collision>
  </link>
  <!-- J3. DH row a 0, d 0.316, alpha pi/2: Tx(a) Rx(alpha) Tz(d) -->
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>

  <!-- DH frame 3: on the J3 axis at the elbow height; z = J3 axis, x towards the elbow offset -->
  <link name="panda_link3">
    <inertial>
      <origin xyz="0 0 -0.063" rpy="0 0 0"/>
      <mass value="1.940631388"/>
      <inertia ixx="0.004314023576" ixy="0" ixz="0" iyy="0.004314023576" iyz="0" izz="0.003493136499"/>
    </inertial>
    <!-- J3 ring -->
    <visual>
      <origin xyz="0 0 -0.121" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.121" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.01"/></geometry>
    </collision>
    <!-- upper arm, upper part, up to the elbow -->
    <visual>
      <origin xyz="0 0 -0.058" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.116"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.058" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.116"/></geometry>
    </collision>
  </link>
  <!-- J4. DH row a 0.0825, d 0, alpha pi/2: Tx(a) Rx(alpha) Tz(d) -->
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>

  <!-- DH frame 4: on the J4 (elbow) axis; z = J4 axis, +y towards J5 at q4 = 0, the forearm axis at x = -0.0825 -->
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.0396 0.0288 0" rpy="0 0 0"/>
      <mass value="3.235455219"/>
      <inertia ixx="0.009587117562" ixy="0.003997469632" ixz="0" iyy="0.0114872357" iyz="0" izz="0.01398654937"/>
    </inertial>
    <!-- J4 (elbow) housing along the J4 axis -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
    </collision>
    <!-- J4 cap -->
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.01"/></geometry>
    </collision>
    <!-- J4 cap -->
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.01"/></geometry>
    </collision>
    <!-- forearm root on the J5 axis (x = a5), towards J5 (+y) -->
    <visual>
      <origin xyz="-0.0825 0.06 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0825 0.06 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
    </collision>
  </link>
  <!-- J5. DH row a -0.0825, d 0.384, alpha -pi/2: Tx(a) Rx(alpha) Tz(d) -->
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>

  <!-- DH frame 5: on the J5 axis at the J6 height (wrist); z = J5 axis (along the forearm) -->
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 -0.167413812" rpy="0 0 0"/>
      <mass value="2.341720878"/>
      <inertia ixx="0.01012336935" ixy="0" ixz="0" iyy="0.01012336935" iyz="0" izz="0.003108676179"/>
    </inertial>
    <!-- J5 ring -->
    <visual>
      <origin xyz="0 0 -0.259" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.259" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.01"/></geometry>
    </collision>
    <!-- forearm, thick part -->
    <visual>
      <origin xyz="0 0 -0.202" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.104"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.202" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.104"/></geometry>
    </collision>
    <!-- forearm, slim part up to the wrist -->
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <!-- J6. DH row a 0, d 0, alpha pi/2: Tx(a) Rx(alpha) Tz(d) -->
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>

  <!-- DH frame 6: on the J6 axis; z = J6 axis, x towards the J7 offset a7 -->
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.0384739825 0.001919416913 0" rpy="0 0 0"/>
      <mass value="2.50757084"/>
      <inertia ixx="0.003887489913" ixy="-0.0002383723812" ixz="0" iyy="0.007976831743" iyz="0" izz="0.007301784895"/>
    </inertial>
    <!-- J6 housing along the J6 axis -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
    <!-- J6 cap -->
    <visual>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.01"/></geometry>
    </collision>
    <!-- J6 cap -->
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.01"/></geometry>
    </collision>
    <!-- J7 housing on the J7 axis (x = a7), joined to the J6 housing -->
    <visual>
      <origin xyz="0.088 0.005 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.09"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.088 0.005 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.09"/></geometry>
    </collision>
    <!-- bridge between the J6 and J7 housings -->
    <visual>
      <origin xyz="0.045 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.08 0.08"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.045 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.08 0.08"/></geometry>
    </collision>
  </link>
  <!-- J7. DH row a 0.088, d 0, alpha pi/2: Tx(a) Rx(alpha) Tz(d) -->
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>

  <!-- DH frame 7: on the J7 axis; z = J7 axis, out towards the flange -->
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0.07171421578" rpy="0 0 0"/>
      <mass value="0.5462304067"/>
      <inertia ixx="0.0004533590425" ixy="0" ixz="0" iyy="0.0004533590425" iyz="0" izz="0.0005320946761"/>
    </inertial>
    <!-- J7 ring -->
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.01"/></geometry>
      <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.01"/></geometry>
    </collision>
    <!-- J7 body -->
    <visual>
      <origin xyz="0 0 0.0735" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.047"/></geometry>
      <material name="panda_white"><color rgba="0.93 0.93 0.94 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0735" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.047"/></geometry>
    </collision>
    <!-- flange plate (face at d = 0.107) -->
    <visual>
      <origin xyz="0 0 0.102" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.01"/></geometry>
      <material name="panda_steel"><color rgba="0.62 0.63 0.66 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.102" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.01"/></geometry>
    </collision>
  </link>
  <!-- flange frame: DH row "flange" d 0.107, at the flange face; z out of the flange -->
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>

</robot>
