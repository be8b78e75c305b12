# rail_arm_point: a 6-DOF arm on a linear axis (robots/rail_arm, a URDF given by path with
# the limits.yaml beside it) sends its tool 0.9 m along the rail and 0.1 m down, farther
# than the arm reaches from where it stands, so the prismatic rail joint [m] has to move
# with the arm's revolute ones [rad]. Default controllers; keys and defaults: see
# ur10_point.yaml.
name: rail_arm_point
description: arm on a linear axis to a point beyond its reach (prismatic joint in the chain)
sim: {engine: bullet, dt: 0.001, duration: 8.0}
robots:
  - {name: rail_arm, model: ../robots/rail_arm/rail_arm.urdf}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 2.0}
    start:
      q: [-0.4, 0, 0.5, 1.2, 0.6, 0, 0]     # rail [m], then the arm joints [rad]
    targets:
      - {position: [0.9, 0.0, -0.1], frame: start}
    convergence: {position: 0.001, orientation: 0.01}
