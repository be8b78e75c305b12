# rail_arm acceleration limits (URDF carries none). Symmetric: ddq_min = -ddq_max.
# Written for this project (rail_arm.urdf is no product's model): round values a belt-driven
# linear axis and a mid-size arm of these efforts reach without saturating. Checked against
# the model (rail_arm.urdf's inertials): with the arm stretched out horizontally, the worst
# static case, the shoulder lift holds 9.81 (6 · 0.225 + 3 · 0.65 + 1 · 0.9 + 1 · 1.0 +
# 0.5 · 1.09) = 56 N m of gravity, and 4 rad/s^2 on the inertia it carries (about
# 4.1 kg m^2) adds 16 N m: 72 of its 150 N m. The rail moves 23.5 kg (carriage and arm) at
# 1.0 m/s^2 with 24 N of its 1000 N.
robot: rail_arm
joints:
  rail_joint: {ddq_max: 1.0}            # [m/s^2]
  shoulder_pan_joint: {ddq_max: 4.0}    # [rad/s^2]
  shoulder_lift_joint: {ddq_max: 4.0}   # [rad/s^2]
  elbow_joint: {ddq_max: 5.0}           # [rad/s^2]
  wrist_1_joint: {ddq_max: 8.0}         # [rad/s^2]
  wrist_2_joint: {ddq_max: 8.0}         # [rad/s^2]
  wrist_3_joint: {ddq_max: 8.0}         # [rad/s^2]
