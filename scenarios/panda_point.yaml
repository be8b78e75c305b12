# panda_point: a 7-DOF arm (Franka Emika Panda, robots/panda) from Franka's ready pose to a
# point, at the default settings. One redundant degree of freedom: the controllers' nullspace
# term centres the joints while the tool servos. Robust LC³ (exact nullspace projector) ends
# on the target; paper LC³ and DLS, whose nullspace projector uses the damped pseudo-inverse,
# end about a millimetre off. Keys and defaults: see ur10_point.yaml.
name: panda_point
description: Panda from the ready pose to a point (7 DOF, redundant)
sim: {engine: bullet, dt: 0.001, duration: 8.0}
robots:
  - {name: panda, model: panda}
chains:
  - name: arm
    base_link: panda_link0
    tip_link: panda_link8
    task: {gains: 2.0, pseudo_inverse: lu, damping: 0.05}
    start:
      q: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
    targets:
      - {position: [0.1, -0.15, -0.1], frame: start}   # flange from (0.307, 0, 0.590) to (0.407, -0.15, 0.490)
    convergence: {position: 0.001, orientation: 0.01}
