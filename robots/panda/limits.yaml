# Franka Emika Panda acceleration limits (URDF carries none). Symmetric: ddq_min = -ddq_max.
# Source: Franka Control Interface documentation, "Robot and interface specifications"
#   (frankaemika.github.io/docs/control_parameters.html), joint space limits:
#     q_max   [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973] rad
#     q_min   [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973] rad
#     dq_max  [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100] rad/s
#     ddq_max [15, 7.5, 10, 12.5, 15, 20, 20] rad/s^2
#     jerk    [7500, 3750, 5000, 6250, 7500, 10000, 10000] rad/s^3
#     torque  [87, 87, 87, 87, 12, 12, 12] N m
#   Position, velocity and torque limits are in panda.urdf (lower/upper, velocity, effort).
#   The jerk limits are jerk_max below: LC³ bounds its command's jerk by them only with
#   `jerk_limit: true`; every run reports its jerk against them (metrics jerk.*).
# Torque check with this model's inertials (uniform density, 18 kg of moving links, no
#   payload; see panda.urdf), over 20,000 random configurations within the position limits
#   (test/kinematics/panda_model_test.cpp): largest static gravity torque, and that plus the
#   joint's carried inertia times its ddq_max below, against the effort:
#   panda_joint2 54 + 24 = 78 N m < 87; panda_joint1 0 + 48 < 87; panda_joint3 27 + 11 < 87;
#   panda_joint4 20 + 10 < 87; panda_joint5..7 at most 1.5 + 0.4 N m < 12. So the motors
#   hold the arm anywhere and reach these accelerations (one joint at a time); a payload
#   (1 kg at full reach already) makes panda_joint2 torque-limited at 7.5 rad/s^2.
robot: panda
joints:  # values from Franka's robot and interface specifications (above)
  panda_joint1: {ddq_max: 15.0, jerk_max: 7500.0}  # [rad/s^2], [rad/s^3]: Franka
  panda_joint2: {ddq_max: 7.5, jerk_max: 3750.0}  # [rad/s^2], [rad/s^3]: Franka
  panda_joint3: {ddq_max: 10.0, jerk_max: 5000.0}  # [rad/s^2], [rad/s^3]: Franka
  panda_joint4: {ddq_max: 12.5, jerk_max: 6250.0}  # [rad/s^2], [rad/s^3]: Franka
  panda_joint5: {ddq_max: 15.0, jerk_max: 7500.0}  # [rad/s^2], [rad/s^3]: Franka
  panda_joint6: {ddq_max: 20.0, jerk_max: 10000.0}  # [rad/s^2], [rad/s^3]: Franka
  panda_joint7: {ddq_max: 20.0, jerk_max: 10000.0}  # [rad/s^2], [rad/s^3]: Franka
